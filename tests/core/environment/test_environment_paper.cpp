#include "environment/PaperEnvironment.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace passage::core;

namespace {
PaperEnvironment paper(bool radians)
{
    PaperEnvironment::Settings s;
    s.anglesInRadians = radians;
    return PaperEnvironment(s);
}
} // namespace

// BN = 3 + round(3.3 cos(lat) sin(lon)).
TEST(PaperEnvironment, BeaufortDegrees)
{
    const auto e = paper(false);
    // 35 N 140 E: 3.3·cos35°·sin140° = 1.7376 → 2 → BN 5 (off Japan).
    EXPECT_DOUBLE_EQ(e.beaufort({35.0, 140.0}), 5.0);
    // 38 N 123 W: 3.3·cos38°·sin(−123°) = −2.1809 → −2 → BN 1 (off California).
    EXPECT_DOUBLE_EQ(e.beaufort({38.0, -123.0}), 1.0);
    EXPECT_DOUBLE_EQ(e.beaufort({0.0, 90.0}), 6.0);
    // Round half away from zero: 3.3·cos(60°)·sin(lon) = 0.5 at sin(lon) = 0.30303.
    const double lon = std::asin(0.5 / (3.3 * 0.5)) * 180.0 / 3.14159265358979323846;
    EXPECT_DOUBLE_EQ(e.beaufort({60.0, lon + 1e-9}), 4.0);
    EXPECT_DOUBLE_EQ(e.beaufort({60.0, -lon - 1e-9}), 2.0);
}

TEST(PaperEnvironment, BeaufortRadians)
{
    const auto e = paper(true);
    // cos(35)·sin(140) with the numbers as radians: −0.90369 · 0.98023 = −0.88582 → −2.923 → −3 → BN 0.
    EXPECT_DOUBLE_EQ(e.beaufort({35.0, 140.0}), 0.0);
    // cos(40)·sin(−150): −0.66694 · 0.71488 = −0.47678 → −1.573 → −2 → BN 1.
    EXPECT_DOUBLE_EQ(e.beaufort({40.0, -150.0}), 1.0);
    // The field changes within a few degrees, the degree field does not.
    EXPECT_NE(e.beaufort({40.0, 170.0}), e.beaufort({40.0, 172.0}));
}

// The gyre turns clockwise around 40 N 180: eastward north of the centre,
// westward south of it, southward east of it; 0.2 m/s everywhere but the centre.
TEST(PaperEnvironment, GyreCurrent)
{
    const auto e = paper(true);
    const Conditions north = e.at({45.0, 180.0}, 0.0);
    EXPECT_NEAR(north.currentEast_mps, 0.2, 1e-12);
    EXPECT_NEAR(north.currentNorth_mps, 0.0, 1e-12);
    const Conditions south = e.at({35.0, -180.0}, 0.0);
    EXPECT_NEAR(south.currentEast_mps, -0.2, 1e-12);
    const Conditions east = e.at({40.0, -160.0}, 0.0);
    EXPECT_NEAR(east.currentNorth_mps, -0.2, 1e-12);
    EXPECT_NEAR(east.currentEast_mps, 0.0, 1e-12);
    const Conditions west = e.at({40.0, 160.0}, 0.0);
    EXPECT_NEAR(west.currentNorth_mps, 0.2, 1e-12);
    const Conditions other = e.at({50.0, 150.0}, 0.0);
    EXPECT_NEAR(std::hypot(other.currentEast_mps, other.currentNorth_mps), 0.2, 1e-12);
    // Tangent of the ellipse: at x = 20° lon, y = 7.5° lat (semi-axes 40, 15)
    // the chart direction is (a·y/b, −b·x/a) = (20, −7.5); on the ground the
    // longitude part shrinks by cos(47.5°).
    const Conditions t = e.at({47.5, -160.0}, 0.0);
    EXPECT_NEAR(t.currentNorth_mps / t.currentEast_mps, -7.5 / (20.0 * std::cos(47.5 * 3.14159265358979323846 / 180.0)), 1e-9);
    EXPECT_DOUBLE_EQ(e.at({40.0, 180.0}, 0.0).currentEast_mps, 0.0);
}
