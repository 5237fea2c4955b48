// The sea's range over a span of times (Environment::rangeOver): what every
// bound on a forecast is built from. It must hold at every time of the span,
// not only at the forecast's steps: a wind that turns through a calm between
// two steps is weaker half-way than at either.
#include "support/ForecastOptions.h"
#include "support/SyntheticForecast.h"

#include "environment/Beaufort.h"
#include "environment/GriddedEnvironment.h"
#include "geo/LatLon.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

using namespace passage::core;
using passage::test::NetcdfVariable;
using passage::test::SyntheticGrid;

namespace {

const std::string kDir = PASSAGE_TEST_DATA_DIR "/forecast/";

/// Whether a bearing lies on the arc clockwise from start over width.
bool onArc(double bearing, double start, double width)
{
    if (width >= 360.0)
        return true;
    double d = std::fmod(bearing - start, 360.0);
    if (d < 0.0)
        d += 360.0;
    return d <= width + 1e-9 || d >= 360.0 - 1e-9;
}

/// Every time of [from, to] read at `steps` points: the range holds each.
void expectHoldsAtEveryTime(const Environment& env, const LatLon& p, double from_s, double to_s, int steps = 400)
{
    const SeaRange r = env.rangeOver(p, from_s, to_s);
    for (int i = 0; i <= steps; ++i) {
        const double t = from_s + (to_s - from_s) * i / steps;
        const Conditions c = env.at(p, t);
        SCOPED_TRACE("at " + std::to_string(t) + " s");
        if (std::isnan(c.beaufort))
            continue; // no data then: nothing to hold
        ASSERT_TRUE(r.data);
        EXPECT_LE(r.beaufortLeast, c.beaufort + 1e-9);
        EXPECT_GE(r.beaufortMost, c.beaufort - 1e-9);
        if (!std::isnan(c.weatherFrom_deg) && !std::isnan(r.fromStart_deg)) {
            EXPECT_TRUE(onArc(c.weatherFrom_deg, r.fromStart_deg, r.fromWidth_deg))
                << c.weatherFrom_deg << " not on " << r.fromStart_deg << " + " << r.fromWidth_deg;
        }
        if (!std::isnan(r.waveHeightLeast) && !std::isnan(c.waveHeight_m)) {
            EXPECT_LE(r.waveHeightLeast, c.waveHeight_m + 1e-9);
        }
        const double east = std::isnan(c.currentEast_mps) ? 0.0 : c.currentEast_mps;
        const double north = std::isnan(c.currentNorth_mps) ? 0.0 : c.currentNorth_mps;
        EXPECT_LE(r.currentEastLeast, east + 1e-9);
        EXPECT_GE(r.currentEastMost, east - 1e-9);
        EXPECT_LE(r.currentNorthLeast, north + 1e-9);
        EXPECT_GE(r.currentNorthMost, north - 1e-9);
    }
}

} // namespace

TEST(SeaRange, AWindTurningThroughACalmBetweenTwoStepsIsBoundedByTheCalm)
{
    const auto files = passage::test::writeTurningWind(passage::test::scratchDirectory("sea_range_turning_wind"),
                                                       SyntheticGrid{-170.0, 1.0, 6, 40.0, -1.0, 6});
    for (const char* scale : {"band", "continuous"}) {
        SCOPED_TRACE(scale);
        const GriddedEnvironment env(passage::test::forecastOptions(
            {{"files", files}, {"beaufort_scale", scale}}, "", std::string("2026-06-01T00:00:00Z")));
        const LatLon p{37.5, -167.5};
        const bool band = std::string(scale) == "band";
        auto bn = [&](double speed) { return band ? beaufortBandFromWindSpeed(speed) : beaufortFromWindSpeed(speed); };
        // At the two steps: 10.2 m/s, Beaufort 5 (8.0-10.7 m/s) on the band scale.
        const double atSteps = bn(std::sqrt(104.0));
        EXPECT_DOUBLE_EQ(env.at(p, 0.0).beaufort, atSteps);
        EXPECT_DOUBLE_EQ(env.at(p, 3 * 3600.0).beaufort, atSteps);
        if (band) {
            EXPECT_EQ(atSteps, 5.0);
        }
        // Half-way the calm of 2 m/s (Beaufort 2, 1.6-3.3 m/s): read only at
        // the steps, a bound would take Beaufort 5 for the whole span.
        EXPECT_DOUBLE_EQ(env.at(p, 1.5 * 3600.0).beaufort, bn(2.0));
        const SeaRange r = env.rangeOver(p, 0.0, 3 * 3600.0);
        ASSERT_TRUE(r.data);
        EXPECT_NEAR(r.beaufortLeast, bn(2.0), 1e-9);
        EXPECT_NEAR(r.beaufortMost, atSteps, 1e-9);
        EXPECT_EQ(r.wholeBeaufort, band);
        // From 259° (west by south) round by the south to 101°: the wind
        // comes from the arc 101° → 259°, through 180°, never from the north.
        EXPECT_NEAR(r.fromStart_deg, 90.0 + std::atan(2.0 / 10.0) * 180.0 / M_PI, 1e-6);
        EXPECT_NEAR(r.fromWidth_deg, 180.0 - 2.0 * std::atan(2.0 / 10.0) * 180.0 / M_PI, 1e-6);
        expectHoldsAtEveryTime(env, p, 0.0, 3 * 3600.0);
        // A span within the second half, and one across the step at 3 h.
        expectHoldsAtEveryTime(env, p, 2000.0, 9000.0);
        expectHoldsAtEveryTime(env, p, 7000.0, 15000.0);
        // Past the last step the data stop (outside_forecast "error").
        EXPECT_FALSE(env.rangeOver(p, 6.5 * 3600.0, 8 * 3600.0).data);
        EXPECT_TRUE(env.rangeOver(p, 5 * 3600.0, std::numeric_limits<double>::infinity()).data);
    }
}

TEST(SeaRange, HoldsAtEveryTimeOnTheBalticForecastsWindWavesAndCurrents)
{
    // Wind, waves and currents of a real CMEMS/GFS file, 3-hourly; some of
    // its wave cells are missing (land), which the range must respect.
    const GriddedEnvironment env(
        passage::test::forecastOptions({{"files", {kDir + "reduced_testdata_weather.nc"}}}, "",
                                       std::string("2023-07-20T10:00:00Z")));
    int spans = 0, read = 0;
    for (double lat : {54.3, 54.6, 54.9})
        for (double lon : {13.2, 13.6, 13.95}) {
            read += std::isnan(env.at({lat, lon}, 0.0).beaufort) ? 0 : 1;
            for (double from_h : {0.0, 1.3, 4.9, 13.0})
                for (double length_h : {0.05, 1.0, 5.5}) {
                    SCOPED_TRACE(std::to_string(lat) + " N " + std::to_string(lon) + " E from " + std::to_string(from_h) +
                                 " h for " + std::to_string(length_h) + " h");
                    expectHoldsAtEveryTime(env, {lat, lon}, from_h * 3600.0, (from_h + length_h) * 3600.0, 200);
                    ++spans;
                }
        }
    EXPECT_EQ(spans, 108);
    EXPECT_EQ(read, 9); // every place has data: none was skipped
}

TEST(SeaRange, HoldsAtEveryTimeOnMetNorwaysWavesWithTheirDirection)
{
    // BN from the significant wave height, the direction from the waves'.
    const GriddedEnvironment env(passage::test::forecastOptions(
        {{"files", {kDir + "mywavewam4_weatherapi_n-northsea.grb"}}, {"bn_from", "waves"}}, "",
        std::string("2019-11-06T18:00:00Z")));
    for (double lon : {1.0, 2.0, 3.5}) {
        EXPECT_FALSE(std::isnan(env.at({60.0, lon}, 0.0).beaufort)) << lon; // every place has data
        for (double from_h : {0.0, 0.4, 7.7, 30.0})
            for (double length_h : {0.1, 2.5, 11.0}) {
                SCOPED_TRACE(std::to_string(lon) + " E from " + std::to_string(from_h) + " h");
                expectHoldsAtEveryTime(env, {60.0, lon}, from_h * 3600.0, (from_h + length_h) * 3600.0, 200);
            }
    }
}

TEST(SeaRange, AnInstantIsThatTimesConditions)
{
    const GriddedEnvironment env(
        passage::test::forecastOptions({{"files", {kDir + "reduced_testdata_weather.nc"}}}, "",
                                       std::string("2023-07-20T10:00:00Z")));
    const LatLon p{54.6, 13.9};
    const double t = 2.2 * 3600.0;
    const Conditions c = env.at(p, t);
    const SeaRange r = env.rangeOver(p, t, t);
    EXPECT_EQ(r.beaufortLeast, c.beaufort);
    EXPECT_EQ(r.beaufortMost, c.beaufort);
    EXPECT_NEAR(r.fromStart_deg, c.weatherFrom_deg, 1e-9);
    EXPECT_EQ(r.fromWidth_deg, 0.0);
    EXPECT_NEAR(r.currentEastLeast, c.currentEast_mps, 1e-12);
    EXPECT_NEAR(r.currentEastMost, c.currentEast_mps, 1e-12);
}
