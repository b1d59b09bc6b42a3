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

}  // namespace landsite
