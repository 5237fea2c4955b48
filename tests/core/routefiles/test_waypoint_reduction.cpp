#include "RouteTestSupport.h"

#include "routefiles/RouteReader.h"
#include "routefiles/RouteWriter.h"
#include "routefiles/WaypointReduction.h"

using namespace passage::core;
using namespace passage::test;

namespace {

// Four great-circle arcs of 50 legs each, Japan to California, turning at
// P1..P3; the second arc crosses 180°. Positions wobble by 0.1 nm and rpm by
// 0.1 as a grid search's would; the rpm steps from 76 to 72 at leg 80, in the
// middle of the straight second arc.
const std::vector<LatLon> kTurns = {{35.0, 141.0}, {44.0, 165.0}, {49.0, -175.0}, {45.0, -150.0}, {37.75, -122.7}};
constexpr std::size_t kLegsPerArc = 50;
constexpr std::size_t kRpmStepLeg = 80;

std::vector<LatLon> wobblyArcs()
{
    std::vector<LatLon> points;
    for (std::size_t a = 0; a + 1 < kTurns.size(); ++a) {
        const std::vector<LatLon> arc = geodesicLine(kTurns[a], kTurns[a + 1], kLegsPerArc);
        for (std::size_t k = (a == 0 ? 0 : 1); k < arc.size(); ++k) {
            const bool turningPoint = k == 0 || k + 1 == arc.size();
            const double offset_m = turningPoint ? 0.0 : ((points.size() % 2) ? 0.1 : -0.1) * kMetresPerNauticalMile;
            const double across_deg = geodesicInverse(arc[k], arc[k + (k + 1 < arc.size() ? 1 : 0)]).initialBearing_deg + 90.0;
            points.push_back(offset_m == 0.0 ? arc[k] : geodesicDirect(arc[k], across_deg, offset_m));
        }
    }
    return points;
}

StrategyResult twoHundredLegPlan()
{
    return resultAlong(wobblyArcs(),
                       [](std::size_t i) { return (i < kRpmStepLeg ? 76.0 : 72.0) + ((i % 3) - 1.0) * 0.1; },
                       "variable-rpm");
}

double sumOfLegTimes_h(const Route& route)
{
    // What an ECDIS computes: each leg's geodesic length at its planned speed.
    double t_h = 0.0;
    for (std::size_t i = 0; i + 1 < route.waypoints.size(); ++i)
        t_h += geodesicInverse(route.waypoints[i].position, route.waypoints[i + 1].position).distance_m
               / kMetresPerNauticalMile / *route.waypoints[i].speed_kn;
    return t_h;
}

bool kept(const Route& reduced, const LatLon& p)
{
    for (const RouteWaypoint& wp : reduced.waypoints)
        if (positionError_deg(wp.position, p) < 1e-9)
            return true;
    return false;
}

} // namespace

TEST(WaypointReduction, TwoHundredLegsBecomeAFewWithFuelAndEtaWithinATenthOfAPercent)
{
    const StrategyResult plan = twoHundredLegPlan();
    ASSERT_EQ(plan.legs.size(), 200u);
    const Route full = routeFromResult(plan, "wobbly", "2026-12-14T18:00:00Z");
    const Route reduced = reduceWaypoints(full);

    EXPECT_GE(reduced.waypoints.size(), 6u);
    EXPECT_LE(reduced.waypoints.size(), 30u);
    EXPECT_LT(positionError_deg(reduced.waypoints.front().position, full.waypoints.front().position), 1e-12);
    EXPECT_LT(positionError_deg(reduced.waypoints.back().position, full.waypoints.back().position), 1e-12);
    for (const LatLon& turn : kTurns)
        EXPECT_TRUE(kept(reduced, turn)) << "turning point " << turn.lat_deg << ", " << turn.lon_deg << " dropped";
    EXPECT_TRUE(kept(reduced, full.waypoints[kRpmStepLeg].position)) << "the rpm step was merged away";

    const double planFuel_t = plan.fuel_t;
    EXPECT_NEAR(*totalFuel_t(reduced), planFuel_t, 1e-3 * planFuel_t);
    EXPECT_NEAR(*reduced.waypoints.back().eta_h, plan.eta_h, 1e-3 * plan.eta_h);
    EXPECT_NEAR(sumOfLegTimes_h(reduced), plan.eta_h, 1e-3 * plan.eta_h);
    EXPECT_EQ(*reduced.waypoints.back().etaUtc, *full.waypoints.back().etaUtc);

    for (std::size_t i = 0; i + 1 < reduced.waypoints.size(); ++i) {
        const RouteWaypoint& wp = reduced.waypoints[i];
        EXPECT_GE(wp.position.lon_deg, -180.0);
        EXPECT_LT(wp.position.lon_deg, 180.0);
        // rpm of a merged leg stays at its run's level: 76 before the step, 72 after.
        const double level = *wp.eta_h < *full.waypoints[kRpmStepLeg].eta_h - 1e-9 ? 76.0 : 72.0;
        EXPECT_NEAR(*wp.rpm, level, 0.1) << "leg " << i;
        EXPECT_LE(*wp.speedMin_kn, *wp.speed_kn + 0.2) << "leg " << i;
        EXPECT_GE(*wp.speedMax_kn, *wp.speed_kn - 0.2) << "leg " << i;
    }
}

TEST(WaypointReduction, DroppedWaypointsLieOnTheMergedLegs)
{
    const Route full = routeFromResult(twoHundredLegPlan(), "wobbly", "");
    const ReductionSettings settings;
    const Route reduced = reduceWaypoints(full, settings);
    std::size_t next = 0;
    for (std::size_t r = 0; r + 1 < reduced.waypoints.size(); ++r) {
        const LatLon a = reduced.waypoints[r].position;
        const LatLon b = reduced.waypoints[r + 1].position;
        const std::vector<LatLon> samples = geodesicLine(a, b, 2000);
        while (next < full.waypoints.size() && positionError_deg(full.waypoints[next].position, b) > 1e-12) {
            double nearest_m = 1e12;
            for (const LatLon& s : samples)
                nearest_m = std::min(nearest_m, geodesicInverse(s, full.waypoints[next].position).distance_m);
            EXPECT_LT(nearest_m, settings.maxDeviation_nm * kMetresPerNauticalMile) << "waypoint " << next;
            ++next;
        }
    }
    EXPECT_EQ(next, full.waypoints.size() - 1);
}

TEST(WaypointReduction, TighterTolerancesKeepMoreWaypoints)
{
    const Route full = routeFromResult(twoHundredLegPlan(), "wobbly", "");
    const std::size_t byDefault = reduceWaypoints(full).waypoints.size();

    ReductionSettings strictRpm;
    strictRpm.rpmTolerance = 0.05;  // below the plan's 0.1 rpm wobble
    EXPECT_GT(reduceWaypoints(full, strictRpm).waypoints.size(), 150u);

    ReductionSettings shortLegs;
    shortLegs.maxLegLength_nm = 300.0;
    const Route capped = reduceWaypoints(full, shortLegs);
    EXPECT_GT(capped.waypoints.size(), byDefault);
    for (std::size_t i = 0; i + 1 < capped.waypoints.size(); ++i)
        EXPECT_LE(geodesicInverse(capped.waypoints[i].position, capped.waypoints[i + 1].position).distance_m,
                  300.0 * kMetresPerNauticalMile + 1.0);
}

TEST(WaypointReduction, GreatCircleWithOneRpmIsOneLeg)
{
    const StrategyResult plan = resultAlong(geodesicLine(kTokyo, kSanFrancisco, 40), [](std::size_t) { return 71.0; },
                                            "great-circle-fixed-rpm");
    const Route reduced = reduceWaypoints(routeFromResult(plan, "gc", ""));
    ASSERT_EQ(reduced.waypoints.size(), 2u);
    EXPECT_EQ(reduced.waypoints[0].geometryToNext, LegLineType::Orthodrome);
    EXPECT_NEAR(*reduced.waypoints[0].fuel_t, plan.fuel_t, 1e-9 * plan.fuel_t);
    EXPECT_NEAR(*reduced.waypoints[0].speed_kn * plan.eta_h, plan.distance_nm, 1e-6 * plan.distance_nm);
}

TEST(WaypointReduction, FixedSpeedPlansHoldSpeedNotRpm)
{
    // Constant 18 kn over ground on the great circle, rpm moving ±3 with the
    // weather to hold it: a fixed-speed plan.
    StrategyResult plan = resultAlong(geodesicLine(kTokyo, kSanFrancisco, 40),
                                      [](std::size_t i) { return 75.0 + 3.0 * std::sin(static_cast<double>(i)); },
                                      "fixed-speed");
    double t_h = 0.0;
    for (Leg& leg : plan.legs) {
        leg.sog_kn = 18.0;
        leg.start_h = t_h;
        leg.duration_h = leg.distance_nm / leg.sog_kn;
        t_h += leg.duration_h;
    }
    plan.eta_h = t_h;
    const Route full = routeFromResult(plan, "fs", "");
    EXPECT_EQ(heldQuantityOf(Strategy::FixedSpeed), HeldQuantity::Speed);
    EXPECT_EQ(heldQuantityOf(Strategy::GreatCircleFixedSpeed), HeldQuantity::Speed);
    EXPECT_EQ(heldQuantityOf(Strategy::VariableRpm), HeldQuantity::Rpm);

    EXPECT_GT(reduceWaypoints(full).waypoints.size(), 30u);  // by rpm, almost nothing merges
    ReductionSettings bySpeed;
    bySpeed.held = HeldQuantity::Speed;
    const Route reduced = reduceWaypoints(full, bySpeed);
    ASSERT_EQ(reduced.waypoints.size(), 2u);
    EXPECT_NEAR(*reduced.waypoints[0].speed_kn, 18.0, 1e-6);
    EXPECT_NEAR(*reduced.waypoints[1].eta_h, t_h, 1e-9);

    // exportResult picks the held quantity from the strategy name.
    ScratchDir dir;
    const std::vector<std::string> files = exportResult(plan, {RouteFormat::Rtz11}, dir.path());
    EXPECT_EQ(readRoute(files.front()).waypoints.size(), 2u);
}
