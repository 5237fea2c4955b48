#include "util/Error.h"
#include "support/InputErrorOf.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace passage::core;
using passage::test::inputErrorOf;

namespace {

nlohmann::json paper() { return voyagePresetJson("paper"); }

} // namespace

TEST(Voyage, PresetsRoundTrip)
{
    for (const auto& name : voyagePresetNames()) {
        const Voyage v = voyageFromJson(voyagePresetJson(name), name);
        const Voyage again = voyageFromJson(voyageToJson(v), name);
        EXPECT_EQ(voyageToJson(v), voyageToJson(again));
        EXPECT_DOUBLE_EQ(v.timeLimit_h, 240.0);
        EXPECT_EQ(v.grid.stages, 40);
        EXPECT_EQ(v.strategies.size(), 5U);
    }
    EXPECT_DOUBLE_EQ(voyageFromJson(voyagePresetJson("paper"), "p").speedLoss.cformK, 2.7);
    EXPECT_DOUBLE_EQ(voyageFromJson(voyagePresetJson("paper-smooth"), "p").speedLoss.cformK, 22.0);
    EXPECT_EQ(voyageFromJson(voyagePresetJson("paper-smooth"), "p").environment.paper()->bnAngleUnit, AngleUnit::Degrees);
}

TEST(Voyage, RangeLevels)
{
    EXPECT_EQ((Range{65, 90, 0.5}).levels().size(), 51U);
    EXPECT_EQ((Range{17, 25, 0.1}).levels().size(), 81U);
    EXPECT_DOUBLE_EQ((Range{17, 25, 0.1}).levels().back(), 25.0);
}

TEST(Voyage, BadValuesNameTheKey)
{
    auto with = [](const std::string& setting) {
        return inputErrorOf([&] {
            nlohmann::json j = paper();
            applySetting(j, setting);
            voyageFromJson(j, "voyage file 'v.json'");
        });
    };
    EXPECT_NE(with("grid.stages=0").find("grid.stages"), std::string::npos);
    EXPECT_NE(with("grid.stages=2.5").find("whole number"), std::string::npos);
    EXPECT_NE(with("time_limit_h=-1").find("time_limit_h"), std::string::npos);
    EXPECT_NE(with("departure.lat=95").find("departure.lat"), std::string::npos);
    EXPECT_NE(with("rpm.max=10").find("rpm.max"), std::string::npos);
    EXPECT_NE(with("search=bfs").find("\"paper-astar\""), std::string::npos);
    EXPECT_NE(with("speed_loss.weather_direction=sideways").find("speed_loss.weather_direction"), std::string::npos);
    EXPECT_NE(with("grid.colour=1").find("grid.colour: unknown key"), std::string::npos);
    EXPECT_NE(with("strategies=[\"fastest\"]").find("unknown strategy"), std::string::npos);
    EXPECT_EQ(with("arrival.lat=34.8"), ""); // moved, still a different place: valid
    const std::string same = inputErrorOf([] {
        nlohmann::json j = paper();
        j["arrival"] = j["departure"];
        voyageFromJson(j, "v.json");
    });
    EXPECT_NE(same.find("same place"), std::string::npos);
    EXPECT_NE(same.find("v.json"), std::string::npos);
}

TEST(Voyage, SetParsesValuesAndRefusesUnknownPaths)
{
    nlohmann::json j = paper();
    applySetting(j, "grid.stages=80");
    applySetting(j, "environment.bn_angle_unit=degrees");
    applySetting(j, "speed_loss.clip_gain=true");
    const Voyage v = voyageFromJson(j, "x");
    EXPECT_EQ(v.grid.stages, 80);
    EXPECT_EQ(v.environment.paper()->bnAngleUnit, AngleUnit::Degrees);
    EXPECT_TRUE(v.speedLoss.clipGain);
    EXPECT_NE(inputErrorOf([&] { applySetting(j, "nothing"); }).find("KEY=VALUE"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { applySetting(j, "weather.k=1"); }).find("unknown key 'weather'"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { applySetting(j, "time_limit_h.x=1"); }).find("not an object"), std::string::npos);
    // A bare word becomes a JSON string, which must be UTF-8 (the Python
    // module's settings= and the fuzzers reach here without the CLI's check).
    EXPECT_EQ(inputErrorOf([&] { applySetting(j, "departure.name=caf\xE9"); }),
              "--set 'departure.name': the value: byte 0xE9 at offset 3 is not UTF-8; expected UTF-8 text "
              "(type it in a UTF-8 terminal, or check the shell's locale (LANG))");
    EXPECT_NE(inputErrorOf([&] { applySetting(j, "gr\xFFid.stages=3"); }).find("--set: the key: byte 0xFF at offset 2"),
              std::string::npos);
    applySetting(j, "departure.name=caf\xC3\xA9");
    EXPECT_EQ(voyageFromJson(j, "x").departure.name, "caf\xC3\xA9");
}

TEST(Voyage, MalformedFileNamesLineAndColumn)
{
    const std::string path = ::testing::TempDir() + "/bad_voyage.json";
    {
        std::ofstream out(path);
        out << "{\n  \"time_limit_h\": 240,\n  \"grid\": {\"stages\": 40,,}\n}\n";
    }
    const std::string e = inputErrorOf([&] { readVoyageFile(path); });
    EXPECT_NE(e.find("bad_voyage.json"), std::string::npos) << e;
    EXPECT_NE(e.find("line 3"), std::string::npos) << e;
    EXPECT_NE(inputErrorOf([] { readVoyageFile("/nonexistent/v.json"); }).find("cannot be opened"), std::string::npos);
}

TEST(Voyage, ForecastFilesTakeTheWeatherDirectionFromTheData)
{
    // model.md §3: the presets sail head seas; with real data the direction
    // comes from the data, unless the voyage names one.
    nlohmann::json j = voyagePresetJson("paper");
    EXPECT_EQ(voyageFromJson(j, "paper").speedLoss.weatherDirection, WeatherDirection::Head);
    j["environment"] = {{"source", "files"}, {"files", {"gfs.grib2"}}};
    j["speed_loss"].erase("weather_direction");
    EXPECT_EQ(voyageFromJson(j, "files").speedLoss.weatherDirection, WeatherDirection::Data);
    j["speed_loss"]["weather_direction"] = "head";
    EXPECT_EQ(voyageFromJson(j, "files, head").speedLoss.weatherDirection, WeatherDirection::Head);
    // The effective voyage says which, so a saved file keeps it.
    j["speed_loss"].erase("weather_direction");
    EXPECT_EQ(voyageToJson(voyageFromJson(j, "files"))["speed_loss"]["weather_direction"], "data");
}

TEST(Voyage, SetCreatesASectionTheFileLeavesOut)
{
    // A minimal voyage file has no "limits" or "grid": --set still reaches them,
    // as the effective voyage has both; a section no voyage has is refused.
    nlohmann::json j = {{"departure", {{"lat", 30.0}, {"lon", -160.0}}},
                        {"arrival", {{"lat", 30.0}, {"lon", -150.0}}},
                        {"time_limit_h", 40.0}};
    applySetting(j, "limits.max_beaufort=6");
    applySetting(j, "environment.gyre.centre_lat=41");
    applySetting(j, "grid.stages=12");
    const Voyage v = voyageFromJson(j, "minimal");
    ASSERT_TRUE(v.limits.maxBeaufort.has_value());
    EXPECT_DOUBLE_EQ(*v.limits.maxBeaufort, 6.0);
    EXPECT_EQ(v.grid.stages, 12);
    EXPECT_DOUBLE_EQ(v.environment.paper()->gyreCentreLat_deg, 41.0);
    EXPECT_NE(inputErrorOf([&] { applySetting(j, "limit.max_beaufort=6"); }).find("unknown key 'limit'"), std::string::npos);
    EXPECT_NE(inputErrorOf([&] { applySetting(j, "environment.swirl.x=1"); }).find("unknown key 'environment.swirl'"),
              std::string::npos);
}
