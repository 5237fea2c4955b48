// limits.max_wave_height_m over a forecast the test writes itself: a calm
// North Pacific (1 m, no wind) with a patch of 8 m seas on the great circle.
// Every check samples the sea where the planner does, so a leg let through
// above the limit, or a limit that moves nothing, fails here.
#include "SyntheticForecast.h"

#include "geo/Geodesy.h"
#include "plan/Planner.h"
#include "strategy/LegModel.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <regex>

using namespace passage::core;
using passage::test::SyntheticGrid;

namespace {

// Open ocean between Midway and Hawaii: no land near, whatever the land file.
const LatLon kDeparture{30.0, -170.0};
const LatLon kArrival{30.0, -160.0};
constexpr double kPatchRadius_nm = 30.0;
constexpr double kPatch_m = 8.0;
constexpr double kCalm_m = 1.0;
constexpr int kSamplesPerLeg = 3;

/// The great circle's midpoint (30.09N 165W): the patch's centre, and the
/// grid's stage 5 of 10 on the great circle.
LatLon patchCentre() { return geodesicInterpolate(kDeparture, kArrival, 0.5); }

double distance_nm(const LatLon& a, const LatLon& b)
{
    return geodesicInverse(a, b).distance_m / kMetresPerNauticalMile;
}

/// Calm wind (u10 = v10 = 0, so BN 0 everywhere and the only reason to
/// leave the great circle is the limit) and, unless `withWaves` is false,
/// Hs: 8 m at the nodes within 30 nm of the patch centre, 1 m elsewhere.
std::vector<std::string> writeSea(const std::string& name, bool withWaves = true)
{
    const std::string dir = passage::test::scratchDirectory("wave_limits_" + name);
    const SyntheticGrid grid{-175.0, 0.25, 81, 36.0, -0.25, 49}; // 175W..155W, 36N..24N
    const std::vector<double> hours = {0.0};
    auto zero = [](double, double, int) { return 0.0; };
    passage::test::writeNetcdf(dir + "/u10.nc", grid, hours, "2026-06-01T00:00:00", {"u10", "eastward_wind", "m s-1", zero});
    passage::test::writeNetcdf(dir + "/v10.nc", grid, hours, "2026-06-01T00:00:00", {"v10", "northward_wind", "m s-1", zero});
    std::vector<std::string> files = {dir + "/u10.nc", dir + "/v10.nc"};
    if (withWaves) {
        const LatLon centre = patchCentre();
        passage::test::writeNetcdf(dir + "/hs.nc", grid, hours, "2026-06-01T00:00:00",
                                   {"VHM0", "sea_surface_wave_significant_height", "m", [=](double lon, double lat, int) {
                                        return distance_nm({lat, lon}, centre) <= kPatchRadius_nm ? kPatch_m : kCalm_m;
                                    }});
        files.push_back(dir + "/hs.nc");
    }
    return files;
}

/// 10 stages of 52 nm; 6 nodes a side 15 nm apart, one node sideways per
/// stage: room to pass the patch 60 nm off at stage 5 and come back.
nlohmann::json voyageOver(const std::vector<std::string>& files)
{
    return {{"departure", {{"name", "A"}, {"lat", kDeparture.lat_deg}, {"lon", kDeparture.lon_deg}}},
            {"arrival", {{"name", "B"}, {"lat", kArrival.lat_deg}, {"lon", kArrival.lon_deg}}},
            {"time_limit_h", 48.0},
            {"land", "none"},
            {"grid", {{"stages", 10}, {"lateral_nodes", 6}, {"lateral_spacing_nm", 15.0}, {"max_lateral_step", 1}}},
            {"environment", {{"source", "files"}, {"files", files}, {"samples_per_leg", kSamplesPerLeg}}},
            {"departure_time", "2026-06-01T00:00:00Z"}};
}

/// The highest wave height at the points where the planner samples a leg
/// (LegModel's sample midpoints), over a whole route. The sea here has one
/// time step, so the time of each sample does not matter.
double highestSampledWave_m(const StrategyResult& r, const Environment& env)
{
    double highest = 0.0;
    for (const Leg& leg : r.legs)
        for (const LegSample& s : makeLegGeometry(leg.from, leg.to, kSamplesPerLeg).samples)
            highest = std::max(highest, env.at(s.midpoint, leg.start_h * 3600.0).waveHeight_m);
    return highest;
}

/// How far the route strays from the great circle: the largest distance of
/// a route node from the great circle's node of the same stage.
double largestOffset_nm(const StrategyResult& r, const Plan& plan)
{
    double largest = 0.0;
    for (size_t k = 0; k < r.legs.size(); ++k)
        largest = std::max(largest, distance_nm(r.legs[k].to, plan.greatCircle.at(k + 1)));
    return largest;
}

std::string noteContaining(const Plan& plan, const std::string& text)
{
    for (const auto& n : plan.notes)
        if (n.find(text) != std::string::npos)
            return n;
    return "";
}

} // namespace

TEST(ForecastRouting, WaveHeightLimitSendsTheRouteRoundHigherSeas)
{
    const std::vector<std::string> files = writeSea("patch");
    const Planner free(voyageFromJson(voyageOver(files), "no limit"));
    const Environment& env = *free.environment();
    // The premise: 8 m on the great circle, 1 m at departure and 60 nm off
    // the great circle abeam the patch.
    ASSERT_NEAR(env.at(patchCentre(), 0.0).waveHeight_m, kPatch_m, 1e-6);
    ASSERT_NEAR(env.at(kDeparture, 0.0).waveHeight_m, kCalm_m, 1e-6);
    ASSERT_NEAR(env.at({patchCentre().lat_deg + 1.0, patchCentre().lon_deg}, 0.0).waveHeight_m, kCalm_m, 1e-6);
    ASSERT_EQ(env.at(patchCentre(), 0.0).beaufort, 0.0);

    // Without a limit the sea is the same everywhere for the ship (BN 0),
    // so the shortest route, the great circle, is best and runs through the
    // patch: its leg into stage 5 samples 9 nm short of the centre.
    const Plan before = free.run();
    for (const char* name : {"great-circle-fixed-rpm", "fixed-rpm", "variable-rpm"}) {
        const StrategyResult* r = before.find(name);
        ASSERT_NE(r, nullptr);
        ASSERT_TRUE(r->feasible) << name << ": " << r->infeasibleReason;
        EXPECT_NEAR(highestSampledWave_m(*r, env), kPatch_m, 1e-6) << name;
        EXPECT_LT(largestOffset_nm(*r, before), 1e-3) << name;
    }

    nlohmann::json j = voyageOver(files);
    j["limits"] = {{"max_wave_height_m", 5.0}};
    const Planner limited(voyageFromJson(j, "limit 5 m"));
    const Plan after = limited.run();
    EXPECT_FALSE(noteContaining(after, "limit max_wave_height_m 5.0").empty());
    EXPECT_TRUE(noteContaining(after, "limit max_wave_height_m 5.0: excludes 0 ").empty());
    for (const auto& r : after.results) {
        SCOPED_TRACE(r.strategy);
        if (r.strategy.rfind("great-circle", 0) == 0) {
            // The great circle's legs through the patch are closed: no way round on it.
            EXPECT_FALSE(r.feasible);
            EXPECT_NE(r.infeasibleReason.find("no route can be sailed"), std::string::npos) << r.infeasibleReason;
            continue;
        }
        ASSERT_TRUE(r.feasible) << r.infeasibleReason;
        EXPECT_LE(highestSampledWave_m(r, *limited.environment()), 5.0);
        // Off the great circle by at least one lateral node.
        EXPECT_GT(largestOffset_nm(r, after), 15.0 - 0.1);
        // The way round is longer than the great circle, and costs fuel.
        const StrategyResult* same = before.find(r.strategy);
        ASSERT_NE(same, nullptr);
        EXPECT_GT(r.distance_nm, same->distance_nm);
        EXPECT_GT(r.fuel_t, same->fuel_t);
    }
}

TEST(ForecastRouting, WaveHeightLimitBelowTheCalmSeaClosesEveryLeg)
{
    nlohmann::json j = voyageOver(writeSea("below_calm"));
    j["limits"] = {{"max_wave_height_m", 0.5}}; // the calm sea is 1 m
    const Plan plan = Planner(voyageFromJson(j, "limit 0.5 m")).run();
    ASSERT_EQ(plan.results.size(), allStrategyNames().size());
    for (const auto& r : plan.results) {
        EXPECT_FALSE(r.feasible) << r.strategy;
        EXPECT_NE(r.infeasibleReason.find("no route can be sailed"), std::string::npos)
            << r.strategy << ": " << r.infeasibleReason;
    }
    // Every leg of the grid is closed: "excludes N of N legs".
    const std::string note = noteContaining(plan, "limit max_wave_height_m 0.5");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(note, m, std::regex("excludes (\\d+) of (\\d+) legs"))) << note;
    EXPECT_EQ(m[1].str(), m[2].str()) << note;
    EXPECT_GT(std::stoi(m[1].str()), 0) << note;
}

TEST(ForecastRouting, WaveHeightLimitWithoutWaveDataExcludesNothingAndSaysSo)
{
    nlohmann::json j = voyageOver(writeSea("no_waves", false));
    j["limits"] = {{"max_wave_height_m", 5.0}};
    j["strategies"] = {"fixed-rpm"};
    const Plan plan = Planner(voyageFromJson(j, "no waves")).run();
    EXPECT_FALSE(noteContaining(plan, "the environment gives no wave height: it excludes nothing").empty());
    EXPECT_FALSE(noteContaining(plan, "limit max_wave_height_m 5.0: excludes 0 ").empty());
    const StrategyResult* r = plan.find("fixed-rpm");
    ASSERT_NE(r, nullptr);
    ASSERT_TRUE(r->feasible) << r->infeasibleReason;
    // Calm and nothing closed: the great circle.
    EXPECT_LT(largestOffset_nm(*r, plan), 1e-3);
}
