// Bounds on what a leg costs over a span of departure times
// (LegModel::boundsAtRpsLevels, boundsAtSpeedOverGround): every departure of
// the span, sailed, must lie within them. They are what the optimistic
// tables and the lower-bound searches on a forecast are built on, so a
// departure they miss is a false proof.
#include "support/ForecastOptions.h"
#include "support/SyntheticForecast.h"

#include "environment/GriddedEnvironment.h"
#include "geo/Geodesy.h"
#include "sailing/LegModel.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>

using namespace passage::core;

namespace {

const std::string kDir = PASSAGE_TEST_DATA_DIR "/forecast/";

EnvironmentPtr balticForecast()
{
    return std::make_shared<GriddedEnvironment>(passage::test::forecastOptions(
        {{"files", {kDir + "reduced_testdata_weather.nc"}}}, "", std::string("2023-07-20T10:00:00Z")));
}

LegModelSettings settings(CurrentModel current, PowerModel power = PowerModel::Propeller, bool clipGain = false)
{
    LegModelSettings s;
    s.speedLoss.weatherDirection = WeatherDirection::Data;
    s.speedLoss.clipGain = clipGain;
    s.currentModel = current;
    s.powerModel = power;
    return s;
}

/// Sails the leg at `count + 1` departures over [from, to] and checks each
/// against the bounds; returns how many could be sailed.
template <typename Sail>
int expectEveryDepartureWithin(const LegBounds& b, double from_s, double to_s, const Sail& sail, int count = 120)
{
    int sailed = 0;
    for (int i = 0; i <= count; ++i) {
        const double t = from_s + (to_s - from_s) * i / count;
        const LegOutcome o = sail(t);
        if (!o.feasible)
            continue;
        ++sailed;
        SCOPED_TRACE("departing at " + std::to_string(t) + " s");
        EXPECT_TRUE(b.feasible);
        EXPECT_LE(b.leastTime_s, o.time_s * (1.0 + 1e-12));
        EXPECT_GE(b.mostTime_s, o.time_s * (1.0 - 1e-12));
        EXPECT_LE(b.leastFuel_kg, o.fuel_kg * (1.0 + 1e-12));
    }
    return sailed;
}

} // namespace

TEST(LegBounds, EveryDepartureOfASpanSailsWithinTheBoundsOnARealForecast)
{
    const EnvironmentPtr env = balticForecast();
    // Legs of 30-55 nm across the Baltic file's sea, every way round.
    // The file covers 13.0-14.0 E, 54.0-55.0 N.
    const LatLon legs[][2] = {{{54.15, 13.15}, {54.95, 13.95}},
                              {{54.95, 13.95}, {54.15, 13.15}},
                              {{54.50, 13.10}, {54.55, 13.98}},
                              {{54.95, 13.60}, {54.10, 13.70}}};
    const double rpm[] = {66.0, 75.0, 84.0};
    double rps[3];
    for (int i = 0; i < 3; ++i)
        rps[i] = rpm[i] / 60.0;
    int sailed = 0;
    for (CurrentModel current : {CurrentModel::Exact, CurrentModel::PaperLinear}) {
        const LegModel model(settings(current), env);
        for (const auto& ends : legs) {
            const LegGeometry g = makeLegGeometry(ends[0], ends[1], SeaSampling{});
            for (double from_h : {0.0, 2.2, 7.5, 15.0})
                for (double length_h : {0.02, 0.5, 3.0}) {
                    const double from = from_h * 3600.0, to = (from_h + length_h) * 3600.0;
                    LegBounds b[3];
                    model.boundsAtRpsLevels(g, rps, 3, from, to, b);
                    for (int i = 0; i < 3; ++i) {
                        SCOPED_TRACE(std::to_string(rpm[i]) + " rpm from " + std::to_string(from_h) + " h for " +
                                     std::to_string(length_h) + " h");
                        sailed += expectEveryDepartureWithin(b[i], from, to, [&](double t) { return model.atRps(g, rps[i], t); });
                    }
                    for (double kn : {14.0, 19.0}) {
                        SCOPED_TRACE(std::to_string(kn) + " kn");
                        const LegBounds s = model.boundsAtSpeedOverGround(g, kn * kMpsPerKnot, from, to);
                        sailed += expectEveryDepartureWithin(
                            s, from, to, [&](double t) { return model.atSpeedOverGround(g, kn * kMpsPerKnot, t); });
                    }
                }
        }
    }
    EXPECT_GT(sailed, 10000);
}

TEST(LegBounds, AnInstantsBoundsAreItsSailing)
{
    const EnvironmentPtr env = balticForecast();
    const LegModel model(settings(CurrentModel::Exact), env);
    const LegGeometry g = makeLegGeometry({54.15, 13.15}, {54.95, 13.95}, SeaSampling{});
    const double rps = 78.0 / 60.0, t = 4.4 * 3600.0;
    LegBounds b;
    model.boundsAtRpsLevels(g, &rps, 1, t, t, &b);
    const LegOutcome o = model.atRps(g, rps, t);
    ASSERT_TRUE(o.feasible);
    ASSERT_TRUE(b.feasible);
    EXPECT_NEAR(b.leastTime_s, o.time_s, 1e-9 * o.time_s);
    EXPECT_NEAR(b.mostTime_s, o.time_s, 1e-9 * o.time_s);
    EXPECT_NEAR(b.leastFuel_kg, o.fuel_kg, 1e-9 * o.fuel_kg);
}

TEST(LegBounds, AHeadWindThatTurnsThroughACalmBetweenStepsCostsLessThanAtEitherStep)
{
    // u from +10 to -10 m/s over 3 h, v = 2 m/s: half-way a calm of 2 m/s.
    const auto files = passage::test::writeTurningWind(passage::test::scratchDirectory("leg_bounds_turning_wind"),
                                                       passage::test::SyntheticGrid{-170.0, 0.5, 21, 42.0, -0.5, 13});
    const EnvironmentPtr env = std::make_shared<GriddedEnvironment>(
        passage::test::forecastOptions({{"files", files}}, "", std::string("2026-06-01T00:00:00Z")));
    const LegModel model(settings(CurrentModel::Exact), env);
    // 5 nm due west, into the westerly of the first step: a piece of 15 min.
    const LatLon from{38.0, -162.0};
    const LegGeometry g = makeLegGeometry(from, geodesicDirect(from, 270.0, 5.0 * kMetresPerNauticalMile), 1);
    const double rps = 75.0 / 60.0;
    const LegOutcome atStart = model.atRps(g, rps, 0.0), atEnd = model.atRps(g, rps, 3 * 3600.0);
    const LegOutcome calm = model.atRps(g, rps, 1.4 * 3600.0);
    ASSERT_TRUE(calm.feasible);
    // The calm costs less than either step: sampled at the steps, the table
    // would not be a bound.
    EXPECT_LT(calm.fuel_kg, std::min(atStart.fuel_kg, atEnd.fuel_kg) * (1.0 - 1e-3));
    EXPECT_LT(calm.time_s, std::min(atStart.time_s, atEnd.time_s));
    LegBounds b;
    model.boundsAtRpsLevels(g, &rps, 1, 0.0, 3 * 3600.0, &b);
    expectEveryDepartureWithin(b, 0.0, 3 * 3600.0, [&](double t) { return model.atRps(g, rps, t); }, 720);
    EXPECT_LE(b.leastFuel_kg, calm.fuel_kg);
}

TEST(LegBounds, ClippedGainsAndThePapersPowerStillBoundEveryDeparture)
{
    const EnvironmentPtr env = balticForecast();
    const LegModel clipped(settings(CurrentModel::Exact, PowerModel::Propeller, true), env);
    const LegModel paperPower(settings(CurrentModel::Exact, PowerModel::Paper), env);
    const LegGeometry g = makeLegGeometry({54.95, 13.95}, {54.15, 13.15}, SeaSampling{});
    const double rps = 70.0 / 60.0;
    for (double from_h : {1.0, 9.0}) {
        const double from = from_h * 3600.0, to = from + 2.0 * 3600.0;
        LegBounds b;
        clipped.boundsAtRpsLevels(g, &rps, 1, from, to, &b);
        EXPECT_GT(expectEveryDepartureWithin(b, from, to, [&](double t) { return clipped.atRps(g, rps, t); }), 100);
        const LegBounds s = paperPower.boundsAtSpeedOverGround(g, 17.0 * kMpsPerKnot, from, to);
        EXPECT_GT(expectEveryDepartureWithin(s, from, to, [&](double t) {
                      return paperPower.atSpeedOverGround(g, 17.0 * kMpsPerKnot, t);
                  }), 100);
    }
}
