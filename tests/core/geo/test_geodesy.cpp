#include "geo/Geodesy.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace passage::core;

// model.md §6: Tokyo (34.80 N 140.20 E) to San Francisco (37.75 N 122.70 W)
// is 4476 nm on WGS84.
TEST(Geodesy, TokyoSanFranciscoDistance)
{
    const auto inv = geodesicInverse({34.80, 140.20}, {37.75, -122.70});
    EXPECT_NEAR(inv.distance_m / 1852.0, 4476.0, 1.0);
    // Heading out north-east, arriving heading south-east.
    EXPECT_GT(inv.initialBearing_deg, 30.0);
    EXPECT_LT(inv.initialBearing_deg, 70.0);
    EXPECT_GT(inv.finalBearing_deg, 90.0);
}

TEST(Geodesy, AcrossTheAntimeridian)
{
    // One degree of longitude on the equator, across 180°: 60.1 nm, due east.
    const auto inv = geodesicInverse({0.0, 179.5}, {0.0, -179.5});
    EXPECT_NEAR(inv.distance_m, 111319.49, 0.1);
    EXPECT_NEAR(inv.initialBearing_deg, 90.0, 1e-9);
    // The same in 0…360 convention.
    EXPECT_NEAR(geodesicInverse({0.0, 179.5}, {0.0, 180.5}).distance_m, 111319.49, 0.1);
    const LatLon p = geodesicDirect({0.0, 179.5}, 90.0, 111319.49);
    EXPECT_NEAR(p.lon_deg, -179.5, 1e-6);
}

TEST(Geodesy, LineIsContinuousAcross180)
{
    const auto pts = geodesicLine({34.80, 140.20}, {37.75, -122.70}, 40);
    ASSERT_EQ(pts.size(), 41U);
    int crossings = 0;
    for (size_t i = 1; i < pts.size(); ++i) {
        const double step = longitudeDifference(pts[i - 1].lon_deg, pts[i].lon_deg);
        EXPECT_GT(step, 0.0);   // always eastward
        EXPECT_LT(step, 5.0);   // no jump of 360°
        if (pts[i - 1].lon_deg > 0.0 && pts[i].lon_deg < 0.0)
            ++crossings;
        EXPECT_GE(pts[i].lon_deg, -180.0);
        EXPECT_LT(pts[i].lon_deg, 180.0);
    }
    EXPECT_EQ(crossings, 1);
    // Equal parts: each 1/40 of 4476 nm.
    const double total = geodesicInverse(pts.front(), pts.back()).distance_m;
    for (size_t i = 1; i < pts.size(); ++i)
        EXPECT_NEAR(geodesicInverse(pts[i - 1], pts[i]).distance_m, total / 40.0, 1.0);
    // The great circle to San Francisco passes north of both ends (about 48 N).
    double maxLat = 0.0;
    for (const auto& p : pts)
        maxLat = std::max(maxLat, p.lat_deg);
    EXPECT_GT(maxLat, 47.0);
    EXPECT_LT(maxLat, 50.0);
}

TEST(Geodesy, LongitudeHelpers)
{
    EXPECT_DOUBLE_EQ(normaliseLongitude(180.0), -180.0);
    EXPECT_DOUBLE_EQ(normaliseLongitude(190.0), -170.0);
    EXPECT_DOUBLE_EQ(normaliseLongitude(-190.0), 170.0);
    EXPECT_DOUBLE_EQ(longitudeDifference(179.0, -179.0), 2.0);
    EXPECT_DOUBLE_EQ(longitudeDifference(-179.0, 179.0), -2.0);
}
