// The typed voyage through the command line: command, exit status, message.
#include "support/CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using passage::test::CliRun;
using passage::test::runCli;

const std::string kGfs = std::string(PASSAGE_TEST_DATA_DIR) + "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";

/// A small voyage file (a short crossing inside the GFS file's cover) with
/// the given environment and extra top-level keys.
std::string voyageFile(const std::string& name, const nlohmann::json& environment, const nlohmann::json& extra = {})
{
    nlohmann::json j = {{"departure", {{"name", "A"}, {"lat", 35.0}, {"lon", 150.0}}},
                        {"arrival", {{"name", "B"}, {"lat", 38.0}, {"lon", 170.0}}},
                        {"time_limit_h", 60.0},
                        {"grid", {{"stages", 6}, {"lateral_nodes", 2}}},
                        {"land", "none"},
                        {"strategies", {"great-circle-fixed-rpm", "fixed-rpm"}},
                        {"environment", environment}};
    if (extra.is_object())
        for (const auto& [key, value] : extra.items())
            j[key] = value;
    const auto dir = std::filesystem::path(::testing::TempDir()) / ("passage_variants_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path) << j.dump(2);
    return path;
}

} // namespace

TEST(CliVoyage, FilesWithoutSourceOpenTheForecast)
{
    const std::string path = voyageFile("files.json", {{"files", {kGfs}}, {"outside_forecast", "hold"}});
    const CliRun r = runCli("plan " + path);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("gridded forecast"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("paper analytic field"), std::string::npos) << r.output;
}

TEST(CliVoyage, AKeyOfAnotherSourceExitsTwoNamingItAndItsSource)
{
    struct Case {
        std::string name;
        nlohmann::json environment;
        std::string mustSay;
    };
    const std::vector<Case> cases{
        {"files-paper.json", {{"source", "paper"}, {"files", {kGfs}}},
         "environment.files: read only by source \"files\"; this environment is \"paper\""},
        {"gyre-calm.json", {{"source", "calm"}, {"gyre", {{"centre_lat", 40}}}},
         "environment.gyre: read only by source \"paper\"; this environment is \"calm\""},
        {"unit-files.json", {{"files", {kGfs}}, {"bn_angle_unit", "degrees"}, {"source", "files"}},
         "environment.bn_angle_unit: read only by source \"paper\"; this environment is \"files\""},
        {"bnfrom-paper.json", {{"source", "paper"}, {"bn_from", "wind"}},
         "environment.bn_from: read only by source \"files\"; this environment is \"paper\""},
        {"two.json", {{"files", {kGfs}}, {"gyre", {{"centre_lat", 40}}}}, "but no \"source\""},
    };
    for (const auto& c : cases) {
        const CliRun r = runCli("plan " + voyageFile(c.name, c.environment));
        EXPECT_EQ(r.status, 2) << c.name << "\n" << r.output;
        EXPECT_NE(r.output.find(c.mustSay), std::string::npos) << c.name << "\n" << r.output;
    }
}

TEST(CliVoyage, ABadDepartureTimeExitsTwoNamingIt)
{
    for (const char* bad : {"2026-13-01", "tomorrow"}) {
        const CliRun r = runCli("plan " + voyageFile("bad-time.json", {{"source", "calm"}}, {{"departure_time", bad}}));
        EXPECT_EQ(r.status, 2) << bad << "\n" << r.output;
        EXPECT_NE(r.output.find("departure_time: '" + std::string(bad) + "' is not an ISO 8601 UTC time; expected"),
                  std::string::npos)
            << r.output;
    }
    const CliRun set = runCli("plan --set departure_time=tomorrow");
    EXPECT_EQ(set.status, 2) << set.output;
    EXPECT_NE(set.output.find("departure_time"), std::string::npos) << set.output;
}

TEST(CliVoyage, ADepartureTimeThatParsesRoundTripsThroughTheJsonOutput)
{
    const std::string json = std::filesystem::path(::testing::TempDir()) / ("variants_" + std::to_string(::getpid()) + ".json");
    const CliRun r = runCli("plan " + voyageFile("good-time.json", {{"source", "calm"}}, {{"departure_time", "2026-06-01T02:30+02:00"}}) +
                            " --quiet --json " + json);
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream in(json);
    const auto doc = nlohmann::json::parse(in);
    EXPECT_EQ(doc.at("voyage").at("departure_time"), "2026-06-01T00:30:00Z");
}

TEST(CliVoyage, SettingTheSourceOnThePaperPresetSwitchesTheVariant)
{
    // The README's forecast command: the preset's paper keys are dropped.
    const CliRun r = runCli("plan --set environment.source=files --set 'environment.files=[\"" + kGfs +
                            "\"]' --set environment.outside_forecast=hold --set speed_loss.weather_direction=data "
                            "--set speed_loss.cform_k=22 --strategy great-circle-fixed-rpm --quiet");
    EXPECT_EQ(r.status, 0) << r.output;
    const CliRun without = runCli("plan --set 'environment.files=[\"" + kGfs + "\"]' --quiet");
    EXPECT_EQ(without.status, 2) << without.output;
    EXPECT_NE(without.output.find("environment.files: read only by source \"files\""), std::string::npos) << without.output;
}
