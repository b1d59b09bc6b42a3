#include "landsite/render/Renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "SceneBuffers.h"
#include "ShaderProgram.h"
#include "landsite/core/Error.h"
#include "landsite/render/Camera.h"
#include "landsite/render/ColorBarImage.h"
#include "landsite/render/RankLabel.h"
#include "landsite/render/ViewModel.h"

namespace landsite {
namespace {

// One vertex of a cell quad (2D) or plane (3D); see shaders/cell.vert.
struct QuadVertex {
    float position[3];
    float uv[2];
    float local[2];
    float color[4];
    float strength;
    std::uint32_t id;
};

struct UiVertex {
    float position[2];
    float uv[2];
};

// One corner of a ring's ribbon segment; see shaders/ring.vert.
struct RingVertex {
    float from[3];
    float to[3];
    float corner[2];
    float color[4];
};

// The rings' dark edge: it keeps a ring readable on ground of its own colour, and on its cells'
// tint or planes, which are its colour too.
constexpr Rgba kRingOutline{0.0f, 0.0f, 0.0f, 0.85f};
// How much of a ring's colour shows where the cloud hides it in 3D: enough to find it.
constexpr float kHiddenRingAlpha = 0.3f;

constexpr float kSelectedStrength = 0.6f;  // the selection shows even with the tint turned off
constexpr int kPickRadius3D = 3;           // pixels a click may miss a point or plane by

// Appends the two triangles of a quad given its corners in the order (0,0) (1,0) (1,1) (0,1).
void appendQuad(std::vector<QuadVertex>& out, const std::array<glm::vec3, 4>& corner,
                const std::array<glm::vec2, 4>& uv, const Rgba& color, float strength,
                std::uint32_t id) {
    static constexpr float local[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k : {0, 1, 2, 0, 2, 3}) {
        QuadVertex v{};
        v.position[0] = corner[k].x;
        v.position[1] = corner[k].y;
        v.position[2] = corner[k].z;
        v.uv[0] = uv[k].x;
        v.uv[1] = uv[k].y;
        v.local[0] = local[k][0];
        v.local[1] = local[k][1];
        v.color[0] = color.r;
        v.color[1] = color.g;
        v.color[2] = color.b;
        v.color[3] = color.a;
        v.strength = strength;
        v.id = id;
        out.push_back(v);
    }
}

glm::vec3 toGlm(const Eigen::Vector3d& v) {
    return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// Appends the ribbon of the closed loop `loop` (the last point joins the first): two triangles a
// segment, each corner carrying both ends of its segment.
void appendRibbon(std::vector<RingVertex>& out, std::span<const glm::vec3> loop, const Rgba& color) {
    static constexpr float corner[6][2] = {{0, -1}, {1, -1}, {1, 1}, {0, -1}, {1, 1}, {0, 1}};
    const std::size_t n = loop.size();
    if (n < 2) return;
    for (std::size_t k = 0; k < n; ++k) {
        const glm::vec3& a = loop[k];
        const glm::vec3& b = loop[(k + 1) % n];
        for (const auto& c : corner)
            out.push_back({{a.x, a.y, a.z}, {b.x, b.y, b.z}, {c[0], c[1]}, {color.r, color.g, color.b, color.a}});
    }
}

// Half the width of a ring's colour band, in pixels: 3 pixels wide up to a 480-row view, wider in
// larger ones.
float ringHalfWidth(int width, int height) {
    return std::max(1.5f, static_cast<float>(std::min(width, height)) / 320.0f);
}

// The box around window points, for the colour bar to keep off.
WindowRect boundsOf(std::span<const WindowPoint> points, float margin) {
    WindowRect r{points.front().x, points.front().y, points.front().x, points.front().y};
    for (const WindowPoint& p : points) {
        r.x0 = std::min(r.x0, p.x);
        r.y0 = std::min(r.y0, p.y);
        r.x1 = std::max(r.x1, p.x);
        r.y1 = std::max(r.y1, p.y);
    }
    return {r.x0 - margin, r.y0 - margin, r.x1 + margin, r.y1 + margin};
}

// Restores the framebuffer bindings, viewport and scissor that pick() found.
class SavedTargets {
public:
    SavedTargets() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
        glGetIntegerv(GL_VIEWPORT, viewport_);
        scissor_ = glIsEnabled(GL_SCISSOR_TEST);
    }
    ~SavedTargets() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        if (scissor_) glEnable(GL_SCISSOR_TEST); else glDisable(GL_SCISSOR_TEST);
    }
    SavedTargets(const SavedTargets&) = delete;
    SavedTargets& operator=(const SavedTargets&) = delete;

private:
    GLint draw_ = 0, read_ = 0, viewport_[4] = {0, 0, 0, 0};
    GLboolean scissor_ = GL_FALSE;
};

}  // namespace

struct Renderer::Impl {
    ShaderProgram cell2d, plane, cell_id, points, points_id, ui, ring;
    GLuint quad_vao = 0, quad_vbo = 0, ui_vao = 0, ui_vbo = 0, ring_vao = 0, ring_vbo = 0;
    GLuint bar_texture = 0;
    std::string bar_key;  // what bar_texture shows
    ColorBarImage bar_image;
    // The rank labels side by side in one texture, each label_size wide, at label_scale.
    GLuint label_texture = 0;
    int label_scale = 0, label_width = 0, label_height = 0;
    GLuint pick_fbo = 0, pick_ids = 0, pick_depth = 0;
    int pick_width = 0, pick_height = 0;

    std::unique_ptr<SceneBuffers> scene;
    // What the view shows of the analysis: options, cells, sites, the ground frame and camera
    // model, and of the ground map its geometry, states and cells (what the picks' discs cover);
    // not the binning nor the map's other layers.
    GridAnalysis analysis;
    std::vector<QuadVertex> quads;  // scratch, rebuilt each frame
    std::vector<RingVertex> ring_vertices;  // scratch
    // Each ring in window pixels as last drawn, for the labels and the colour bar.
    std::vector<std::vector<WindowPoint>> ring_windows;

    explicit Impl(const std::optional<std::filesystem::path>& shader_dir) {
        GLint major = 0, minor = 0;
        glGetIntegerv(GL_MAJOR_VERSION, &major);
        glGetIntegerv(GL_MINOR_VERSION, &minor);
        if (major * 10 + minor < 33)
            throw Error("the renderer needs OpenGL 3.3 core; this context is " +
                        std::to_string(major) + "." + std::to_string(minor));
        // The vertex shader is loaded first: the order in which a call's arguments are evaluated
        // is unspecified, and a folder lacking both files should get the same error every time.
        auto program = [&](std::string_view vertex, std::string_view fragment) {
            const ShaderSource vertex_source = loadShader(vertex, shader_dir);
            return ShaderProgram(vertex_source, loadShader(fragment, shader_dir));
        };
        cell2d = program("cell.vert", "cell2d.frag");
        plane = program("cell.vert", "plane.frag");
        cell_id = program("cell.vert", "id.frag");
        points = program("points.vert", "points.frag");
        points_id = program("points.vert", "id.frag");
        ui = program("ui.vert", "ui.frag");
        ring = program("ring.vert", "ring.frag");

        glGenVertexArrays(1, &quad_vao);
        glGenBuffers(1, &quad_vbo);
        glBindVertexArray(quad_vao);
        glBindBuffer(GL_ARRAY_BUFFER, quad_vbo);
        const auto stride = static_cast<GLsizei>(sizeof(QuadVertex));
        auto attrib = [&](GLuint index, GLint size, std::size_t offset) {
            glEnableVertexAttribArray(index);
            glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride,
                                  reinterpret_cast<void*>(offset));
        };
        attrib(0, 3, offsetof(QuadVertex, position));
        attrib(1, 2, offsetof(QuadVertex, uv));
        attrib(2, 2, offsetof(QuadVertex, local));
        attrib(3, 4, offsetof(QuadVertex, color));
        attrib(4, 1, offsetof(QuadVertex, strength));
        glEnableVertexAttribArray(5);
        glVertexAttribIPointer(5, 1, GL_UNSIGNED_INT, stride,
                               reinterpret_cast<void*>(offsetof(QuadVertex, id)));

        glGenVertexArrays(1, &ui_vao);
        glGenBuffers(1, &ui_vbo);
        glBindVertexArray(ui_vao);
        glBindBuffer(GL_ARRAY_BUFFER, ui_vbo);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(UiVertex),
                              reinterpret_cast<void*>(offsetof(UiVertex, position)));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(UiVertex),
                              reinterpret_cast<void*>(offsetof(UiVertex, uv)));

        glGenVertexArrays(1, &ring_vao);
        glGenBuffers(1, &ring_vbo);
        glBindVertexArray(ring_vao);
        glBindBuffer(GL_ARRAY_BUFFER, ring_vbo);
        const auto ring_stride = static_cast<GLsizei>(sizeof(RingVertex));
        auto ring_attrib = [&](GLuint index, GLint size, std::size_t offset) {
            glEnableVertexAttribArray(index);
            glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, ring_stride, reinterpret_cast<void*>(offset));
        };
        ring_attrib(0, 3, offsetof(RingVertex, from));
        ring_attrib(1, 3, offsetof(RingVertex, to));
        ring_attrib(2, 2, offsetof(RingVertex, corner));
        ring_attrib(3, 4, offsetof(RingVertex, color));
        glBindVertexArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }

    ~Impl() {
        scene.reset();
        glDeleteBuffers(1, &quad_vbo);
        glDeleteVertexArrays(1, &quad_vao);
        glDeleteBuffers(1, &ui_vbo);
        glDeleteVertexArrays(1, &ui_vao);
        glDeleteBuffers(1, &ring_vbo);
        glDeleteVertexArrays(1, &ring_vao);
        glDeleteTextures(1, &bar_texture);
        glDeleteTextures(1, &label_texture);
        glDeleteRenderbuffers(1, &pick_ids);
        glDeleteRenderbuffers(1, &pick_depth);
        glDeleteFramebuffers(1, &pick_fbo);
    }

    ImageRect imageRect(int width, int height) const {
        ImageRect rect;
        if (!scene || width <= 0 || height <= 0) return rect;
        const float iw = static_cast<float>(scene->imageWidth());
        const float ih = static_cast<float>(scene->imageHeight());
        const float s = std::min(width / iw, height / ih);
        rect.width = s * iw;
        rect.height = s * ih;
        // Whole-pixel offsets keep texels on pixel centres when the scale is 1.
        rect.x = std::floor((width - rect.width) / 2.0f);
        rect.y = std::floor((height - rect.height) / 2.0f);
        return rect;
    }

    static glm::mat4 windowProjection(int width, int height) {
        return glm::ortho(0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f, -1.0f,
                          1.0f);
    }

    static glm::mat4 cameraMatrix(const CameraPose& pose, int width, int height) {
        const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
        return projectionMatrix(pose, aspect) * viewMatrix(pose);
    }

    void uploadQuads() {
        glBindBuffer(GL_ARRAY_BUFFER, quad_vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(quads.size() * sizeof(QuadVertex)),
                     quads.data(), GL_STREAM_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }

    // The 2D view: each cell's patch of the image with its tint, over the whole image when the
    // cells leave some of it uncovered.
    void buildImageQuads(const ViewModel& model, const ViewState& view, int width, int height) {
        quads.clear();
        const ImageRect r = imageRect(width, height);
        const float sx = r.width / scene->imageWidth(), sy = r.height / scene->imageHeight();
        const float iw = static_cast<float>(scene->imageWidth());
        const float ih = static_cast<float>(scene->imageHeight());
        auto rect = [&](float x0, float y0, float x1, float y1, const Rgba& color, float strength,
                        std::uint32_t id) {
            const std::array<glm::vec3, 4> corner = {
                glm::vec3(r.x + x0 * sx, r.y + y0 * sy, 0), glm::vec3(r.x + x1 * sx, r.y + y0 * sy, 0),
                glm::vec3(r.x + x1 * sx, r.y + y1 * sy, 0), glm::vec3(r.x + x0 * sx, r.y + y1 * sy, 0)};
            const std::array<glm::vec2, 4> uv = {glm::vec2(x0 / iw, y0 / ih), glm::vec2(x1 / iw, y0 / ih),
                                                 glm::vec2(x1 / iw, y1 / ih), glm::vec2(x0 / iw, y1 / ih)};
            appendQuad(quads, corner, uv, color, strength, id);
        };
        // The whole image under the cells, unless they tile it (the binning's cells do): a
        // software GL pays for every pixel drawn twice.
        long long covered = 0;
        for (const CellView& cell : model.cells)
            covered += static_cast<long long>(std::max(cell.pixels.x1 - cell.pixels.x0, 0)) *
                       std::max(cell.pixels.y1 - cell.pixels.y0, 0);
        if (covered != static_cast<long long>(scene->imageWidth()) * scene->imageHeight())
            rect(0, 0, iw, ih, Rgba{}, 0.0f, 0);
        const float tint = std::clamp(view.tint_opacity, 0.0f, 1.0f);
        for (const CellView& cell : model.cells) {
            const auto& p = cell.pixels;
            if (p.x1 <= p.x0 || p.y1 <= p.y0) continue;
            float strength = tint * cell.fill.a;
            if (view.color == ColorMode::TopPicks && cell.pick_rank > 0)
                strength = std::min(1.0f, strength * 1.5f);
            const Rgba color = cell.selected ? kSelectedColor : cell.fill;
            if (cell.selected) strength = std::max(strength, kSelectedStrength);
            rect(static_cast<float>(p.x0), static_cast<float>(p.y0), static_cast<float>(p.x1),
                 static_cast<float>(p.y1), color, strength, static_cast<std::uint32_t>(cell.index + 1));
        }
    }

    // Planes of the given cells in metres; selected ones blue when `show_selection`. Each plane
    // is drawn 3 RMS residuals towards the eye, so that it covers the noise of the points it was
    // fitted to (Figure 39 draws the planes over the cloud) instead of being speckled by them,
    // while points that stand off it (an obstacle the fit did not explain) still show through.
    void buildPlaneQuads(const ViewModel& model, const std::vector<int>& which, bool show_selection,
                         const CameraPose& pose) {
        quads.clear();
        const glm::mat4 to_world = glm::inverse(viewMatrix(pose));
        const glm::vec3 eye = glm::vec3(to_world * glm::vec4(0, 0, 0, 1));
        const glm::vec3 backwards = glm::vec3(to_world * glm::vec4(0, 0, 1, 0));  // towards the eye
        for (int k : which) {
            const CellView& cell = model.cells[static_cast<std::size_t>(k)];
            const CellResult& result = analysis.cells[static_cast<std::size_t>(k)];
            if (!result.has_plane) continue;
            std::array<glm::vec3, 4> corner = {toGlm(result.corners[0]), toGlm(result.corners[1]),
                                               toGlm(result.corners[2]), toGlm(result.corners[3])};
            const glm::vec3 n = toGlm(result.normal);
            const float lift = static_cast<float>(planeLiftM(result));
            if (lift > 0.0f && glm::dot(n, n) > 0.5f) {
                const glm::vec3 to_eye = pose.perspective ? eye - toGlm(result.centroid) : backwards;
                const glm::vec3 shift = (glm::dot(n, to_eye) >= 0.0f ? lift : -lift) * n;
                for (glm::vec3& c : corner) c += shift;
            }
            const Rgba color = show_selection && cell.selected ? kSelectedColor : cell.fill;
            appendQuad(quads, corner, {}, color, 1.0f, static_cast<std::uint32_t>(k + 1));
        }
    }

    void drawQuads(const ShaderProgram& program, const glm::mat4& mvp) {
        if (quads.empty()) return;
        uploadQuads();
        program.use();
        glUniformMatrix4fv(program.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
        glUniform1i(program.uniform("u_image"), 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, scene->texture());
        glBindVertexArray(quad_vao);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(quads.size()));
        glBindVertexArray(0);
    }

    // The whole cloud (only_cells null; every `step`-th point when over `max_points`) or the
    // points of the listed cells.
    void drawPoints(const ShaderProgram& program, const glm::mat4& mvp, float size,
                    const std::vector<int>* only_cells, int max_points = 0) {
        if (scene->pointCount() == 0) return;
        program.use();
        glUniformMatrix4fv(program.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
        glUniform1f(program.uniform("u_point_size"), std::clamp(size, 1.0f, 64.0f));
        glEnable(GL_PROGRAM_POINT_SIZE);
        glBindVertexArray(scene->pointArray());
        if (!only_cells) {
            const GLsizei n = scene->pointCount();
            // Mesa caps a vertex stride at 2048 bytes: past that the budget is exceeded.
            constexpr GLsizei kMaxStep = 2048 / sizeof(PointVertex);
            const GLsizei step =
                max_points > 0 ? std::min((n + max_points - 1) / max_points, kMaxStep) : 1;
            if (step > 1) scene->setPointStride(step);  // reads every step-th vertex
            glDrawArrays(GL_POINTS, 0, n / step);
            if (step > 1) scene->setPointStride(1);
        } else {
            for (int k : *only_cells)
                if (k < scene->cellTotal() && scene->cellCount(k) > 0)
                    glDrawArrays(GL_POINTS, scene->cellFirst(k), scene->cellCount(k));
        }
        glBindVertexArray(0);
    }

    // Planes are pulled a hair towards the eye so that they cover the points they were fitted to
    // (Figure 39 overlays the planes on the cloud); points standing off a plane still show.
    void drawPlanes(const ShaderProgram& program, const glm::mat4& mvp) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1.0f, -1.0f);
        drawQuads(program, mvp);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }

    void drawColorBar(const ViewModel& model, int width, int height,
                      std::span<const WindowRect> avoid) {
        const int scale = colorBarScale(width, height);
        std::string key = model.bar.title;
        for (double figure : {static_cast<double>(scale),
                              model.bar.scale ? model.bar.scale->min : 0.0,
                              model.bar.scale ? model.bar.scale->max : 0.0,
                              model.bar.scale ? model.bar.scale->threshold.value_or(-1.0) : 0.0}) {
            key.push_back('|');
            key.append(std::to_string(figure));
        }
        if (key != bar_key || !bar_texture) {
            bar_image = landsite::drawColorBar(model.bar, scale);
            if (!bar_texture) glGenTextures(1, &bar_texture);
            glBindTexture(GL_TEXTURE_2D, bar_texture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, bar_image.image.width, bar_image.image.height, 0,
                         GL_RGBA, GL_UNSIGNED_BYTE, bar_image.image.rgba.data());
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            bar_key = key;
        }
        const ColorBarPlacement place = placeColorBar(bar_image, width, height, avoid);
        if (!place.visible) return;
        std::vector<UiVertex> v;
        appendWindowRect(v, static_cast<float>(place.x), static_cast<float>(place.y),
                         static_cast<float>(bar_image.image.width), static_cast<float>(bar_image.image.height), 0.0f,
                         1.0f);
        drawWindowTexture(bar_texture, v, width, height);
    }

    // A w x h rectangle with its top-left corner at window pixel (x, y), showing the texture's
    // columns u0..u1.
    static void appendWindowRect(std::vector<UiVertex>& out, float x, float y, float w, float h, float u0,
                                 float u1) {
        const float x1 = x + w, y1 = y + h;
        for (const UiVertex& v : {UiVertex{{x, y}, {u0, 0}}, UiVertex{{x1, y}, {u1, 0}}, UiVertex{{x1, y1}, {u1, 1}},
                                  UiVertex{{x, y}, {u0, 0}}, UiVertex{{x1, y1}, {u1, 1}}, UiVertex{{x, y1}, {u0, 1}}})
            out.push_back(v);
    }

    // Textured rectangles in window pixels over whatever is drawn, blended by the texture's alpha.
    void drawWindowTexture(GLuint texture, const std::vector<UiVertex>& vertices, int width, int height) {
        if (vertices.empty()) return;
        glBindBuffer(GL_ARRAY_BUFFER, ui_vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(UiVertex)), vertices.data(),
                     GL_STREAM_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        ui.use();
        glUniformMatrix4fv(ui.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(windowProjection(width, height)));
        glUniform1i(ui.uniform("u_texture"), 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        glBindVertexArray(ui_vao);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
        glBindVertexArray(0);
        glDisable(GL_BLEND);
    }

    // One pass over the rings' loops (in the space `mvp` expects): ribbons half_width pixels
    // either side of the line, in `outline` when given, else each ring's colour at `alpha`.
    // Blending and the depth state are the caller's.
    void drawRingPass(const ViewModel& model, const std::vector<std::vector<glm::vec3>>& loops, const glm::mat4& mvp,
                      int width, int height, float half_width, const Rgba* outline, float alpha) {
        ring_vertices.clear();
        for (std::size_t k = 0; k < loops.size() && k < model.rings.size(); ++k) {
            Rgba color = outline ? *outline : model.rings[k].color;
            if (!outline) color.a = alpha;
            appendRibbon(ring_vertices, loops[k], color);
        }
        if (ring_vertices.empty()) return;
        glBindBuffer(GL_ARRAY_BUFFER, ring_vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(ring_vertices.size() * sizeof(RingVertex)),
                     ring_vertices.data(), GL_STREAM_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        ring.use();
        glUniformMatrix4fv(ring.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
        glUniform2f(ring.uniform("u_viewport"), static_cast<float>(width), static_cast<float>(height));
        glUniform1f(ring.uniform("u_half_width"), half_width);
        glBindVertexArray(ring_vao);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(ring_vertices.size()));
        glBindVertexArray(0);
    }

    // The picks' rings over the 2D view: their pixels on the image as it is shown (pixel (i, j)'s
    // centre at window (x + (j + 0.5) sx, y + (i + 0.5) sy)), a dark edge under each colour band.
    void drawRings2D(const ViewModel& model, int width, int height) {
        ring_windows.assign(model.rings.size(), {});
        if (model.rings.empty()) return;
        const ImageRect r = imageRect(width, height);
        const float sx = r.width / scene->imageWidth(), sy = r.height / scene->imageHeight();
        std::vector<std::vector<glm::vec3>> loops(model.rings.size());
        for (std::size_t k = 0; k < model.rings.size(); ++k)
            for (const Eigen::Vector2d& p : model.rings[k].pixels) {
                const WindowPoint w{r.x + (static_cast<float>(p.x()) + 0.5f) * sx,
                                    r.y + (static_cast<float>(p.y()) + 0.5f) * sy};
                ring_windows[k].push_back(w);
                loops[k].emplace_back(w.x, w.y, 0.0f);
            }
        const float half = ringHalfWidth(width, height);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        const glm::mat4 mvp = windowProjection(width, height);
        drawRingPass(model, loops, mvp, width, height, half + std::max(1.0f, 0.6f * half), &kRingOutline, 1.0f);
        drawRingPass(model, loops, mvp, width, height, half, nullptr, 1.0f);
        glDisable(GL_BLEND);
    }

    // The picks' rings in 3D, already lifted over the ground (ViewModel): depth tested against
    // the cloud and planes, with a faint pass first so that a ring the cloud hides can be found.
    void drawRings3D(const ViewModel& model, const glm::mat4& mvp, int width, int height) {
        ring_windows.assign(model.rings.size(), {});
        if (model.rings.empty()) return;
        std::vector<std::vector<glm::vec3>> loops(model.rings.size());
        for (std::size_t k = 0; k < model.rings.size(); ++k)
            for (const Eigen::Vector3d& p : model.rings[k].points) {
                loops[k].push_back(toGlm(p));
                const glm::vec4 c = mvp * glm::vec4(loops[k].back(), 1.0f);
                if (c.w > 0.0f)
                    ring_windows[k].push_back({(c.x / c.w * 0.5f + 0.5f) * width, (0.5f - c.y / c.w * 0.5f) * height});
            }
        const float half = ringHalfWidth(width, height);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);  // the outline and the band lie at one depth: neither may hide the other
        glDisable(GL_DEPTH_TEST);
        drawRingPass(model, loops, mvp, width, height, half, nullptr, kHiddenRingAlpha);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        drawRingPass(model, loops, mvp, width, height, half + std::max(1.0f, 0.6f * half), &kRingOutline, 1.0f);
        drawRingPass(model, loops, mvp, width, height, half, nullptr, 1.0f);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }

    // Each ring's rank beside it, from one texture holding the labels of ranks 1..kTopPickCount.
    void drawRankLabels(const ViewModel& model, int width, int height) {
        if (model.rings.empty()) return;
        const int scale = rankLabelScale(width, height);
        if (!label_texture || scale != label_scale) {
            std::vector<RgbaImage> labels;
            for (int k = 0; k < kTopPickCount; ++k) labels.push_back(drawRankLabel(k + 1, kPickColors[k], scale));
            label_width = labels[0].width;
            label_height = labels[0].height;
            RgbaImage atlas(label_width * kTopPickCount, label_height);
            for (int k = 0; k < kTopPickCount; ++k)
                for (int y = 0; y < label_height; ++y)
                    std::copy(labels[k].at(0, y), labels[k].at(0, y) + 4 * label_width, atlas.at(k * label_width, y));
            if (!label_texture) glGenTextures(1, &label_texture);
            glBindTexture(GL_TEXTURE_2D, label_texture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, atlas.width, atlas.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         atlas.rgba.data());
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            label_scale = scale;
        }
        std::vector<UiVertex> v;
        for (std::size_t k = 0; k < model.rings.size() && k < ring_windows.size(); ++k) {
            const int rank = model.rings[k].rank;
            if (ring_windows[k].empty() || rank < 1 || rank > kTopPickCount) continue;
            const std::optional<WindowPoint> at =
                placeRankLabel(ring_windows[k], label_width, label_height, width, height);
            if (!at) continue;
            appendWindowRect(v, std::round(at->x), std::round(at->y), static_cast<float>(label_width),
                             static_cast<float>(label_height), static_cast<float>(rank - 1) / kTopPickCount,
                             static_cast<float>(rank) / kTopPickCount);
        }
        drawWindowTexture(label_texture, v, width, height);
    }

    void draw(const ViewState& view, int width, int height) {
        // A window shares the context with ImGui and whatever else: set every state this relies on.
        glViewport(0, 0, width, height);
        glDisable(GL_SCISSOR_TEST);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);  // a plane's winding depends on the side it is seen from
        glDisable(GL_STENCIL_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (!scene || width <= 0 || height <= 0) return;
        const ViewModel model = buildViewModel(analysis, view);
        if (view.mode == ViewMode::View2D) {
            glDisable(GL_DEPTH_TEST);
            buildImageQuads(model, view, width, height);
            drawQuads(cell2d, windowProjection(width, height));
            if (!model.overlay_cells.empty()) {
                // Figure 33: the selected cells' points and planes, seen by the 3D camera.
                glEnable(GL_DEPTH_TEST);
                glDepthFunc(GL_LEQUAL);
                const glm::mat4 mvp = cameraMatrix(view.camera, width, height);
                drawPoints(points, mvp, view.point_size, &model.overlay_cells);
                buildPlaneQuads(model, model.overlay_cells, false, view.camera);
                drawPlanes(plane, mvp);
            }
            drawRings2D(model, width, height);
        } else {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LEQUAL);
            const glm::mat4 mvp = cameraMatrix(view.camera, width, height);
            drawPoints(points, mvp, view.point_size, nullptr, view.max_points);
            if (!model.plane_cells.empty()) {
                buildPlaneQuads(model, model.plane_cells, true, view.camera);
                drawPlanes(plane, mvp);
            }
            drawRings3D(model, mvp, width, height);
        }
        drawRankLabels(model, width, height);
        if (view.show_color_bar) {
            // The bar keeps off what the operator must see: the rings with their labels and, in
            // 2D, the selected and picked cells.
            std::vector<WindowRect> avoid;
            for (const std::vector<WindowPoint>& ring_window : ring_windows)
                if (!ring_window.empty())
                    avoid.push_back(boundsOf(ring_window, static_cast<float>(label_height + label_width)));
            if (view.mode == ViewMode::View2D) {
                const ImageRect r = imageRect(width, height);
                const float sx = r.width / scene->imageWidth(), sy = r.height / scene->imageHeight();
                for (const CellView& cell : model.cells)
                    if (cell.selected || (view.color == ColorMode::TopPicks && cell.pick_rank > 0))
                        avoid.push_back({r.x + cell.pixels.x0 * sx, r.y + cell.pixels.y0 * sy,
                                         r.x + cell.pixels.x1 * sx, r.y + cell.pixels.y1 * sy});
            }
            drawColorBar(model, width, height, avoid);
        }
        glDisable(GL_DEPTH_TEST);
    }

    void preparePickTarget(int width, int height) {
        if (pick_fbo && width == pick_width && height == pick_height) return;
        if (!pick_fbo) {
            glGenFramebuffers(1, &pick_fbo);
            glGenRenderbuffers(1, &pick_ids);
            glGenRenderbuffers(1, &pick_depth);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, pick_ids);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_R32UI, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, pick_depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, pick_fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, pick_ids);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, pick_depth);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw Error("the picking framebuffer (R32UI + depth) is not supported by this GL");
        pick_width = width;
        pick_height = height;
    }

    std::optional<CellId> pick(const ViewState& view, int width, int height, int x, int y) {
        if (!scene || width <= 0 || height <= 0 || x < 0 || y < 0 || x >= width || y >= height)
            return std::nullopt;
        SavedTargets saved;
        preparePickTarget(width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, pick_fbo);
        glViewport(0, 0, width, height);
        const int radius = view.mode == ViewMode::View3D ? kPickRadius3D : 0;
        const int gl_y = height - 1 - y;  // GL rows count from the bottom
        const int rx0 = std::max(x - radius, 0), ry0 = std::max(gl_y - radius, 0);
        const int rx1 = std::min(x + radius + 1, width), ry1 = std::min(gl_y + radius + 1, height);
        // Only the pixels around the click are rasterised.
        glEnable(GL_SCISSOR_TEST);
        glScissor(rx0, ry0, rx1 - rx0, ry1 - ry0);
        glDisable(GL_CULL_FACE);
        glDisable(GL_STENCIL_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        const GLuint zero[4] = {0, 0, 0, 0};
        glClearBufferuiv(GL_COLOR, 0, zero);
        glDepthMask(GL_TRUE);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDisable(GL_BLEND);

        const ViewModel model = buildViewModel(analysis, view);
        if (view.mode == ViewMode::View2D) {
            glDisable(GL_DEPTH_TEST);
            buildImageQuads(model, view, width, height);
            drawQuads(cell_id, windowProjection(width, height));
        } else {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LEQUAL);
            const glm::mat4 mvp = cameraMatrix(view.camera, width, height);
            drawPoints(points_id, mvp, view.point_size, nullptr, view.max_points);
            if (!model.plane_cells.empty()) {
                buildPlaneQuads(model, model.plane_cells, false, view.camera);
                drawPlanes(cell_id, mvp);
            }
            glDisable(GL_DEPTH_TEST);
        }
        std::vector<GLuint> ids(static_cast<std::size_t>((rx1 - rx0) * (ry1 - ry0)), 0);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(rx0, ry0, rx1 - rx0, ry1 - ry0, GL_RED_INTEGER, GL_UNSIGNED_INT, ids.data());

        GLuint best = 0;
        int best_d2 = 1 << 30;
        for (int py = ry0; py < ry1; ++py)
            for (int px = rx0; px < rx1; ++px) {
                const GLuint id = ids[static_cast<std::size_t>((py - ry0) * (rx1 - rx0) + (px - rx0))];
                const int d2 = (px - x) * (px - x) + (py - gl_y) * (py - gl_y);
                if (id != 0 && d2 < best_d2) {
                    best = id;
                    best_d2 = d2;
                }
            }
        if (best == 0 || best > analysis.cells.size() || analysis.cols() <= 0) return std::nullopt;
        const int index = static_cast<int>(best - 1);
        return CellId{index / analysis.cols(), index % analysis.cols()};
    }
};

namespace {

// What the view needs of an analysis (see Impl::analysis), into `kept`, reusing its storage.
void keepForView(const GridAnalysis& from, GridAnalysis& kept) {
    kept.options = from.options;
    kept.cells = from.cells;
    kept.sites = from.sites;
    kept.ground = from.ground;
    kept.camera = from.camera;
    kept.binning = GridBinning();
    GroundMap& map = kept.map;
    map.resolution_m = from.map.resolution_m;
    map.origin = from.map.origin;
    map.width = from.map.width;
    map.height = from.map.height;
    map.grid_cols = from.map.grid_cols;
    map.state = from.map.state;
    map.cell = from.map.cell;
}

}  // namespace

Renderer::Renderer(std::optional<std::filesystem::path> shader_dir)
    : impl_(std::make_unique<Impl>(shader_dir)) {}
Renderer::~Renderer() = default;

void Renderer::setScene(const Scene& scene, const GridAnalysis& analysis) {
    auto buffers = std::make_unique<SceneBuffers>(scene, analysis.rows(), analysis.cols());
    impl_->scene = std::move(buffers);
    keepForView(analysis, impl_->analysis);
}

bool Renderer::hasScene() const { return impl_->scene != nullptr; }

bool Renderer::setAnalysis(const GridAnalysis& analysis) {
    if (!impl_->scene || analysis.rows() != impl_->analysis.rows() ||
        analysis.cols() != impl_->analysis.cols())
        return false;
    keepForView(analysis, impl_->analysis);
    return true;
}

void Renderer::draw(const ViewState& view, int width, int height) { impl_->draw(view, width, height); }

std::optional<CellId> Renderer::pick(const ViewState& view, int width, int height, int x, int y) {
    return impl_->pick(view, width, height, x, y);
}

Renderer::ImageRect Renderer::imageRect(int width, int height) const {
    return impl_->imageRect(width, height);
}

}  // namespace landsite
