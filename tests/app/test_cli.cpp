#include "support/CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using passage::test::CliRun;

CliRun run(const std::string& args) { return passage::test::runCli(args); }

std::string tempDir()
{
    const auto dir = std::filesystem::path(::testing::TempDir()) / ("passage_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::string writeFile(const std::string& name, const std::string& text)
{
    const std::string path = tempDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
}

} // namespace

TEST(Cli, PlansThePaperCaseAndWritesJsonAndExports)
{
    const std::string dir = tempDir();
    const std::string json = dir + "/plan.json";
    std::filesystem::create_directories(dir + "/routes");
    const CliRun r = run("plan --json " + json + " --export-dir " + dir + "/routes");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* name : {"fixed-speed", "fixed-rpm", "variable-rpm", "great-circle-fixed-speed", "great-circle-fixed-rpm"}) {
        EXPECT_NE(r.output.find(name), std::string::npos) << name;
        EXPECT_TRUE(std::filesystem::exists(dir + "/routes/" + name + ".csv")) << name;
    }
    EXPECT_NE(r.output.find("fuel t"), std::string::npos);
    std::ifstream in(json);
    const auto doc = nlohmann::json::parse(in);
    ASSERT_EQ(doc.at("results").size(), 5U);
    for (const auto& res : doc.at("results")) {
        for (const char* key : {"strategy", "feasible", "fuel_t", "co2_t", "eta_h", "distance_nm", "relative_fuel_pct",
                                "lower_bound_fuel_t", "gap_pct", "expanded_nodes", "solve_ms", "legs"})
            EXPECT_TRUE(res.contains(key)) << key;
        const auto& leg = res.at("legs").at(0);
        for (const char* key : {"from", "to", "start_h", "duration_h", "rpm", "stw_kn", "sog_kn", "power_kw", "fuel_t",
                                "bn", "weather_angle_deg", "current_mps"})
            EXPECT_TRUE(leg.contains(key)) << key;
        EXPECT_NEAR(res.at("co2_t").get<double>(), 3.114 * res.at("fuel_t").get<double>(), 1e-6);
    }
    EXPECT_EQ(doc.at("voyage").at("preset"), "paper");
    EXPECT_TRUE(doc.at("results")[1].contains("rpm"));
    EXPECT_TRUE(doc.at("results")[0].contains("speed_kn"));
}

TEST(Cli, PresetPrintsAVoyageFileThatPlans)
{
    const CliRun p = run("preset paper-smooth");
    ASSERT_EQ(p.status, 0) << p.output;
    const auto doc = nlohmann::json::parse(p.output);
    EXPECT_DOUBLE_EQ(doc.at("speed_loss").at("cform_k").get<double>(), 22.0);
    const std::string path = writeFile("smooth.json", p.output);
    const CliRun r = run("plan " + path + " --strategy great-circle-fixed-rpm --quiet");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(run("preset nowhere").status, 2);
}

TEST(Cli, BadInputsExitTwoWithTheKeyOrLine)
{
    struct Case {
        std::string args;
        std::string mustSay;
    };
    const std::string malformed = writeFile("malformed.json", "{\n \"time_limit_h\": 240,\n \"grid\": [\n");
    const std::string empty = writeFile("empty.json", "");
    const std::string unknown = writeFile("unknown.json", R"({"departure": {"lat": 34.8, "lon": 140.2}, "arrival": {"lat": 37.75, "lon": -122.7}, "time_limit_h": 240, "wind": 3})");
    const std::string range = writeFile("range.json", R"({"departure": {"lat": 34.8, "lon": 140.2}, "arrival": {"lat": 37.75, "lon": -122.7}, "time_limit_h": 240, "grid": {"lateral_spacing_nm": -30}})");
    const std::string same = writeFile("same.json", R"({"departure": {"lat": 34.8, "lon": 140.2}, "arrival": {"lat": 34.8, "lon": 140.2}, "time_limit_h": 240})");
    const std::vector<Case> cases{
        {"plan " + malformed, "line 4"},
        {"plan " + empty, "empty"},
        {"plan /nonexistent/voyage.json", "cannot be opened"},
        {"plan " + unknown, "wind: unknown key"},
        {"plan " + range, "grid.lateral_spacing_nm"},
        {"plan " + same, "same place"},
        {"plan --set grid.stages", "KEY=VALUE"},
        {"plan --set grid.stages=-3", "grid.stages"},
        {"plan --set nosuch.key=1", "unknown key 'nosuch'"},
        {"plan --strategy fastest", "unknown strategy"},
        {"plan --frobnicate", "unknown option"},
        {"plan --preset nowhere", "unknown preset"},
    };
    for (const auto& c : cases) {
        const CliRun r = run(c.args);
        EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.mustSay), std::string::npos) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find("error"), std::string::npos) << c.args;
    }
}

TEST(Cli, UnreachableTimeLimitExitsThreeWithTheLeastTime)
{
    const CliRun r = run("plan --set time_limit_h=150 --strategy fixed-rpm --quiet");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("least time reachable at 90.0 rpm"), std::string::npos) << r.output;
}

TEST(Cli, NothingHalfWrittenOnFailure)
{
    const std::string dir = tempDir();
    const std::string out = dir + "/never.json";
    std::filesystem::remove(out);
    const CliRun bad = run("plan --set grid.stages=0 --json " + out);
    EXPECT_EQ(bad.status, 2);
    EXPECT_FALSE(std::filesystem::exists(out));
    const CliRun noDir = run("plan --strategy great-circle-fixed-rpm --json " + dir + "/missing/dir/plan.json --quiet");
    EXPECT_EQ(noDir.status, 2) << noDir.output;
    EXPECT_NE(noDir.output.find("missing/dir"), std::string::npos) << noDir.output;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

// A route planned here, exported and read back, sailed the way it was
// planned, costs what the plan said.
TEST(Cli, EvaluateReproducesThePlanFromItsExportedRoute)
{
    const std::string dir = tempDir() + "/evaluate";
    std::filesystem::create_directories(dir);
    const CliRun plan = run("plan --strategy fixed-speed --strategy fixed-rpm --export-dir " + dir + " --format geojson --json " +
                            dir + "/plan.json --quiet");
    ASSERT_EQ(plan.status, 0) << plan.output;
    std::ifstream in(dir + "/plan.json");
    const auto doc = nlohmann::json::parse(in);
    const auto& fs = doc.at("results")[0];
    const auto& fr = doc.at("results")[1];
    char speed[32], rpm[32];
    std::snprintf(speed, sizeof speed, "%.1f", fs.at("speed_kn").get<double>());
    std::snprintf(rpm, sizeof rpm, "%.1f", fr.at("rpm").get<double>());
    const CliRun a = run("evaluate " + dir + "/fixed-speed.geojson --strategy fixed-speed --speed-kn " + speed +
                         " --quiet --json " + dir + "/a.json");
    ASSERT_EQ(a.status, 0) << a.output;
    const CliRun b = run("evaluate " + dir + "/fixed-rpm.geojson --strategy fixed-rpm --rpm " + rpm + " --quiet --json " +
                         dir + "/b.json");
    ASSERT_EQ(b.status, 0) << b.output;
    const auto ra = nlohmann::json::parse(std::ifstream(dir + "/a.json")).at("results")[0];
    const auto rb = nlohmann::json::parse(std::ifstream(dir + "/b.json")).at("results")[0];
    EXPECT_NEAR(ra.at("fuel_t").get<double>(), fs.at("fuel_t").get<double>(), 1e-6 * fs.at("fuel_t").get<double>());
    EXPECT_NEAR(ra.at("eta_h").get<double>(), fs.at("eta_h").get<double>(), 1e-6);
    EXPECT_NEAR(rb.at("fuel_t").get<double>(), fr.at("fuel_t").get<double>(), 1e-6 * fr.at("fuel_t").get<double>());
    // The least fuel along the same track within 240 h can only be lower.
    const CliRun c = run("evaluate " + dir + "/fixed-rpm.geojson --quiet --json " + dir + "/c.json");
    ASSERT_EQ(c.status, 0) << c.output;
    const auto rc = nlohmann::json::parse(std::ifstream(dir + "/c.json")).at("results")[0];
    EXPECT_LE(rc.at("fuel_t").get<double>(), fr.at("fuel_t").get<double>() + 1e-9);
    EXPECT_LE(rc.at("eta_h").get<double>(), 240.0);
}

TEST(Cli, EvaluateRejectsBadRoutes)
{
    const std::string empty = writeFile("empty.gpx", "");
    const std::string one = writeFile("one.csv", "lat_deg,lon_deg\n35,140\n");
    for (const auto& args : {"evaluate " + empty, "evaluate " + one, std::string("evaluate /nonexistent.rtz"),
                             std::string("evaluate"), "evaluate " + one + " --strategy fixed-rpm"}) {
        const CliRun r = run(args);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("error"), std::string::npos) << args;
    }
}
