#include "landsite/render/Renderer.h"

#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include "CellPicking.h"
#include "CellQuadPass.h"
#include "ColorBarPass.h"
#include "MarkPass.h"
#include "PickTarget.h"
#include "PlanePatch.h"
#include "PointPass.h"
#include "RankLabelPass.h"
#include "RingPass.h"
#include "SceneBuffers.h"
#include "ViewTransforms.h"
#include "WindowGeometry.h"
#include "WindowTexturePass.h"
#include "landsite/core/Error.h"
#include "landsite/render/ViewModel.h"

namespace landsite {
namespace {

void requireOpenGl33() {
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33)
        throw Error("the renderer needs OpenGL 3.3 core; this context is " + std::to_string(major) + "." +
                    std::to_string(minor));
}

// A window shares the context with ImGui and whatever else: set every state this relies on.
void resetDrawState(int width, int height) {
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);  // a plane's winding depends on the side it is seen from
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
}

// The depth test on, the nearest fragment winning; one drawn again at its depth passes too.
void depthTestNearest() {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
}

// What the view needs of an analysis (see Renderer::Impl::analysis), into `kept`, reusing its
// storage.
void keepForView(const GridAnalysis& from, GridAnalysis& kept) {
    kept.options = from.options;
    kept.cells = from.cells;
    kept.sites = from.sites;
    kept.nearest_miss = from.nearest_miss;
    // Of the elevation map, what the map layers (F6..F8) and a miss's squares show: not the
    // per-point cells, which are as many as the points.
    const ElevationMap& em = from.elevation;
    ElevationMap& km = kept.elevation;
    km.resolution_m = em.resolution_m;
    km.origin = em.origin;
    km.width = em.width;
    km.height = em.height;
    km.count = em.count;
    km.mean_m = em.mean_m;
    km.filled = em.filled;
    km.in_view = em.in_view;
    FootprintMap& kf = kept.footprints;
    kf.width = from.footprints.width;
    kf.height = from.footprints.height;
    kf.has_plane = from.footprints.has_plane;
    kf.plane_height_m = from.footprints.plane_height_m;
    kf.p_safe = from.footprints.p_safe;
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

// The pose whose eye is the reference camera's (the camera frame's origin, looking along +z): what
// the 2D overlay's planes are lifted towards.
const CameraPose kReferenceCamera{};

}  // namespace

// The passes are made in the order of the shaders they compile (cell, points, ui, ring), so that a
// shader folder lacking every file gets the same error every time: the first file's.
struct Renderer::Impl {
    CellQuadPass cells;
    PointPass points;
    WindowTexturePass window;
    RingPass rings;
    MarkPass marks;
    ColorBarPass color_bar;
    RankLabelPass rank_labels;
    PickTarget pick_target;

    std::unique_ptr<SceneBuffers> scene;
    // What the view shows of the analysis: options, cells, sites, the ground frame and camera
    // model, the nearest miss, the elevation map's heights and coverage and the footprints' planes
    // and p_safe (the map layers), and of the ground map its geometry, states and cells (what the
    // picks' discs cover); not the binning nor the maps' other layers.
    GridAnalysis analysis;
    DepthRange overlay_depth;  // the 2D overlay's near and far, from the scene's points
    // The scene's point positions, indexed as scene.points, kept so that a new analysis of the same
    // scene (setAnalysis) can find its planes' patches from its binning; and those patches.
    std::vector<Eigen::Vector3f> positions;
    std::vector<PlanePatch> patches;

    // The view model of the last frame, rebuilt only when the analysis or what it reads of the
    // view changes (a drag or a zoom does not): a map layer's squares are thousands.
    ViewModel model;
    ViewState model_view;
    bool model_valid = false;

    const ViewModel& viewModel(const ViewState& view) {
        if (!model_valid || !sameViewModel(view, model_view)) {
            model = buildViewModel(analysis, view);
            model_view = view;
            model_valid = true;
        }
        return model;
    }

    explicit Impl(const std::optional<std::filesystem::path>& shader_dir)
        : cells(shader_dir), points(shader_dir), window(shader_dir), rings(shader_dir), marks(shader_dir) {}

    ImagePlacement imagePlacement(const ImageView& view, int width, int height) const {
        return placeImage(scene->imageWidth(), scene->imageHeight(), width, height, view);
    }

    // The 2D view: the tinted image, the selected cells' points and planes over it (Figure 33),
    // the rings. Returns the rings in window pixels.
    std::vector<std::vector<WindowPoint>> draw2D(const ViewModel& model, const ViewState& view, int width, int height) {
        glDisable(GL_DEPTH_TEST);
        const ImagePlacement image = imagePlacement(view.image, width, height);
        cells.drawImage(model, view, image, *scene, windowProjection(width, height), PassOutput::Colours);
        // Seen through the reference camera itself, so each point lands on the pixel it came from;
        // without a camera model there is nowhere true to put them, and nothing is drawn.
        if (!model.overlay_cells.empty() && analysis.camera.valid) {
            depthTestNearest();
            const glm::mat4 mvp = pinholeMatrix(analysis.camera, image, width, height, overlay_depth);
            points.drawCells(*scene, mvp, view.point_size, model.overlay_cells);
            cells.drawPlanes(model, analysis.cells, patches, model.overlay_cells, false, kReferenceCamera, *scene,
                             mvp, PassOutput::Colours);
            glDisable(GL_DEPTH_TEST);
            cells.drawSelectionFrames(*scene, windowProjection(width, height));
        }
        marks.draw2D(model, image, width, height);
        return rings.draw2D(model, image, width, height);
    }

    // The 3D view's cloud and planes, in colour (the selected planes white) or as cell ids, with
    // the depth test on. Returns the camera's matrix.
    glm::mat4 drawCloudAndPlanes(const ViewModel& model, const ViewState& view, int width, int height,
                                 PassOutput output) {
        depthTestNearest();
        const glm::mat4 mvp = cameraMatrix(view.camera, width, height);
        points.drawCloud(*scene, mvp, view.point_size, view.max_points, output);
        if (!model.plane_cells.empty())
            cells.drawPlanes(model, analysis.cells, patches, model.plane_cells, output == PassOutput::Colours,
                             view.camera, *scene, mvp, output);
        return mvp;
    }

    // The 3D view: the cloud, the planes, the rings. Returns the rings in window pixels.
    std::vector<std::vector<WindowPoint>> draw3D(const ViewModel& model, const ViewState& view, int width, int height) {
        const glm::mat4 mvp = drawCloudAndPlanes(model, view, width, height, PassOutput::Colours);
        marks.draw3D(model, mvp);
        return rings.draw3D(model, mvp, width, height);
    }

    void draw(const ViewState& view, int width, int height, std::span<const WindowRect> covered) {
        resetDrawState(width, height);
        glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (!scene || width <= 0 || height <= 0) return;
        const ViewModel& model = viewModel(view);
        const bool flat = view.mode == ViewMode::View2D;
        const std::vector<std::vector<WindowPoint>> ring_windows =
            flat ? draw2D(model, view, width, height) : draw3D(model, view, width, height);
        rank_labels.draw(model, ring_windows, width, height, window);
        if (view.show_color_bar) {
            const ImagePlacement image = imagePlacement(view.image, width, height);
            const float ring_margin = static_cast<float>(rank_labels.labelHeight() + rank_labels.labelWidth());
            std::vector<WindowRect> avoid =
                colorBarAvoidRects(model, view, ring_windows, ring_margin, flat ? &image : nullptr);
            avoid.insert(avoid.end(), covered.begin(), covered.end());
            color_bar.draw(model.bar, width, height, avoid, window);
        }
        glDisable(GL_DEPTH_TEST);
    }

    // The cell ids of what draw() shows (the 2D view's cells; the 3D view's points and planes)
    // into the bound pick target.
    void drawCellIds(const ViewModel& model, const ViewState& view, int width, int height) {
        if (view.mode == ViewMode::View2D) {
            glDisable(GL_DEPTH_TEST);
            cells.drawImage(model, view, imagePlacement(view.image, width, height), *scene,
                            windowProjection(width, height), PassOutput::CellIds);
            return;
        }
        drawCloudAndPlanes(model, view, width, height, PassOutput::CellIds);
        glDisable(GL_DEPTH_TEST);
    }

    std::optional<CellId> pick(const ViewState& view, int width, int height, int x, int y) {
        if (!scene || width <= 0 || height <= 0 || x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
        SavedTargets saved;
        const int radius = view.mode == ViewMode::View3D ? kPickRadius3D : 0;
        const PickWindow around = pickWindowAround(x, y, radius, width, height);
        pick_target.bind(width, height, around);
        drawCellIds(viewModel(view), view, width, height);
        return cellOfPickId(nearestPickId(pick_target.read(around), around), analysis.cells.size(), analysis.cols());
    }
};

Renderer::Renderer(std::optional<std::filesystem::path> shader_dir) {
    requireOpenGl33();
    impl_ = std::make_unique<Impl>(shader_dir);
}
Renderer::~Renderer() = default;

void Renderer::setScene(const Scene& scene, const GridAnalysis& analysis) {
    auto buffers = std::make_unique<SceneBuffers>(scene, analysis.rows(), analysis.cols());
    impl_->scene = std::move(buffers);
    impl_->overlay_depth = depthRangeOf(scene.points);
    impl_->positions.resize(scene.points.size());
    for (std::size_t k = 0; k < scene.points.size(); ++k)
        impl_->positions[k] = Eigen::Vector3f(scene.points[k].x, scene.points[k].y, scene.points[k].z);
    impl_->patches = planePatches(impl_->positions, analysis);
    keepForView(analysis, impl_->analysis);
    impl_->model_valid = false;
}

bool Renderer::hasScene() const { return impl_->scene != nullptr; }

bool Renderer::setAnalysis(const GridAnalysis& analysis) {
    if (!impl_->scene || analysis.rows() != impl_->analysis.rows() || analysis.cols() != impl_->analysis.cols())
        return false;
    impl_->patches = planePatches(impl_->positions, analysis);
    keepForView(analysis, impl_->analysis);
    impl_->model_valid = false;
    return true;
}

void Renderer::draw(const ViewState& view, int width, int height, std::span<const WindowRect> covered) {
    impl_->draw(view, width, height, covered);
}

std::optional<CellId> Renderer::pick(const ViewState& view, int width, int height, int x, int y) {
    return impl_->pick(view, width, height, x, y);
}

Renderer::ImageRect Renderer::imageRect(int width, int height, const ImageView& view) const {
    if (!impl_->scene || width <= 0 || height <= 0) return {};
    return impl_->imagePlacement(view, width, height).rect;
}

}  // namespace landsite
