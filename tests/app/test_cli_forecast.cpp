// passage-cli with forecast files: bad inputs stop with exit 2, a message
// naming the culprit and no output file; sweep finds the departure that
// lets a moving storm pass.
#include "support/SyntheticForecast.h"

#include "support/CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

using passage::test::NetcdfVariable;
using passage::test::SyntheticGrid;

namespace {

using passage::test::CliRun;

CliRun run(const std::string& args) { return passage::test::runCli(args); }

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// 10 m wind as ERA5 names it (u10, v10), on 20N..40N, 170W..140W every 1°,
/// every 3 h for `hours_h` hours from 2026-06-01T00Z. `speed(lat, t_h)` is
/// the wind speed; it blows from the west (u > 0, v = 0).
void writeWind(const std::string& dir, double hours_h, const std::function<double(double, double)>& speed)
{
    passage::test::writeWesterly(dir, SyntheticGrid{-170.0, 1.0, 31, 40.0, -1.0, 21}, hours_h, speed);
}

/// 30N 160W to 30N 150W (about 520 nm, 28 h), open sea.
nlohmann::json stormVoyage(const std::string& windDir)
{
    return {{"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
            {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
            {"time_limit_h", 36.0},
            {"strategies", {"variable-rpm"}},
            {"rpm", {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}}},
            {"grid", {{"stages", 10}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}}},
            {"speed_loss", {{"cform_k", 22.0}}},
            {"environment",
             {{"source", "files"},
              {"files", {windDir + "/u10.nc", windDir + "/v10.nc"}},
              {"bn_from", "wind"},
              {"beaufort_scale", "continuous"}}},
            {"departure_time", "2026-06-01T00:00:00Z"}};
}

/// Writes the moving gale (writeMovingGale) into `dir` and, beside it, the
/// voyage that meets it by leaving at 06Z (5 rpm steps, no refinement), with
/// `limit_h`; returns the voyage file's path.
std::string galeVoyage(const std::string& dir, double limit_h)
{
    passage::test::writeMovingGale(dir);
    nlohmann::json v = stormVoyage(dir);
    v["departure_time"] = "2026-06-01T06:00:00Z";
    v["time_limit_h"] = limit_h;
    v["rpm"]["step"] = 5.0;
    v["refinement"] = {{"max_rounds", 0}};
    const std::string voyage = dir + "/voyage.json";
    writeText(voyage, v.dump(2));
    return voyage;
}

nlohmann::json readJson(const std::string& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

} // namespace

TEST(ForecastCli, SweepFindsTheDepartureThatLetsAMovingStormPass)
{
    const std::string dir = passage::test::scratchDirectory("forecast_cli_storm");
    std::filesystem::create_directories(dir + "/calm");
    std::filesystem::create_directories(dir + "/storm");
    // A light breeze freshening slowly (the moving gale's, without the gale):
    // without a storm, the earlier the better.
    writeWind(dir + "/calm", 72.0, [](double, double t_h) { return 3.0 + 0.02 * t_h; });
    // The gale band, 4° of latitude wide moving north at 0.5°/h: over the
    // track's 30N from t = 12 h to 20 h, so every departure before 20 h meets it.
    passage::test::writeMovingGale(dir + "/storm");
    const std::string voyage = dir + "/voyage.json";
    writeText(voyage, stormVoyage(dir + "/storm").dump(2));
    const std::string window = " --from 2026-06-01T00:00:00Z --to 2026-06-02T06:00:00Z --step 6 ";

    const CliRun calm = run("sweep " + voyage + window + "--set 'environment.files=[\"calm/u10.nc\",\"calm/v10.nc\"]' --json " +
                            dir + "/calm.json");
    ASSERT_EQ(calm.status, 0) << calm.output;
    const CliRun stormy = run("sweep " + voyage + window + "--json " + dir + "/storm.json");
    ASSERT_EQ(stormy.status, 0) << stormy.output;
    EXPECT_NE(stormy.output.find("<- best"), std::string::npos) << stormy.output;

    const nlohmann::json c = readJson(dir + "/calm.json");
    const nlohmann::json s = readJson(dir + "/storm.json");
    ASSERT_EQ(c["departures"].size(), 6u);
    ASSERT_EQ(s["departures"].size(), 6u);
    EXPECT_EQ(c["best"]["variable-rpm"]["departure_time"], "2026-06-01T00:00:00Z");
    // 06Z, 12Z and 18Z still meet the band; 00Z the next day is the first clear.
    EXPECT_EQ(s["best"]["variable-rpm"]["departure_time"], "2026-06-02T00:00:00Z");
    EXPECT_NE(s["best"]["variable-rpm"]["departure_time"], c["best"]["variable-rpm"]["departure_time"]);
    // The best stormy departure burns what the calm file says for that hour:
    // it met only the breeze.
    const auto fuelAt = [](const nlohmann::json& j, size_t i) {
        return j["departures"][i]["results"][0]["fuel_t"].get<double>();
    };
    EXPECT_NEAR(fuelAt(s, 4), fuelAt(c, 4), 1e-9 * fuelAt(c, 4));
    EXPECT_GT(fuelAt(s, 0), fuelAt(c, 0) * 1.01);
    // The sources are the storm files, with their checksums.
    ASSERT_EQ(s["environment"]["sources"].size(), 2u);
    EXPECT_NE(s["environment"]["sources"][0]["path"].get<std::string>().find("storm"), std::string::npos);
}

// A plan on a sea that changes in time whose bucket rounds stop before the
// gap asked says so in its notes, with the gap it did prove; one that closes
// it says nothing of the kind.
// On the gale voyage: at 26 h the gap asked, 0.1 % or 0 %, is proven, and at
// 0 % the JSON's bound is the route's own fuel (the narrowed table prunes
// every label that could come under it). At 24 h, about the least time, the
// rounds stop short of 0 % and the note says how far they got, rounded up.
TEST(ForecastCli, APlanNotProvenWithinTheGapAskedSaysSo)
{
    const std::string dir = passage::test::scratchDirectory("forecast_cli_gap_note");
    const std::vector<std::pair<double, double>> cases = {{26.0, 0.1}, {26.0, 0.0}, {24.0, 0.0}};
    for (const auto& [limit_h, asked] : cases) {
        const std::string voyage = galeVoyage(dir, limit_h);
        const std::string out = dir + "/plan.json";
        const CliRun planned = run("plan " + voyage + " --set optimality_gap_pct=" + std::to_string(asked) +
                                   " --json " + out);
        ASSERT_EQ(planned.status, 0) << planned.output;
        const nlohmann::json r = readJson(out)["results"][0];
        const double gap = r["gap_pct"].get<double>();
        std::string note;
        for (const auto& n : r["notes"])
            if (n.get<std::string>().find("proven within") != std::string::npos)
                note = n;
        SCOPED_TRACE("limit " + std::to_string(limit_h) + " h, optimality_gap_pct " + std::to_string(asked) +
                     ", gap " + std::to_string(gap) + " %");
        if (limit_h == 24.0) {
            ASSERT_GT(gap, 0.0);
            EXPECT_NE(note.find("not the 0 % of optimality_gap_pct"), std::string::npos) << note;
            EXPECT_NE(note.find("stops after 7 rounds"), std::string::npos) << note;
            // The gap rounded up, at 3 decimals from 0.001 % and 6 below.
            const int decimals = gap >= 0.001 ? 3 : 6;
            const double scale = std::pow(10.0, decimals);
            const double shown = std::ceil(gap * scale) / scale;
            ASSERT_GT(shown, 0.0);
            char proven[32];
            std::snprintf(proven, sizeof proven, "within %.*f", decimals, shown);
            std::string expected = proven;
            expected.erase(expected.find_last_not_of('0') + 1);
            EXPECT_NE(note.find(expected + " %"), std::string::npos) << note;
        } else {
            EXPECT_LE(gap, asked);
            EXPECT_EQ(note, "");
            if (asked == 0.0) {
                EXPECT_EQ(gap, 0.0);
                EXPECT_EQ(r["lower_bound_fuel_t"].get<double>(), r["fuel_t"].get<double>());
            }
        }
    }
}

// The fuel against arrival-time curve on a sea that changes in time: the
// gale voyage's curve falls as the limit grows, and at each sampled limit it
// and a plan of that limit alone bracket the same optimum (each one's fuel
// is at least the other's lower bound).
TEST(ForecastCli, TheEtaCurveOnASeaThatChangesInTimeBracketsThePlansOfItsLimits)
{
    const std::string dir = passage::test::scratchDirectory("forecast_cli_eta_curve");
    const std::string voyage = galeVoyage(dir, 30.0);
    const CliRun curved = run("plan " + voyage + " --eta-curve 25:31:1 --json " + dir + "/curve.json");
    ASSERT_EQ(curved.status, 0) << curved.output;
    const nlohmann::json curve = readJson(dir + "/curve.json")["results"][0]["eta_curve"];
    ASSERT_EQ(curve.size(), 7u) << curve.dump();
    for (size_t i = 0; i < curve.size(); ++i) {
        SCOPED_TRACE(curve[i].dump());
        EXPECT_DOUBLE_EQ(curve[i]["time_limit_h"].get<double>(), 25.0 + static_cast<double>(i));
        EXPECT_LE(curve[i]["eta_h"].get<double>(), curve[i]["time_limit_h"].get<double>() + 1e-9);
        EXPECT_LE(curve[i]["lower_bound_fuel_t"].get<double>(), curve[i]["fuel_t"].get<double>());
        if (i > 0)
            EXPECT_LE(curve[i]["fuel_t"].get<double>(), curve[i - 1]["fuel_t"].get<double>());
    }
    // Six hours more let the ship slow down (and keep the gale further
    // astern): the curve must fall by more than 1 %.
    EXPECT_LT(curve[6]["fuel_t"].get<double>(), curve[0]["fuel_t"].get<double>() * 0.99);
    for (const int limit : {25, 28, 31}) {
        const std::string out = dir + "/plan" + std::to_string(limit) + ".json";
        const CliRun alone = run("plan " + voyage + " --set time_limit_h=" + std::to_string(limit) + " --json " + out);
        ASSERT_EQ(alone.status, 0) << alone.output;
        const nlohmann::json r = readJson(out)["results"][0];
        const nlohmann::json& point = curve[static_cast<size_t>(limit - 25)];
        SCOPED_TRACE("limit " + std::to_string(limit) + " h: curve " + point.dump() + ", alone " +
                     std::to_string(r["fuel_t"].get<double>()) + " t, lower " +
                     std::to_string(r["lower_bound_fuel_t"].get<double>()) + " t");
        EXPECT_GE(r["fuel_t"].get<double>(), point["lower_bound_fuel_t"].get<double>() * (1.0 - 1e-12));
        EXPECT_GE(point["fuel_t"].get<double>(), r["lower_bound_fuel_t"].get<double>() * (1.0 - 1e-12));
        // Both within the default 0.1 % of the optimum over the grid.
        EXPECT_LE(r["gap_pct"].get<double>(), 0.1);
        EXPECT_LE(point["gap_pct"].get<double>(), 0.1);
    }
}

TEST(ForecastCli, SweepSaysWhenTheLimitsCloseLegsForEachDeparture)
{
    const std::string dir = passage::test::scratchDirectory("forecast_cli_storm_limits");
    // The moving gale of the sweep test: 17 m/s (BN 7) within 2° of a centre
    // at 22N + 0.5°/h, over a 3 m/s breeze (BN 2).
    writeWind(dir, 72.0, [](double lat, double t_h) { return std::fabs(lat - (22.0 + 0.5 * t_h)) < 2.0 ? 17.0 : 3.0; });
    const std::string voyage = dir + "/voyage.json";
    writeText(voyage, stormVoyage(dir).dump(2));
    const CliRun r = run("sweep " + voyage + " --from 2026-06-01T00:00:00Z --to 2026-06-02T00:00:00Z --step 24 " +
                         "--set limits.max_beaufort=6 --json " + dir + "/sweep.json");
    ASSERT_TRUE(r.status == 0 || r.status == 3) << r.output;
    const nlohmann::json j = readJson(dir + "/sweep.json");
    ASSERT_EQ(j["departures"].size(), 2u);
    // 00Z: the band covers the corridor (30N, ±2 nodes of 10 nm, 0.33°) from
    // (30 - 2 - 0.33 - 22) / 0.5 = 11.3 h to (30 + 2 + 0.33 - 22) / 0.5 = 20.7 h.
    const nlohmann::json first = j["departures"][0]["limits"];
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0]["limit"], "max_beaufort");
    EXPECT_GT(first[0]["legs_closed"].get<int>(), 0);
    EXPECT_GE(first[0]["hours_after_departure"][0].get<double>(), 11.3);
    EXPECT_LE(first[0]["hours_after_departure"][1].get<double>(), 20.7);
    // 24 h later the band is north of 32N for good: nothing is closed.
    const nlohmann::json next = j["departures"][1]["limits"];
    ASSERT_EQ(next.size(), 1u);
    EXPECT_EQ(next[0]["legs_closed"].get<int>(), 0);
    EXPECT_TRUE(next[0]["hours_after_departure"].is_null());
}

TEST(ForecastCli, BadForecastInputsExitTwoNamingTheProblemAndWriteNothing)
{
    const std::string dir = passage::test::scratchDirectory("forecast_cli_bad");
    writeWind(dir, 72.0, [](double, double) { return 5.0; });
    const std::string voyage = dir + "/voyage.json";
    writeText(voyage, stormVoyage(dir).dump(2));
    const std::string out = dir + "/out.json";
    writeText(dir + "/broken.grib2", "GRIB this is not a forecast file at all\n");

    struct BadCase {
        const char* name;
        std::string args;
        std::vector<std::string> mustMention;
    };
    const std::vector<BadCase> cases = {
        {"departure on land, kept as given", "--set departure.lat=35.0 --set departure.lon=140.0 --set departure.as_given=true",
         {"departure 'west' at 35.000N 140.000E is on land"}},
        {"corridor not covered", "--set departure.lat=45.0 --set arrival.lat=45.5",
         {"do not cover the voyage", "u10", "lat 19.50..40.50"}},
        {"time window not covered", "--set time_limit_h=96", {"do not cover the voyage's time", "2026-06-04T00:00:00Z"}},
        {"file GDAL cannot read", "--set 'environment.files=[\"broken.grib2\"]'", {"broken.grib2"}},
        {"missing variable", "--set environment.variables.wind_u=UGRD_NOPE", {"UGRD_NOPE"}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        std::filesystem::remove(out);
        const CliRun r = run("plan " + voyage + " " + c.args + " --json " + out);
        EXPECT_EQ(r.status, 2) << r.output;
        for (const auto& m : c.mustMention)
            EXPECT_NE(r.output.find(m), std::string::npos) << "message lacks '" << m << "': " << r.output;
        EXPECT_FALSE(std::filesystem::exists(out));
        // The sweep refuses the same inputs the same way.
        const CliRun s = run("sweep " + voyage + " " + c.args +
                             " --from 2026-06-01T00:00:00Z --to 2026-06-01T06:00:00Z --step 6 --json " + out);
        EXPECT_EQ(s.status, 2) << s.output;
        EXPECT_FALSE(std::filesystem::exists(out));
    }
    // A window whose later departures run past the data is refused before
    // anything is solved.
    const CliRun late = run("sweep " + voyage + " --from 2026-06-01T00:00:00Z --to 2026-06-03T00:00:00Z --step 12 --json " + out);
    EXPECT_EQ(late.status, 2) << late.output;
    EXPECT_NE(late.output.find("departure 2026-06-03T00:00:00Z"), std::string::npos) << late.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    const CliRun badStep = run("sweep " + voyage + " --from 2026-06-01T00:00:00Z --to 2026-06-01T06:00:00Z --step 0");
    EXPECT_EQ(badStep.status, 2) << badStep.output;
    EXPECT_NE(badStep.output.find("--step"), std::string::npos);
}
