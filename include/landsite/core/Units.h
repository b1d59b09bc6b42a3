#pragma once
// Angles: flags, files and reports speak degrees, the maths radians. One spelling of pi and of
// the two conversions, so that no copy carries a short pi (3.14159265f once did).
#include <numbers>

namespace landsite {

inline constexpr double kPi = std::numbers::pi;

constexpr double radians(double degrees) { return degrees * kPi / 180.0; }
constexpr double degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace landsite
