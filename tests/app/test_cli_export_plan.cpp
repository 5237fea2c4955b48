// Routes that sail as planned (issue 12): every route passage-cli plan
// exports to RTZ and GPX, read back by passage-cli evaluate with the plan's
// rpm or speed (or variable rpm), burns within 0.1 % of the planned fuel and
// arrives within the time limit. One plan per case, all its strategies and
// both formats from it: the paper preset, paper-smooth, and the paper
// preset on the GFS 2.5 deg wind file (held over the window).
#include "support/CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using passage::test::CliRun;
using passage::test::runCli;

const std::string kGfs = std::string(PASSAGE_TEST_DATA_DIR) + "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";

std::string scratch(const std::string& name)
{
    const auto dir = std::filesystem::path(::testing::TempDir())
                     / ("passage_export_plan_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

nlohmann::json readJson(const std::string& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

/// How `evaluate` is told to sail a planned strategy's route.
std::string evaluateStrategy(const nlohmann::json& result)
{
    const std::string name = result.at("strategy");
    std::ostringstream s;
    s.precision(17);
    if (name.find("rpm") != std::string::npos && name != "variable-rpm")
        s << "--strategy fixed-rpm --rpm " << result.at("rpm").get<double>();
    else if (name.find("speed") != std::string::npos)
        s << "--strategy fixed-speed --speed-kn " << result.at("speed_kn").get<double>();
    else
        s << "--strategy variable-rpm";
    return s.str();
}

/// Plans with `voyageArgs`, exports RTZ and GPX, evaluates each file with the
/// same voyage and returns the worst fuel deviation, percent.
double worstExportDeviation_pct(const std::string& name, const std::string& voyageArgs, int expectedRoutes)
{
    const std::string dir = scratch(name);
    const CliRun plan = runCli("plan " + voyageArgs + " -q --format rtz,gpx --export-dir " + dir + " --json " + dir
                               + "/plan.json");
    EXPECT_TRUE(plan.status == 0 || plan.status == 3) << plan.output;
    const nlohmann::json planned = readJson(dir + "/plan.json");
    const double limit_h = planned.at("voyage").at("time_limit_h");
    double worst = 0.0;
    int routes = 0;
    for (const auto& r : planned.at("results")) {
        if (!r.at("feasible").get<bool>())
            continue;
        ++routes;
        for (const std::string ext : {"rtz", "gpx"}) {
            const std::string file = dir + "/" + r.at("strategy").get<std::string>() + "." + ext;
            const std::string out = file + ".evaluated.json";
            const CliRun e = runCli("evaluate " + file + " " + voyageArgs + " " + evaluateStrategy(r) + " -q --json " + out);
            EXPECT_EQ(e.status, 0) << file << ": " << e.output;
            if (e.status != 0)
                continue;
            const nlohmann::json sailed = readJson(out).at("results").at(0);
            const double fuel = sailed.at("fuel_t"), plannedFuel = r.at("fuel_t");
            const double deviation = 100.0 * std::abs(fuel / plannedFuel - 1.0);
            EXPECT_LE(deviation, 0.1) << file << ": " << fuel << " t against the plan's " << plannedFuel << " t";
            EXPECT_LE(sailed.at("eta_h").get<double>(), limit_h + 1e-6) << file;
            worst = std::max(worst, deviation);
        }
    }
    EXPECT_EQ(routes, expectedRoutes) << plan.output;
    std::cout << name << ": worst deviation of an exported route " << worst << " %\n";
    return worst;
}

} // namespace

TEST(CliExportPlan, PaperPresetRoutesSailAsPlanned)
{
    worstExportDeviation_pct("paper", "--preset paper", 5);
}

TEST(CliExportPlan, PaperSmoothRoutesSailAsPlanned)
{
    worstExportDeviation_pct("smooth", "--preset paper-smooth", 5);
}

// The GFS file's sea stops the great circle at any rpm in 240 h (exit 3,
// two strategies infeasible); the three that route round it are exported.
TEST(CliExportPlan, GfsForecastRoutesSailAsPlanned)
{
    worstExportDeviation_pct("gfs",
                             "--set environment.source=files --set 'environment.files=[\"" + kGfs
                                 + "\"]' --set environment.outside_forecast=hold",
                             3);
}

// RTZ 1.2 on request, validated against its XSD (tests/data/routefiles/rtz/xsd,
// from IEC 61174 via AndyNibbs/RTZ); one generator in the provenance; the
// passage extensions under its URN; and it reads back and sails as planned.
TEST(CliExportPlan, Rtz12OnRequestWithOneGeneratorAndTheUrnNamespace)
{
    const std::string dir = scratch("rtz12");
    const CliRun plan = runCli("plan -q --strategy fixed-rpm --format rtz --rtz-version 1.2 --export-dir " + dir);
    ASSERT_EQ(plan.status, 0) << plan.output;
    const std::string file = dir + "/fixed-rpm.rtz";
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("xmlns=\"http://www.cirm.org/RTZ/1/2\""), std::string::npos) << text;
    EXPECT_NE(text.find("version=\"1.2\""), std::string::npos) << text;
    EXPECT_NE(text.find("xmlns:passage=\"urn:passage:route-extension:1\""), std::string::npos) << text;
    EXPECT_EQ(text.find("passage.example"), std::string::npos) << text;
    size_t generators = 0;
    for (size_t at = text.find("key=\"generator\""); at != std::string::npos; at = text.find("key=\"generator\"", at + 1))
        ++generators;
    EXPECT_EQ(generators, 1u) << text;
    const std::string xsd = std::string(PASSAGE_TEST_DATA_DIR) + "/routefiles/rtz/xsd/RTZ_Schema_version_1_2.xsd";
    const int valid = std::system(("xmllint --noout --schema " + xsd + " " + file).c_str());
    EXPECT_TRUE(WIFEXITED(valid) && WEXITSTATUS(valid) == 0) << "xmllint refused " << file;
    const CliRun e = runCli("evaluate " + file + " -q --strategy fixed-rpm --rpm 72.5");
    EXPECT_EQ(e.status, 0) << e.output;
    const CliRun bad = runCli("plan -q --format rtz --rtz-version 1.3 --export-dir " + dir);
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_NE(bad.output.find("--rtz-version '1.3': expected 1.0, 1.1 or 1.2"), std::string::npos) << bad.output;
}
