// A voyage outside the forecast's valid times: refused (exit 2, naming the
// file, its valid times, the voyage's window and the fix) unless the voyage
// asks for the field to be held, and then the plan's notes say so. Also the
// environment interface the planner, the sweep and the window use instead of
// casting to GriddedEnvironment: coverage with a reason, valid times, the
// field at another departure.
#include "support/ForecastOptions.h"
#include "support/SyntheticForecast.h"

#include "environment/GriddedEnvironment.h"
#include "environment/PaperEnvironment.h"
#include "util/Error.h"
#include "support/CliRun.h"
#include "support/InputErrorOf.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace passage::core;
using passage::test::CliRun;
using passage::test::inputErrorOf;
using passage::test::SyntheticGrid;

namespace {

const std::string kGfs = PASSAGE_TEST_DATA_DIR "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";
const std::string kBaltic = PASSAGE_TEST_DATA_DIR "/forecast/reduced_testdata_weather.nc";
constexpr UtcSeconds kGfsValid = 1295092800;   // 2011-01-15T12:00:00Z, the file's one step
constexpr UtcSeconds kBalticFirst = 1689847200; // 2023-07-20T10:00:00Z, then 9 more 3-hourly
constexpr UtcSeconds kEpoch2026 = 1780272000;   // 2026-06-01T00:00:00Z

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

GriddedEnvironmentOptions optionsFor(const std::string& file, OutsideForecast outside = OutsideForecast::Error)
{
    GriddedEnvironmentOptions o;
    o.files = {file};
    o.outsideForecast = outside;
    return o;
}

/// u10/v10 every 3 h for `hours_h` hours from 2026-06-01T00Z over 20N..40N,
/// 170W..140W: a 5 m/s westerly strengthening 0.1 m/s an hour.
std::vector<std::string> writeWind(const std::string& dir, double hours_h)
{
    return passage::test::writeWesterly(dir, SyntheticGrid{-170.0, 1.0, 31, 40.0, -1.0, 21}, hours_h,
                                        [](double, double t_h) { return 5.0 + 0.1 * t_h; });
}

/// 30N 160W to 30N 150W (about 520 nm), a small grid, variable rpm.
nlohmann::json shortVoyage(const std::vector<std::string>& files, double timeLimit_h)
{
    return {{"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
            {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
            {"time_limit_h", timeLimit_h},
            {"strategies", {"variable-rpm"}},
            {"land", "none"},
            {"grid", {{"stages", 6}, {"lateral_nodes", 1}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}}},
            {"environment", {{"source", "files"}, {"files", files}}}};
}

std::string writeVoyage(const std::string& dir, const nlohmann::json& voyage)
{
    const std::string path = dir + "/voyage.json";
    std::ofstream(path) << voyage.dump(2);
    return path;
}

/// The paper case over the 2011 GFS file, on a small grid to keep it quick.
std::string gfsPlan(const std::string& extra)
{
    return "plan --set environment.source=files --set 'environment.files=[\"" + kGfs +
           "\"]' --strategy great-circle-fixed-rpm --set speed_loss.cform_k=22 --set grid.stages=10 "
           "--set grid.lateral_nodes=2 " +
           extra;
}

} // namespace

TEST(OutsideForecast, ValidTimesOfAOneStepAndAMultiStepFile)
{
    const GriddedEnvironment gfs(optionsFor(kGfs));
    const std::optional<ValidTimes> one = gfs.validTimes();
    ASSERT_TRUE(one.has_value());
    EXPECT_EQ(one->first_utc, kGfsValid);
    EXPECT_EQ(one->last_utc, kGfsValid);
    EXPECT_TRUE(one->singleTime());
    // Without a departure_time the voyage leaves at the forecast's time, and
    // the notes say so.
    EXPECT_EQ(gfs.departureTime_utc(), std::optional<UtcSeconds>(kGfsValid));
    const auto notes = gfs.notes();
    EXPECT_NE(std::find(notes.begin(), notes.end(),
                        "no departure time given: departing at the start of the forecast, 2011-01-15T12:00:00Z"),
              notes.end());
    for (const EnvironmentField& f : gfs.fields()) {
        ASSERT_TRUE(f.validTimes.has_value());
        EXPECT_TRUE(f.validTimes->singleTime());
    }

    const GriddedEnvironment baltic(optionsFor(kBaltic));
    const std::optional<ValidTimes> steps = baltic.validTimes();
    ASSERT_TRUE(steps.has_value());
    EXPECT_EQ(steps->first_utc, kBalticFirst);
    EXPECT_EQ(steps->last_utc, kBalticFirst + 27 * 3600);
    EXPECT_FALSE(steps->singleTime());

    // Analytic fields have no valid times and no departure of their own.
    const PaperEnvironment paper(PaperEnvironment::Settings{});
    EXPECT_FALSE(paper.validTimes().has_value());
    EXPECT_FALSE(paper.departureTime_utc().has_value());
    EXPECT_FALSE(CalmEnvironment().validTimes().has_value());
}

TEST(OutsideForecast, CoverageSaysWhichFieldMissesTheCorridorAndWhatItHolds)
{
    // Tokyo to San Francisco against the Baltic file.
    const std::vector<LatLon> corridor = {{34.80, 140.20}, {45.0, 180.0}, {37.75, -122.70}};
    const GriddedEnvironment baltic(optionsFor(kBaltic));
    const Coverage c = baltic.coverage(corridor, 0.0, 3600.0);
    EXPECT_FALSE(c.ok);
    EXPECT_TRUE(contains(c.reason, "forecast data do not cover the voyage: ")) << c.reason;
    EXPECT_TRUE(contains(c.reason, kBaltic)) << c.reason;
    EXPECT_TRUE(contains(c.reason, "holds lon 13.04..14.03, lat 54.04..55.03")) << c.reason;
    EXPECT_TRUE(contains(c.reason, "the voyage needs lon 140.20..237.30, lat 34.80..45.00")) << c.reason;
    EXPECT_TRUE(contains(c.reason, "point 1 of the corridor, 34.80N 140.20E, is outside")) << c.reason;
    // requireCoverage throws the same reason.
    EXPECT_EQ(inputErrorOf([&] { baltic.requireCoverage(corridor, 0.0, 3600.0); }), c.reason);
    // Holding does not stretch the grid: the corridor is still refused.
    EXPECT_FALSE(GriddedEnvironment(optionsFor(kBaltic, OutsideForecast::Hold)).coverage(corridor, 0.0, 3600.0).ok);

    // The analytic fields cover everything.
    EXPECT_TRUE(PaperEnvironment(PaperEnvironment::Settings{}).coverage(corridor, 0.0, 1e9).ok);
    EXPECT_TRUE(CalmEnvironment().requireCoverage(corridor, 0.0, 1e9).empty());
}

TEST(OutsideForecast, HoldReadsTheNearestValidTimeAndSaysSo)
{
    const std::string dir = passage::test::scratchDirectory("outside_forecast_hold");
    GriddedEnvironmentOptions o;
    o.files = writeWind(dir, 24.0);
    o.departureTime_utc = kEpoch2026;
    const std::vector<LatLon> corridor = {{30.0, -160.0}, {30.0, -150.0}};

    // By default a window past the data's end is refused, and the field
    // there has no value.
    const GriddedEnvironment strict(o);
    const Coverage refused = strict.coverage(corridor, 0.0, 36 * 3600.0);
    EXPECT_FALSE(refused.ok);
    EXPECT_TRUE(contains(refused.reason, "holds valid times 2026-06-01T00:00:00Z .. 2026-06-02T00:00:00Z")) << refused.reason;
    EXPECT_TRUE(contains(refused.reason, "the voyage needs 2026-06-01T00:00:00Z .. 2026-06-02T12:00:00Z")) << refused.reason;
    EXPECT_TRUE(contains(refused.reason, "environment.outside_forecast: \"hold\"")) << refused.reason;
    EXPECT_TRUE(std::isnan(strict.at({30.0, -155.0}, 30 * 3600.0).beaufort));
    EXPECT_TRUE(strict.coverage(corridor, 0.0, 24 * 3600.0).ok);

    // Held: the last step (5 + 0.1 × 24 = 7.4 m/s at 24 h) stands after the end.
    o.outsideForecast = OutsideForecast::Hold;
    const GriddedEnvironment held(o);
    const Coverage c = held.coverage(corridor, 0.0, 36 * 3600.0);
    ASSERT_TRUE(c.ok) << c.reason;
    ASSERT_EQ(c.notes.size(), 2u); // u10.nc and v10.nc
    EXPECT_EQ(c.notes[0], "u10.nc: the forecast is valid 2026-06-01T00:00:00Z to 2026-06-02T00:00:00Z; held at its "
                          "nearest valid time for the voyage 2026-06-01T00:00:00Z–2026-06-02T12:00:00Z "
                          "(environment.outside_forecast: \"hold\")");
    EXPECT_DOUBLE_EQ(held.beaufortAt({30.0, -155.0}, 30 * 3600.0).continuous,
                     held.beaufortAt({30.0, -155.0}, 24 * 3600.0).continuous);
    EXPECT_NEAR(held.beaufortAt({30.0, -155.0}, 30 * 3600.0).continuous, std::pow(7.4 / 0.836, 2.0 / 3.0), 1e-5);
    // Within the data, holding changes nothing and says nothing.
    EXPECT_DOUBLE_EQ(held.beaufortAt({30.0, -155.0}, 12 * 3600.0).continuous,
                     strict.beaufortAt({30.0, -155.0}, 12 * 3600.0).continuous);
    EXPECT_TRUE(held.coverage(corridor, 0.0, 24 * 3600.0).notes.empty());
}

TEST(OutsideForecast, VoyageFileKeyIsReadAndCheckedAndTheFieldMovesWithTheDeparture)
{
    const nlohmann::json hold = {{"files", {kGfs}}, {"outside_forecast", "hold"}};
    EXPECT_EQ(passage::test::forecastOptions(hold).outsideForecast, OutsideForecast::Hold);
    const nlohmann::json error = {{"files", {kGfs}}, {"outside_forecast", "error"}};
    EXPECT_EQ(passage::test::forecastOptions(error).outsideForecast, OutsideForecast::Error);
    EXPECT_EQ(passage::test::forecastOptions({{"files", {kGfs}}}).outsideForecast, OutsideForecast::Error);
    const std::string bad =
        inputErrorOf([] { passage::test::forecastOptions({{"files", {kGfs}}, {"outside_forecast", "sometimes"}}); });
    EXPECT_EQ(bad, "test voyage: environment.outside_forecast: expected one of \"error\", \"hold\", got \"sometimes\"");

    // atDeparture through the interface: the forecast at another start,
    // sharing what was read; an analytic field is itself at any departure.
    const EnvironmentPtr gfs = std::make_shared<GriddedEnvironment>(passage::test::forecastOptions(hold));
    const EnvironmentPtr later = gfs->atDeparture(kEpoch2026);
    EXPECT_NE(later, gfs);
    EXPECT_EQ(later->departureTime_utc(), std::optional<UtcSeconds>(kEpoch2026));
    EXPECT_EQ(later->at({40.0, 180.0}, 0.0).beaufort, gfs->at({40.0, 180.0}, 0.0).beaufort);
    const EnvironmentPtr paper = std::make_shared<PaperEnvironment>(PaperEnvironment::Settings{});
    EXPECT_EQ(paper->atDeparture(kEpoch2026), paper);

    // What the legend asks: currents, calm.
    EXPECT_FALSE(gfs->hasCurrents());
    EXPECT_FALSE(gfs->isCalm());
    EXPECT_TRUE(paper->hasCurrents());
    EXPECT_TRUE(CalmEnvironment().isCalm());
    EXPECT_FALSE(CalmEnvironment().hasCurrents());
}

TEST(OutsideForecastCli, ForecastFromAnotherYearIsRefusedNamingFileTimesAndFix)
{
    const std::string dir = passage::test::scratchDirectory("outside_forecast_cli_2011");
    const std::string out = dir + "/plan.json";
    const CliRun r = passage::test::runCli(gfsPlan("--set departure_time=2026-01-01T00:00:00Z --json " + out));
    EXPECT_EQ(r.status, 2) << r.output;
    for (const std::string part :
         {"forecast data do not cover the voyage's time", "gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2",
          "is valid 2011-01-15T12:00:00Z only", "the voyage needs 2026-01-01T00:00:00Z .. 2026-01-11T00:00:00Z",
          "set environment.outside_forecast: \"hold\""})
        EXPECT_TRUE(contains(r.output, part)) << "lacks '" << part << "': " << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(OutsideForecastCli, ForecastFromAnotherYearHeldPlansAndTheNotesSaySo)
{
    const std::string dir = passage::test::scratchDirectory("outside_forecast_cli_2011_hold");
    const std::string out = dir + "/plan.json";
    const CliRun r = passage::test::runCli(
        gfsPlan("--set departure_time=2026-01-01T00:00:00Z --set environment.outside_forecast=hold --json " + out));
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string note = "gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2: the forecast is valid 2011-01-15T12:00:00Z "
                             "only; held for the voyage 2026-01-01T00:00:00Z–2026-01-11T00:00:00Z";
    EXPECT_TRUE(contains(r.output, "note: " + note)) << r.output;
    std::ifstream in(out);
    const nlohmann::json plan = nlohmann::json::parse(in);
    bool inJson = false;
    for (const auto& n : plan.at("notes"))
        inJson = inJson || contains(n.get<std::string>(), note);
    EXPECT_TRUE(inJson) << plan.at("notes").dump();
}

TEST(OutsideForecastCli, MultiStepForecastEndingBeforeTheTimeLimitIsRefused)
{
    const std::string dir = passage::test::scratchDirectory("outside_forecast_cli_short");
    const std::vector<std::string> files = writeWind(dir, 24.0);
    nlohmann::json voyage = shortVoyage(files, 36.0);
    voyage["departure_time"] = "2026-06-01T00:00:00Z";
    const std::string path = writeVoyage(dir, voyage);
    const CliRun r = passage::test::runCli("plan " + path + " --quiet");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "u10.nc, u10) holds valid times 2026-06-01T00:00:00Z .. 2026-06-02T00:00:00Z"))
        << r.output;
    EXPECT_TRUE(contains(r.output, "the voyage needs 2026-06-01T00:00:00Z .. 2026-06-02T12:00:00Z")) << r.output;
    EXPECT_TRUE(contains(r.output, "environment.outside_forecast: \"hold\"")) << r.output;

    // Held, it plans.
    const CliRun held = passage::test::runCli("plan " + path + " --set environment.outside_forecast=hold");
    EXPECT_EQ(held.status, 0) << held.output;
    EXPECT_TRUE(contains(held.output, "held at its nearest valid time")) << held.output;

    // 48 h of data hold the 36 h voyage: without a departure_time it leaves
    // at the forecast's start and plans with no key set.
    const std::string longer = passage::test::scratchDirectory("outside_forecast_cli_long");
    nlohmann::json inside = shortVoyage(writeWind(longer, 48.0), 36.0);
    const CliRun r2 = passage::test::runCli("plan " + writeVoyage(longer, inside));
    EXPECT_EQ(r2.status, 0) << r2.output;
    EXPECT_TRUE(contains(r2.output, "departing at the start of the forecast, 2026-06-01T00:00:00Z")) << r2.output;
    EXPECT_FALSE(contains(r2.output, "held")) << r2.output;
}

// evaluate holds someone else's route to the same rule as a plan: a forecast
// that does not cover the voyage's window is refused, or held when asked.
TEST(OutsideForecastCli, EvaluateOfARouteOverAForecastFromAnotherYearIsRefusedOrHeld)
{
    const std::string route = std::string(PASSAGE_TEST_DATA_DIR) + "/routefiles/golden/pacific-dateline.gpx";
    const std::string evaluate = "evaluate " + route + " --strategy fixed-rpm --rpm 72 --set environment.source=files "
                                 "--set 'environment.files=[\"" + kGfs + "\"]' --set speed_loss.cform_k=22 "
                                 "--set departure_time=2026-01-01T00:00:00Z";
    const CliRun refused = passage::test::runCli(evaluate);
    EXPECT_EQ(refused.status, 2) << refused.output;
    EXPECT_TRUE(contains(refused.output, "is valid 2011-01-15T12:00:00Z only")) << refused.output;

    const CliRun held = passage::test::runCli(evaluate + " --set environment.outside_forecast=hold");
    ASSERT_EQ(held.status, 0) << held.output;
    EXPECT_TRUE(contains(held.output, "the forecast is valid 2011-01-15T12:00:00Z only; held for the voyage "
                                      "2026-01-01T00:00:00Z–2026-01-11T00:00:00Z"))
        << held.output;
}
