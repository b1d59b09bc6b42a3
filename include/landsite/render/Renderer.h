#pragma once
// The OpenGL 3.3 core back end: uploads a scene and its analysis, draws a ViewState into whatever
// framebuffer is bound, and picks cells through an ID buffer. It knows nothing of windows: the
// GLFW app and the EGL offscreen context both make a context current and call it.
//
// Every member function needs the GL context that was current at construction to be current.
#include <filesystem>
#include <memory>
#include <optional>
#include <span>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Scene.h"
#include "landsite/render/ColorBarImage.h"
#include "landsite/render/ImageView.h"
#include "landsite/render/ViewState.h"

namespace landsite {

class Renderer {
public:
    // Compiles and links the shaders: those built in (Shaders.h), or the files of shader_dir when
    // one is given (shaderDirOverride()). Throws Error naming the shader and quoting the driver's
    // log when one is missing or does not compile, or when the context is older than OpenGL 3.3.
    explicit Renderer(std::optional<std::filesystem::path> shader_dir = std::nullopt);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Uploads the image as a texture and the points, cell quads and planes as buffers. Call again
    // whenever the scene or its analysis changes; the old buffers are replaced. The renderer keeps
    // its own copy of what it needs, so both arguments may die after the call.
    void setScene(const Scene& scene, const GridAnalysis& analysis);
    bool hasScene() const;
    // Replaces only the analysis (verdicts, colours, planes, sites) and keeps the uploaded image
    // and points, which is cheap: for a change of limits on the same grid. Returns false, changing
    // nothing, when there is no scene or the grid's rows x cols differ (the points are sorted by
    // cell: call setScene then).
    bool setAnalysis(const GridAnalysis& analysis);

    // Draws `view` into the framebuffer bound now, over the viewport (0, 0, width, height).
    // Without a scene it clears to the background colour. `covered`: rectangles of the viewport
    // (pixels, origin top left) that the caller draws over afterwards, such as the viewer's
    // status bar; the legend keeps out of them where a corner allows.
    void draw(const ViewState& view, int width, int height, std::span<const WindowRect> covered = {});

    // The cell under window pixel (x, y) (origin top left, as GLFW's cursor) in the view that
    // draw(view, width, height) shows, found by drawing cell ids into an offscreen R32UI buffer
    // with the depth test on, so that the nearest plane or point wins. In 3D a point counts as its
    // cell; a click within 3 pixels of something takes the nearest. Nothing there: nullopt.
    // Leaves the framebuffer binding and viewport as it found them.
    std::optional<CellId> pick(const ViewState& view, int width, int height, int x, int y);

    // The window rectangle the image occupies in the 2D view at this viewport size: the image is
    // scaled to fit and centred, so at width x height equal to the image's it is (0, 0, w, h),
    // then zoomed and panned by `view` (ViewState::image; the default: as fitted).
    using ImageRect = landsite::ImageRect;
    ImageRect imageRect(int width, int height, const ImageView& view = {}) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The background colour the renderer clears to (linear 0..1 RGB).
inline constexpr float kBackground[3] = {0.09f, 0.10f, 0.12f};

}  // namespace landsite
