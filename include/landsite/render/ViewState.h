#pragma once
// What the operator has chosen to see. A plain struct: the input handlers (app/InputMap) change it,
// the renderer only reads it, and tests drive it without a window.
#include <set>
#include <utility>

namespace landsite {

enum class ViewMode { View2D, View3D };
// F1..F4 as the thesis, plus the top-picks mode it left unwritten, and the elevation map's layers
// (F6..F8): each map cell's height, its footprint's p_safe, and the ground it holds no point for.
enum class ColorMode { Slope, Neighbor, Threshold, Kurtosis, TopPicks, Elevation, PSafe, Unseen };
inline constexpr ColorMode kColorModes[] = {ColorMode::Slope,    ColorMode::Neighbor,  ColorMode::Threshold,
                                            ColorMode::Kurtosis, ColorMode::TopPicks,  ColorMode::Elevation,
                                            ColorMode::PSafe,    ColorMode::Unseen};
// Whether the mode colours the elevation map's cells rather than the image's.
bool isMapLayer(ColorMode mode);

const char* toString(ViewMode mode);
const char* toString(ColorMode mode);

// The thesis's Cam: translation and Euler angles of the scene in front of the eye, plus the
// projection. Angles in degrees. The view is the thesis's
//   eye = diag(1, -1, -1) * (T + Rx(pitch) Ry(yaw) Rz(roll) (p - pivot))
// for a point p in the camera frame (x right, y down, z forward), T = (x, y, z). With the pivot at
// the origin this is exactly DrawScene's matrix stack; fitCameraToScene puts the pivot at the
// cloud's centre so that the rotation keys turn the cloud about itself, not about the lens.
struct CameraPose {
    float x = 0, y = 0, z = 0;
    float roll = 0, pitch = 0, yaw = 0;
    bool perspective = true;
    float fov_deg = 45.0f;  // vertical; the orthographic view shows as much at the pivot's depth
    float pivot_x = 0, pivot_y = 0, pivot_z = 0;  // metres, camera frame
};

using CellId = std::pair<int, int>;  // (row, col)

// The 2D view's zoom and pan over the image as fitted to the viewport (ImageView.h does the
// arithmetic). Pan is in widths and heights of the fitted image rather than pixels, so that a
// resized window keeps showing the same part of the image.
struct ImageView {
    float zoom = 1.0f;  // 1: the whole image fitted to the viewport
    float pan_x = 0.0f, pan_y = 0.0f;  // the image's centre moved off the fitted centre (x right, y down)
};

struct ViewState {
    ViewMode mode = ViewMode::View2D;  // 2D at start, as the thesis
    ColorMode color = ColorMode::Threshold;
    bool overlay3d = true;       // key 5: selected cells' points and planes over the 2D view
    bool show_planes = true;     // key B (3D)
    bool sticky_selection = true;  // key T
    bool show_help = false;      // key H
    float point_size = 2.0f;     // +/- keys
    CameraPose camera;           // the current pose
    CameraPose home;             // what key 0 returns to (fitted to the cloud on load)
    ImageView image;             // the 2D view's zoom and pan (the wheel and a drag in 2D; key 0 resets)
    std::set<CellId> selection;  // drawn in kSelectedColor
    bool has_last_selected = false;
    CellId last_selected{0, 0};  // its figures go in the title bar
    // How strongly the colour mode tints the image in the 2D view (0: the bare image, no grid). From
    // 0.45 up each cell shows its legend swatch's colour over the photo's texture, which fades out
    // towards 1 (the flat swatch); below it the photo shows through (shaders/cell2d.frag).
    float tint_opacity = 0.45f;
    bool show_color_bar = true;  // the legend in the top-right corner
    // 3D: draw at most this many points of the cloud (an even subsample: every k-th point of each
    // cell), 0 for all of them. A software GL (llvmpipe) draws a few million points a second, so a
    // window on such a machine wants a budget; selected cells' overlays are always drawn whole.
    int max_points = 0;
};

}  // namespace landsite
