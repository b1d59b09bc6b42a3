#pragma once
// How far apart two displayed colours look, for the tests of the view's colours: CIE76 Delta E (the
// Euclidean distance in CIELAB, D65 white; about 2.3 is a just-noticeable difference) between
// sRGB-encoded colours, and what a colour looks like with each full dichromacy (Machado, Oliveira
// and Fernandes 2009, severity 1, applied to linear RGB).
#include <algorithm>
#include <array>
#include <cmath>

#include "landsite/render/ColorMap.h"

namespace landsite::test {

using Srgb = std::array<double, 3>;  // 0..1, sRGB-encoded

inline Srgb srgbOf(const Rgba& c) { return {c.r, c.g, c.b}; }

inline double toLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
inline double toEncoded(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

inline std::array<double, 3> toLab(const Srgb& c) {
    const double r = toLinear(c[0]), g = toLinear(c[1]), b = toLinear(c[2]);
    const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
    const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
    auto f = [](double t) {
        constexpr double d = 6.0 / 29.0;
        return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
    };
    return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

inline double deltaE76(const Srgb& a, const Srgb& b) {
    const auto p = toLab(a), q = toLab(b);
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

enum class Vision { Normal, Protanopia, Deuteranopia, Tritanopia };
inline constexpr Vision kVisions[] = {Vision::Normal, Vision::Protanopia, Vision::Deuteranopia, Vision::Tritanopia};
inline const char* toString(Vision v) {
    switch (v) {
        case Vision::Normal: return "normal vision";
        case Vision::Protanopia: return "protanopia";
        case Vision::Deuteranopia: return "deuteranopia";
        case Vision::Tritanopia: return "tritanopia";
    }
    return "?";
}

inline Srgb seenWith(Vision v, const Srgb& c) {
    static constexpr double kMatrix[4][3][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
        {{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}},
        {{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}},
        {{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}}};
    const auto& m = kMatrix[static_cast<int>(v)];
    const double l[3] = {toLinear(c[0]), toLinear(c[1]), toLinear(c[2])};
    Srgb out{};
    for (int i = 0; i < 3; ++i) out[i] = toEncoded(m[i][0] * l[0] + m[i][1] * l[1] + m[i][2] * l[2]);
    return out;
}

}  // namespace landsite::test
