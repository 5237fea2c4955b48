// limits.max_wave_height_m over a forecast the test writes itself: a calm
// North Pacific (1 m, no wind) with a patch of 8 m seas on the great circle.
// Every check samples the sea where the planner does, so a leg let through
// above the limit, or a limit that moves nothing, fails here.
#include "support/SyntheticForecast.h"

#include "geo/Geodesy.h"
#include "plan/PlanJson.h"
#include "plan/Planner.h"
#include "sailing/LegModel.h"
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
/// stage: room to pass the patch 60 nm off at stage 5 and come back. The
/// one-step files are a steady sea: held for the voyage.
nlohmann::json voyageOver(const std::vector<std::string>& files)
{
    return {{"departure", {{"name", "A"}, {"lat", kDeparture.lat_deg}, {"lon", kDeparture.lon_deg}}},
            {"arrival", {{"name", "B"}, {"lat", kArrival.lat_deg}, {"lon", kArrival.lon_deg}}},
            {"time_limit_h", 48.0},
            {"land", "none"},
            {"grid", {{"stages", 10}, {"lateral_nodes", 6}, {"lateral_spacing_nm", 15.0}, {"max_lateral_step", 1}}},
            {"environment",
             {{"source", "files"}, {"files", files}, {"samples_per_leg", kSamplesPerLeg}, {"outside_forecast", "hold"}}},
            {"departure_time", "2026-06-01T00:00:00Z"},
            // The checks read the legs and stages of this grid itself.
            {"refinement", {{"max_rounds", 0}}}};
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
        largest = std::max(largest, distance_nm(r.legs[k].to, plan.baseRoute.at(k + 1)));
    return largest;
}

std::string noteContaining(const Plan& plan, const std::string& text)
{
    for (const auto& n : plan.notes)
        if (n.find(text) != std::string::npos)
            return n;
    return "";
}

/// Where the 5 m limit binds. A sample above 5 m has a grid node of the
/// patch as a corner, so it lies within 30 nm + one cell's diagonal (15 by
/// 13 nm: 20 nm) of the centre; a leg's midpoint is at most a third of the
/// leg (54 nm at most: 18 nm) from its samples. So every closed leg's
/// midpoint lies within 68 nm of the centre, which at 52 nm a stage leaves
/// only the legs of stages 4-5 and 5-6 (the midpoints of 3-4 and 6-7 are
/// 78 nm along the track from it); the great circle's own legs there are
/// closed (8 m at their samples next to the centre).
void expectReportAroundThePatch(const Plan& plan)
{
    ASSERT_EQ(plan.limits.size(), 1u);
    const LimitReport& r = plan.limits[0];
    EXPECT_EQ(r.limit, "max_wave_height_m");
    EXPECT_EQ(r.value, 5.0);
    EXPECT_EQ(r.unit, "m");
    EXPECT_TRUE(r.dataPresent);
    EXPECT_GT(r.legsClosed, 0);
    EXPECT_LT(r.legsClosed, r.legs);
    EXPECT_EQ(r.legsClosedAlways, r.legsClosed); // one time step: the patch is always there
    EXPECT_EQ(r.stageFrom, 4);
    EXPECT_EQ(r.stageTo, 6);
    const double stage_nm = distance_nm(kDeparture, kArrival) / 10.0;
    EXPECT_NEAR(r.distanceFrom_nm, 4 * stage_nm, 0.01);
    EXPECT_NEAR(r.distanceTo_nm, 6 * stage_nm, 0.01);
    // The span covers the patch's centre and lies within 68 nm of it.
    const LatLon c = patchCentre();
    const double dLat = 68.0 / 60.0, dLon = 68.0 / (60.0 * std::cos(c.lat_deg * kDegToRad));
    EXPECT_LE(r.southLat_deg, c.lat_deg);
    EXPECT_GE(r.northLat_deg, c.lat_deg);
    EXPECT_GE(r.southLat_deg, c.lat_deg - dLat);
    EXPECT_LE(r.northLat_deg, c.lat_deg + dLat);
    EXPECT_LE(r.westLon_deg, c.lon_deg);
    EXPECT_GE(r.eastLon_deg, c.lon_deg);
    EXPECT_GE(r.westLon_deg, c.lon_deg - dLon);
    EXPECT_LE(r.eastLon_deg, c.lon_deg + dLon);
    EXPECT_TRUE(std::isnan(r.fromHours));

    const std::string note = noteContaining(plan, "limit max_wave_height_m 5.0");
    EXPECT_NE(note.find("between stages 4 and 6 of 10"), std::string::npos) << note;
    EXPECT_NE(note.find("°W–"), std::string::npos) << note;
    EXPECT_EQ(note.find("after departure"), std::string::npos) << note;
    const nlohmann::json l = planToJson(plan).at("limits").at(0);
    EXPECT_EQ(l.at("limit"), "max_wave_height_m");
    EXPECT_EQ(l.at("stages"), nlohmann::json::array({4, 6}));
    EXPECT_DOUBLE_EQ(l.at("longitude_deg")[0].get<double>(), r.westLon_deg);
    EXPECT_DOUBLE_EQ(l.at("longitude_deg")[1].get<double>(), r.eastLon_deg);
    EXPECT_DOUBLE_EQ(l.at("latitude_deg")[1].get<double>(), r.northLat_deg);
    EXPECT_TRUE(l.at("hours_after_departure").is_null());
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

    EXPECT_TRUE(before.limits.empty());

    nlohmann::json j = voyageOver(files);
    j["limits"] = {{"max_wave_height_m", 5.0}};
    const Planner limited(voyageFromJson(j, "limit 5 m"));
    const Plan after = limited.run();
    EXPECT_FALSE(noteContaining(after, "limit max_wave_height_m 5.0").empty());
    EXPECT_TRUE(noteContaining(after, "limit max_wave_height_m 5.0: excludes 0 ").empty());
    expectReportAroundThePatch(after);
    for (const auto& r : after.results) {
        SCOPED_TRACE(r.name());
        if (isGreatCircle(r.strategy)) {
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
    ASSERT_EQ(plan.results.size(), kStrategies.size());
    for (const auto& r : plan.results) {
        EXPECT_FALSE(r.feasible) << r.name();
        EXPECT_NE(r.infeasibleReason.find("no route can be sailed"), std::string::npos)
            << r.name() << ": " << r.infeasibleReason;
        // The reason names the limit that is set, the likely culprit.
        EXPECT_NE(r.infeasibleReason.find("within the limits (max_wave_height_m 0.5)"), std::string::npos)
            << r.name() << ": " << r.infeasibleReason;
    }
    // Every leg of the grid is closed: "excludes N of N legs".
    const std::string note = noteContaining(plan, "limit max_wave_height_m 0.5");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(note, m, std::regex("excludes (\\d+) of (\\d+) legs"))) << note;
    EXPECT_EQ(m[1].str(), m[2].str()) << note;
    EXPECT_GT(std::stoi(m[1].str()), 0) << note;
    ASSERT_EQ(plan.limits.size(), 1u);
    EXPECT_EQ(plan.limits[0].legsClosed, plan.limits[0].legs);
    EXPECT_EQ(plan.limits[0].stageFrom, 0);
    EXPECT_EQ(plan.limits[0].stageTo, 10);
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
    ASSERT_EQ(plan.limits.size(), 1u);
    EXPECT_FALSE(plan.limits[0].dataPresent);
    EXPECT_EQ(plan.limits[0].legsClosed, 0);
    EXPECT_EQ(plan.limits[0].stageFrom, -1);
    const nlohmann::json l = planToJson(plan).at("limits").at(0);
    EXPECT_EQ(l.at("data_present"), false);
    EXPECT_EQ(l.at("legs_closed"), 0);
    for (const char* key : {"stages", "distance_nm", "latitude_deg", "longitude_deg", "hours_after_departure"})
        EXPECT_TRUE(l.at(key).is_null()) << key;
}

TEST(ForecastRouting, WaveHeightLimitSaysWhenAPassingStormClosesLegs)
{
    // The patch builds up and dies away: 1 m at departure and 48 h later,
    // 8 m at +24 h, linear in between, so it is above 5 m while
    // 1 + 7 (1 - |t - 24| / 24) > 5, from 13.7 h to 34.3 h. Checked every
    // 3 h, the legs are closed from 15 h to 33 h after departure.
    const std::string dir = passage::test::scratchDirectory("wave_limits_storm");
    const SyntheticGrid grid{-175.0, 0.25, 81, 36.0, -0.25, 49};
    const LatLon centre = patchCentre();
    passage::test::writeNetcdf(dir + "/hs.nc", grid, {0.0, 24.0, 48.0}, "2026-06-01T00:00:00",
                               {"VHM0", "sea_surface_wave_significant_height", "m", [=](double lon, double lat, int step) {
                                    return step == 1 && distance_nm({lat, lon}, centre) <= kPatchRadius_nm ? kPatch_m : kCalm_m;
                                }});
    std::vector<std::string> files = writeSea("storm_wind", false);
    files.push_back(dir + "/hs.nc");
    nlohmann::json j = voyageOver(files);
    j["limits"] = {{"max_wave_height_m", 5.0}};
    j["strategies"] = {"fixed-rpm"};
    const Planner planner(voyageFromJson(j, "storm"));
    ASSERT_TRUE(planner.environment()->timeDependent());
    ASSERT_NEAR(planner.environment()->at(centre, 24 * 3600.0).waveHeight_m, kPatch_m, 1e-6);
    ASSERT_NEAR(planner.environment()->at(centre, 12 * 3600.0).waveHeight_m, 4.5, 1e-6);
    const Plan plan = planner.run();
    ASSERT_EQ(plan.limits.size(), 1u);
    const LimitReport& r = plan.limits[0];
    EXPECT_GT(r.legsClosed, 0);
    EXPECT_EQ(r.legsClosedAlways, 0); // at departure nothing is closed
    EXPECT_EQ(r.checkStep_h, 3.0);
    EXPECT_EQ(r.fromHours, 15.0);
    EXPECT_EQ(r.toHours, 33.0);
    EXPECT_EQ(r.stageFrom, 4);
    EXPECT_EQ(r.stageTo, 6);
    const std::string note = noteContaining(plan, "limit max_wave_height_m 5.0");
    EXPECT_NE(note.find("(0 at every time)"), std::string::npos) << note;
    EXPECT_NE(note.find("closed from 15 h to 33 h after departure (checked every 3 h)"), std::string::npos) << note;
    const nlohmann::json l = planToJson(plan).at("limits").at(0);
    EXPECT_EQ(l.at("hours_after_departure"), nlohmann::json::array({15.0, 33.0}));
    EXPECT_EQ(l.at("check_step_h"), 3.0);
}
