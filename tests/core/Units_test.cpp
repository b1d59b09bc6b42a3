#include "landsite/core/Units.h"

#include <cmath>

#include <gtest/gtest.h>

namespace landsite {
namespace {

TEST(Units, DegreesAndRadiansAreInverse) {
    EXPECT_DOUBLE_EQ(radians(180.0), kPi);
    EXPECT_DOUBLE_EQ(degrees(kPi / 2), 90.0);
    EXPECT_NEAR(std::tan(radians(45.0)), 1.0, 1e-15);
    for (double d : {-721.5, -90.0, 0.0, 0.1, 13.07, 359.9}) EXPECT_NEAR(degrees(radians(d)), d, 1e-12) << d;
}

TEST(Units, PiIsTheDoubleNearestPi) {
    // A short pi (3.14159265f) once crept in: the float is 8.7e-8 off, the double 1.2e-16.
    EXPECT_EQ(kPi, 3.14159265358979323846);
    EXPECT_NE(kPi, static_cast<double>(3.14159265f));
}

}  // namespace
}  // namespace landsite
