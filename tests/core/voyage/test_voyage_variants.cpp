// The voyage file as a typed request: the environment is one of paper /
// calm / files with only its own keys, and departure_time is read once.
#include "support/InputErrorOf.h"

#include "plan/Planner.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace passage::core;
using passage::test::inputErrorOf;

namespace {

const std::string kGfs = std::string(PASSAGE_TEST_DATA_DIR) + "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";

nlohmann::json withEnvironment(const nlohmann::json& environment)
{
    nlohmann::json j = voyagePresetJson("paper");
    j["environment"] = environment;
    return j;
}

std::string errorOf(const nlohmann::json& doc) { return inputErrorOf([&] { voyageFromJson(doc, "v.json"); }); }

} // namespace

TEST(VoyageEnvironment, FilesWithoutSourceAreForecastFiles)
{
    nlohmann::json j = withEnvironment({{"files", {kGfs}}, {"outside_forecast", "hold"}});
    j["speed_loss"].erase("weather_direction");
    const Voyage v = voyageFromJson(j, "v.json");
    ASSERT_NE(v.environment.files(), nullptr);
    EXPECT_EQ(v.environment.sourceName(), "files");
    EXPECT_EQ(v.environment.files()->files, std::vector<std::string>{kGfs});
    EXPECT_EQ(v.environment.files()->outsideForecast, OutsideForecast::Hold);
    EXPECT_EQ(v.speedLoss.weatherDirection, WeatherDirection::Data) << "files take the direction from the data";
    // The forecast is opened, not the paper field.
    EXPECT_NE(makeEnvironment(v)->describe().find("gfs.t12z.pgrbf120"), std::string::npos);
}

TEST(VoyageEnvironment, AKeyOfAnotherSourceIsRefusedNamingTheSourceThatReadsIt)
{
    struct Case {
        nlohmann::json environment;
        std::string mustSay;
    };
    const std::vector<Case> cases{
        {{{"source", "paper"}, {"files", {kGfs}}},
         "environment.files: read only by source \"files\"; this environment is \"paper\""},
        {{{"source", "calm"}, {"gyre", {{"centre_lat", 40}}}},
         "environment.gyre: read only by source \"paper\"; this environment is \"calm\""},
        {{{"source", "files"}, {"files", {kGfs}}, {"bn_angle_unit", "degrees"}},
         "environment.bn_angle_unit: read only by source \"paper\"; this environment is \"files\""},
        {{{"source", "paper"}, {"bn_from", "wind"}},
         "environment.bn_from: read only by source \"files\"; this environment is \"paper\""},
        {{{"files", {kGfs}}, {"current_speed_mps", 0.3}}, "no \"source\""},
        {{{"bn_from", "wind"}}, "environment.files: missing"},
        {{{"files", {kGfs}}, {"outside_forecast", "ignore"}}, "environment.outside_forecast: expected one of \"error\", \"hold\""},
        {{{"files", {kGfs}}, {"variables", {{"wind_speed", "WIND"}}}}, "environment.variables.wind_speed: unknown key"},
    };
    for (const auto& c : cases)
        EXPECT_NE(errorOf(withEnvironment(c.environment)).find(c.mustSay), std::string::npos)
            << c.environment.dump() << "\n" << errorOf(withEnvironment(c.environment));
}

TEST(VoyageEnvironment, TheWriterWritesOnlyTheChosenSourcesKeys)
{
    const nlohmann::json paper = voyageToJson(voyageFromJson(voyagePresetJson("paper"), "p"))["environment"];
    EXPECT_TRUE(paper.contains("gyre"));
    EXPECT_FALSE(paper.contains("files"));
    const nlohmann::json calm = voyageToJson(voyageFromJson(withEnvironment({{"source", "calm"}}), "c"))["environment"];
    EXPECT_EQ(calm, (nlohmann::json{
                        {"source", "calm"}, {"sampling", "distance"}, {"sample_spacing_nm", 5.0}, {"samples_per_leg", 1}}));
    const Voyage files = voyageFromJson(
        withEnvironment({{"files", {kGfs}}, {"variables", {{"wind_u", "UGRD"}, {"wind_v", "VGRD"}}}, {"bn_from", "wind"}}), "f");
    const nlohmann::json written = voyageToJson(files)["environment"];
    EXPECT_FALSE(written.contains("gyre"));
    EXPECT_FALSE(written.contains("bn_angle_unit"));
    EXPECT_EQ(written["source"], "files");
    EXPECT_EQ(written["variables"]["wind_u"], "UGRD");
    EXPECT_EQ(written["bn_from"], "wind");
    // And it reads back to the same.
    EXPECT_EQ(voyageToJson(voyageFromJson(voyageToJson(files), "again")), voyageToJson(files));
}

TEST(VoyageEnvironment, SettingTheSourceDropsTheKeysTheOldSourceRead)
{
    nlohmann::json j = voyagePresetJson("paper");
    applySetting(j, "environment.source=files");
    EXPECT_FALSE(j["environment"].contains("gyre"));
    EXPECT_FALSE(j["environment"].contains("bn_angle_unit"));
    // The paper's stage reading goes with its field: the files are read along the way.
    EXPECT_FALSE(j["environment"].contains("sampling")) << j["environment"].dump();
    applySetting(j, "environment.files=[\"" + kGfs + "\"]");
    EXPECT_NE(voyageFromJson(j, "set").environment.files(), nullptr);
    // Setting the same source again keeps its keys.
    nlohmann::json p = voyagePresetJson("paper");
    applySetting(p, "environment.source=paper");
    EXPECT_TRUE(p["environment"].contains("gyre"));
    // Without --set source, a key of another source is still refused.
    nlohmann::json q = voyagePresetJson("paper");
    applySetting(q, "environment.files=[\"" + kGfs + "\"]");
    EXPECT_NE(errorOf(q).find("environment.files: read only by source \"files\""), std::string::npos) << errorOf(q);
}

TEST(VoyageDepartureTime, IsReadOnceAndRefusedWhenItIsNotAnIsoUtcTime)
{
    nlohmann::json j = voyagePresetJson("paper");
    for (const char* bad : {"2026-13-01", "tomorrow", "2026-02-30T00:00Z", "2026-06-01T25:00Z", "2026-06-01T00:00:00 PST"}) {
        j["departure_time"] = bad;
        const std::string e = errorOf(j);
        EXPECT_NE(e.find("v.json: departure_time: '" + std::string(bad) + "' is not an ISO 8601 UTC time"), std::string::npos)
            << e;
        EXPECT_NE(e.find("expected YYYY-MM-DDTHH:MM[:SS[.s]] with Z or ±HH:MM"), std::string::npos) << e;
    }
    j["departure_time"] = 20260601;
    EXPECT_NE(errorOf(j).find("departure_time"), std::string::npos);

    j["departure_time"] = "2026-06-01T02:30+02:00";
    const Voyage v = voyageFromJson(j, "v.json");
    ASSERT_TRUE(v.departureTime.has_value());
    EXPECT_EQ(v.departureTime, parseUtcTime("2026-06-01T00:30:00Z"));
    EXPECT_EQ(voyageToJson(v)["departure_time"], "2026-06-01T00:30:00Z");
    EXPECT_EQ(voyageFromJson(voyageToJson(v), "again").departureTime, v.departureTime);
    EXPECT_FALSE(voyageFromJson(voyagePresetJson("paper"), "p").departureTime.has_value());
}

TEST(UtcTimeParser, OneParserForVoyagesRouteFilesAndForecasts)
{
    EXPECT_EQ(parseUtcTime("2023-07-20T10:00Z")->epochSeconds(), 1689847200.0);
    EXPECT_EQ(parseUtcTime("2023-07-20T10:00:00.5-01:30")->epochSeconds(), 1689847200.0 + 5400.0 + 0.5);
    EXPECT_EQ(parseIsoUtc("2023-07-20T10:00:00.5Z"), 1689847200) << "whole seconds for valid times";
    EXPECT_EQ(formatUtcTime(*parseUtcTime("2024-02-29T23:59:59.6Z")), "2024-03-01T00:00:00Z");
    EXPECT_EQ(formatUtcTime(UtcTime::fromEpochSeconds(-1.0)), "1969-12-31T23:59:59Z");
    EXPECT_FALSE(parseUtcTime("2026-06-01T00:00+2:00"));
    EXPECT_FALSE(parseUtcTime("2026-06-01T00:00:00+24:00"));
}

TEST(StrategyTable, NamesReadBackAndTheVoyageKeepsTheOrderAsked)
{
    for (const auto& info : kStrategies) {
        EXPECT_EQ(strategyFromName(info.name), info.strategy) << info.name;
        EXPECT_EQ(isGreatCircle(info.strategy), info.name.rfind("great-circle", 0) == 0) << info.name;
    }
    EXPECT_EQ(heldLevel(Strategy::GreatCircleFixedSpeed), HeldLevel::Speed);
    EXPECT_EQ(heldLevel(Strategy::FixedRpm), HeldLevel::Rpm);
    EXPECT_EQ(heldLevel(Strategy::VariableRpm), HeldLevel::VariesRpm);
    EXPECT_FALSE(strategyFromName("fastest"));
    nlohmann::json j = voyagePresetJson("paper");
    j["strategies"] = {"variable-rpm", "great-circle-fixed-speed"};
    const Voyage v = voyageFromJson(j, "v.json");
    EXPECT_EQ(v.strategies, (std::vector<Strategy>{Strategy::VariableRpm, Strategy::GreatCircleFixedSpeed}));
    EXPECT_EQ(voyageToJson(v)["strategies"], j["strategies"]);
    j["strategies"] = {"fixed-rpm", "fixed-rpm"};
    EXPECT_NE(errorOf(j).find("strategies: strategy \"fixed-rpm\" listed twice"), std::string::npos) << errorOf(j);
}
