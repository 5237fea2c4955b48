// Uniform currents from files the test writes through GDAL: the planned
// travel time must be model.md §4's speed made good, √(V² − c⊥²) + c∥,
// worked out here from the ship model alone.
#include "support/SyntheticForecast.h"

#include "plan/Planner.h"
#include "ship/SpeedLoss.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace passage::core;
using passage::test::NetcdfVariable;
using passage::test::SyntheticGrid;

namespace {

constexpr double kRpm = 70.0;

/// Writes a uniform current (east, north parts, m/s) as two CF NetCDF files
/// with two time steps 48 h apart, so the environment is time-dependent.
std::vector<std::string> writeUniformCurrent(const std::string& name, double east_mps, double north_mps)
{
    const std::string dir = passage::test::scratchDirectory("forecast_routing_" + name);
    const SyntheticGrid grid{-176.0, 1.0, 15, 4.0, -1.0, 9}; // 176W..162W, 4N..4S
    const std::vector<double> hours = {0.0, 48.0};
    passage::test::writeNetcdf(dir + "/uo.nc", grid, hours, "2026-06-01T00:00:00",
                               {"uo", "eastward_sea_water_velocity", "m s-1", [=](double, double, int) { return east_mps; }});
    passage::test::writeNetcdf(dir + "/vo.nc", grid, hours, "2026-06-01T00:00:00",
                               {"vo", "northward_sea_water_velocity", "m s-1", [=](double, double, int) { return north_mps; }});
    return {dir + "/uo.nc", dir + "/vo.nc"};
}

/// Due east along the equator: every leg's track is 090°, so "along" is east
/// and "across" is north everywhere on the route.
nlohmann::json equatorVoyage(const std::vector<std::string>& files)
{
    return {{"departure", {{"name", "A"}, {"lat", 0.0}, {"lon", -170.0}}},
            {"arrival", {{"name", "B"}, {"lat", 0.0}, {"lon", -168.0}}},
            {"time_limit_h", 24.0},
            {"strategies", {"fixed-rpm"}},
            {"rpm", {{"min", kRpm}, {"max", kRpm}, {"step", 0.5}}},
            {"speed_kn", {{"min", 5.0}, {"max", 30.0}, {"step", 0.1}}},
            // Speed limits wide enough never to bind, beyond the ship's fitted rpm.
            {"ship", {{"preset", "7000teu-paper"}, {"extrapolate", true}}},
            {"grid", {{"stages", 4}, {"lateral_nodes", 0}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 0}}},
            {"environment", {{"source", "files"}, {"files", files}}},
            {"departure_time", "2026-06-01T00:00:00Z"}};
}

const StrategyResult& fixedRpm(const Plan& plan)
{
    const StrategyResult* r = plan.find("fixed-rpm");
    EXPECT_NE(r, nullptr);
    return *r;
}

struct Expected {
    double speedThroughWater_mps;
    double distance_m;
};

/// V from the ship's calm-water curve and Kwon's loss at BN 0 (no wind file:
/// calm), and the equator's length between 170W and 168W on WGS84.
Expected expectedFor(const Voyage& v)
{
    const SpeedLossModel loss{v.speedLoss.cformK, v.speedLoss.clipGain};
    const double calm = v.ship.calmSpeed_mps(kRpm / 60.0);
    Expected e;
    e.speedThroughWater_mps = calm * (1.0 - loss.lossPercent(v.ship, calm, 0.0, 0.0) / 100.0);
    e.distance_m = 6378137.0 * 2.0 * M_PI / 180.0; // equatorial radius × 2°
    return e;
}

struct Case {
    const char* name;
    double east_mps;
    double north_mps;
};

} // namespace

TEST(ForecastRouting, UniformCurrentsGiveTheExactTravelTimesOfModelSection4)
{
    // Float32 holds these values exactly, so the field is exactly uniform.
    const Case cases[] = {{"still", 0.0, 0.0}, {"along", 0.75, 0.0}, {"against", -1.25, 0.0},
                          {"across", 0.0, 1.5}, {"both", 0.5, -2.25}};
    double stillFuel_t = 0.0, stillEta_h = 0.0;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const Voyage v = voyageFromJson(equatorVoyage(writeUniformCurrent(c.name, c.east_mps, c.north_mps)), c.name);
        const Planner planner(v);
        ASSERT_TRUE(planner.environment()->timeDependent());
        const Plan plan = planner.run();
        const StrategyResult& r = fixedRpm(plan);
        ASSERT_TRUE(r.feasible) << r.infeasibleReason;
        const Expected e = expectedFor(v);
        const double V = e.speedThroughWater_mps;
        const double sog = std::sqrt(V * V - c.north_mps * c.north_mps) + c.east_mps;
        const double eta_h = e.distance_m / sog / 3600.0;
        EXPECT_NEAR(r.distance_nm * kMetresPerNauticalMile, e.distance_m, 1e-6 * e.distance_m);
        EXPECT_NEAR(r.eta_h, eta_h, 1e-6 * eta_h);
        for (const Leg& leg : r.legs) {
            EXPECT_NEAR(leg.stw_kn * kMpsPerKnot, V, 1e-9 * V);
            EXPECT_NEAR(leg.sog_kn * kMpsPerKnot, sog, 1e-6 * sog);
            EXPECT_NEAR(leg.currentAlong_mps, c.east_mps, 1e-9);
        }
        // The engine turns the same rpm through the same water: fuel goes
        // with the time under way, whatever the current.
        if (std::string(c.name) == "still") {
            stillFuel_t = r.fuel_t;
            stillEta_h = r.eta_h;
        } else {
            EXPECT_NEAR(r.fuel_t / stillFuel_t, r.eta_h / stillEta_h, 1e-9);
        }
    }
}

TEST(ForecastRouting, ProvenanceOfTheCurrentFilesIsInThePlan)
{
    const Voyage v = voyageFromJson(equatorVoyage(writeUniformCurrent("provenance", 0.5, 0.0)), "provenance");
    const Plan plan = Planner(v).run();
    ASSERT_EQ(plan.sources.size(), 2u);
    for (const auto& s : plan.sources) {
        EXPECT_EQ(s.sha256.size(), 64u) << s.path;
        EXPECT_EQ(s.firstValidTime, "2026-06-01T00:00:00Z") << s.path;
        EXPECT_EQ(s.lastValidTime, "2026-06-03T00:00:00Z") << s.path;
    }
}

TEST(ForecastRouting, TimeDependentSearchMatchesTheStaticOneWhenTheSeaHoldsStill)
{
    // The same wind field (varying in space only) once as a single step,
    // which holds at all times (static search), and once as three equal
    // steps (time-dependent search: windows, time buckets, incumbents).
    // Over the same grid they must agree up to the time buckets.
    const std::string dir = passage::test::scratchDirectory("forecast_routing_still_sea");
    const SyntheticGrid grid{-176.0, 0.5, 29, 6.0, -0.5, 25};
    auto speed = [](double lon, double lat, int) { return 9.0 + 6.0 * std::sin(lon * 1.3) * std::cos(lat * 0.9); };
    for (const char* kind : {"static", "dynamic"}) {
        const std::vector<double> hours = std::string(kind) == "static" ? std::vector<double>{0.0} : std::vector<double>{0.0, 24.0, 48.0};
        passage::test::writeNetcdf(dir + "/u10_" + kind + ".nc", grid, hours, "2026-06-01T00:00:00",
                                   {"u10", "eastward_wind", "m s-1", speed});
        passage::test::writeNetcdf(dir + "/v10_" + kind + ".nc", grid, hours, "2026-06-01T00:00:00",
                                   {"v10", "northward_wind", "m s-1", [](double, double, int) { return 0.0; }});
    }
    double fuel[2] = {0.0, 0.0};
    int i = 0;
    for (const char* kind : {"static", "dynamic"}) {
        nlohmann::json j = equatorVoyage({dir + "/u10_" + kind + ".nc", dir + "/v10_" + kind + ".nc"});
        j["arrival"]["lon"] = -166.0;
        j["time_limit_h"] = 17.0;
        j["strategies"] = {"variable-rpm"};
        j["rpm"] = {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}};
        j["grid"] = {{"stages", 8}, {"lateral_nodes", 3}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}};
        j["environment"]["beaufort_scale"] = "continuous";
        if (std::string(kind) == "static")
            j["environment"]["outside_forecast"] = "hold"; // the single step holds the sea still
        const Planner planner(voyageFromJson(j, kind));
        EXPECT_EQ(planner.environment()->timeDependent(), std::string(kind) == "dynamic");
        const Plan plan = planner.run();
        const StrategyResult* r = plan.find("variable-rpm");
        ASSERT_NE(r, nullptr);
        ASSERT_TRUE(r->feasible) << kind << ": " << r->infeasibleReason;
        for (const auto& note : r->notes)
            EXPECT_EQ(note.find("label limit"), std::string::npos) << kind << ": " << note;
        fuel[i++] = r->fuel_t;
    }
    // The static search is exact. The time-dependent one keeps one label per
    // node and 0.1 h of arrival time (LabelSearch.cpp), so it can miss the
    // optimum by a little when the limit binds, never beat it: 0.034 % here
    // (with 0.01 h buckets 0.003 %, exact with continuous time).
    EXPECT_GE(fuel[1], fuel[0] * (1.0 - 1e-9));
    EXPECT_LE(fuel[1], fuel[0] * (1.0 + 5e-4));
}
