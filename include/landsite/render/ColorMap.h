#pragma once
// The colours of the view: viridis for the continuous figures (perceptually uniform, readable with
// the common colour-vision deficiencies and in grey), fixed colours for verdicts and selection.
#include <cstdint>

namespace landsite {

struct Rgba {
    float r = 0, g = 0, b = 0, a = 1;  // 0..1, sRGB-encoded as displayed
    friend bool operator==(const Rgba&, const Rgba&) = default;
};

// Matplotlib's viridis, its 256 entries, t clamped to [0, 1] and interpolated between entries
// (t = k / 255 is entry k exactly).
Rgba viridis(double t);

// Threshold mode (F3): Okabe and Ito's blue and vermilion, which every common colour-vision
// deficiency still tells apart (the thesis's green and red are one colour to a deuteranope), with a
// neutral grey for cells it could not judge. Blue for safe, the warm colour for the warning.
inline constexpr Rgba kSafeColor{0.0f / 255, 114.0f / 255, 178.0f / 255, 1.0f};
inline constexpr Rgba kUnsafeColor{213.0f / 255, 94.0f / 255, 0.0f / 255, 1.0f};
inline constexpr Rgba kUnknownColor{0.55f, 0.55f, 0.55f, 1.0f};
// A selected cell, in every mode. White: the thesis's blue is now the safe colour, and white is
// no verdict's, no pick's and no end of viridis, and far lighter than the grey of unknown.
inline constexpr Rgba kSelectedColor{1.0f, 1.0f, 1.0f, 1.0f};
// Top-picks mode: the best three sites in Okabe and Ito's yellow, sky blue and reddish purple
// (told apart with every common colour-vision deficiency, and none of them a ground's colour, as
// a silver would be on concrete); the rest dimmed.
inline constexpr Rgba kPickColors[3] = {
    {0.94f, 0.89f, 0.26f, 1.0f}, {0.34f, 0.71f, 0.91f, 1.0f}, {0.80f, 0.47f, 0.65f, 1.0f}};
// Dark grey rather than black, so that a dimmed plane still shows against the 3D background.
inline constexpr Rgba kDimmedColor{0.20f, 0.20f, 0.20f, 1.0f};
inline constexpr int kTopPickCount = 3;  // the thesis's TopPickCount
// Top-picks mode with no site: the nearest miss's circles in white (no ground's colour, and no
// pick's: there are none), and what stops it in Okabe and Ito's vermilion (an obstruction),
// reddish purple (too steep), orange (uneven: an edge, a bump, too rough), yellow (off the ground
// found) and a light grey (unseen: no points, cut by the view's edge, or too noisy to tell).
inline constexpr Rgba kMissColor{1.0f, 1.0f, 1.0f, 1.0f};
inline constexpr Rgba kObstructionColor{0.84f, 0.37f, 0.0f, 1.0f};
inline constexpr Rgba kSteepColor{0.80f, 0.47f, 0.65f, 1.0f};
inline constexpr Rgba kUnevenColor{0.90f, 0.62f, 0.0f, 1.0f};
inline constexpr Rgba kOffGroundColor{0.94f, 0.89f, 0.26f, 1.0f};
inline constexpr Rgba kUnseenColor{0.82f, 0.82f, 0.82f, 1.0f};
// The unseen map layer (F8): a one-cell gap the map filled from both sides, Okabe and Ito's bluish green.
inline constexpr Rgba kFilledColor{0.0f, 0.62f, 0.45f, 1.0f};
// A colour that leaves the 2D image as it is (tint strength is the colour's alpha): the map layers
// draw squares of their own instead of tinting the cells.
inline constexpr Rgba kNoTint{0.0f, 0.0f, 0.0f, 0.0f};

// The colour of a blocking map cell by the gravest of its MapReason bits (obstruction, steep,
// uneven, off the ground, then unseen: unknown or no plane), and that reason's legend label.
Rgba missReasonColor(std::uint8_t map_reasons);
const char* missReasonLabel(std::uint8_t map_reasons);

}  // namespace landsite
