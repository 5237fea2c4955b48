#include "geo/Geodesy.h"
#include "plan/ShipPosition.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace passage::core;

namespace {

Leg leg(LatLon from, LatLon to, double start_h, double duration_h, double rpm)
{
    Leg l;
    l.from = from;
    l.to = to;
    l.start_h = start_h;
    l.duration_h = duration_h;
    l.rpm = rpm;
    l.distance_nm = geodesicInverse(from, to).distance_m / 1852.0;
    l.sog_kn = l.distance_nm / duration_h;
    return l;
}

/// East along the equator for 10 h, then north along 1°E for 5 h.
StrategyResult lRoute()
{
    StrategyResult r;
    r.strategy = Strategy::VariableRpm;
    r.feasible = true;
    r.legs = {leg({0.0, 0.0}, {0.0, 1.0}, 0.0, 10.0, 70.0), leg({0.0, 1.0}, {1.0, 1.0}, 10.0, 5.0, 80.0)};
    r.eta_h = 15.0;
    return r;
}

double lonDifference(double a, double b)
{
    return std::remainder(a - b, 360.0);
}

} // namespace

TEST(ShipPosition, HalfwayAlongTheEquatorIsHalfTheLongitude)
{
    // The equator is a geodesic and distance along it is linear in longitude,
    // so at 5 h of a 10 h leg from 0° to 1°E the ship is at 0°, 0.5°E, heading 090°.
    const auto s = shipPositionAt(lRoute(), 5.0);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->leg, 0);
    EXPECT_NEAR(s->position.lat_deg, 0.0, 1e-9);
    EXPECT_NEAR(s->position.lon_deg, 0.5, 1e-9);
    EXPECT_NEAR(s->course_deg, 90.0, 1e-6);
    EXPECT_DOUBLE_EQ(s->rpm, 70.0);
    EXPECT_FALSE(s->arrived);
}

TEST(ShipPosition, SecondLegByDistanceAlongTheMeridian)
{
    // 2.5 h into the 5 h northbound leg: half its meridian arc by distance,
    // which near the equator is within 0.001° of 0.5°N (a degree of
    // latitude there is 110.6 km and changes by under 0.01 % over it).
    const auto s = shipPositionAt(lRoute(), 12.5);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->leg, 1);
    EXPECT_NEAR(s->position.lon_deg, 1.0, 1e-9);
    const double half_m = geodesicInverse({0.0, 1.0}, {1.0, 1.0}).distance_m / 2.0;
    EXPECT_NEAR(geodesicInverse({0.0, 1.0}, s->position).distance_m, half_m, 1e-3);
    EXPECT_NEAR(s->position.lat_deg, 0.5, 1e-3);
    EXPECT_NEAR(s->course_deg, 0.0, 1e-6);
    EXPECT_DOUBLE_EQ(s->rpm, 80.0);
}

TEST(ShipPosition, AtTheJoinTheNextLegStarts)
{
    const auto s = shipPositionAt(lRoute(), 10.0);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->leg, 1);
    EXPECT_NEAR(s->position.lat_deg, 0.0, 1e-9);
    EXPECT_NEAR(s->position.lon_deg, 1.0, 1e-9);
}

TEST(ShipPosition, BeforeDepartureAndAfterArrival)
{
    const auto before = shipPositionAt(lRoute(), -3.0);
    ASSERT_TRUE(before);
    EXPECT_EQ(before->leg, 0);
    EXPECT_NEAR(before->position.lon_deg, 0.0, 1e-12);
    EXPECT_FALSE(before->arrived);

    for (double t : {15.0, 100.0}) {
        const auto after = shipPositionAt(lRoute(), t);
        ASSERT_TRUE(after);
        EXPECT_TRUE(after->arrived) << t;
        EXPECT_EQ(after->leg, 1);
        EXPECT_NEAR(after->position.lat_deg, 1.0, 1e-12);
        EXPECT_NEAR(after->position.lon_deg, 1.0, 1e-12);
    }
}

TEST(ShipPosition, CrossesThe180thMeridianTheShortWay)
{
    // 179.5°E to 179.5°W at 40°N: halfway the ship is on the 180° meridian
    // (a naive average of the longitudes would put it at 0°, in Europe).
    StrategyResult r;
    r.legs = {leg({40.0, 179.5}, {40.0, -179.5}, 0.0, 4.0, 75.0)};
    const auto s = shipPositionAt(r, 2.0);
    ASSERT_TRUE(s);
    EXPECT_NEAR(lonDifference(s->position.lon_deg, 180.0), 0.0, 1e-6);
    // The geodesic bulges poleward of the parallel: its vertex is north of 40°N.
    EXPECT_GT(s->position.lat_deg, 40.0);
    EXPECT_LT(s->position.lat_deg, 40.01);
    EXPECT_NEAR(s->course_deg, 90.0, 1e-6);   // eastward at the vertex
}

TEST(ShipPosition, NothingWithoutLegsOrTime)
{
    StrategyResult infeasible;
    EXPECT_FALSE(shipPositionAt(infeasible, 1.0));
    EXPECT_FALSE(shipPositionAt(lRoute(), std::nan("")));
}
