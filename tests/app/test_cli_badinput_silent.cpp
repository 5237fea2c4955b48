// passage-cli against inputs it used to accept in silence (a wrong answer
// with exit 0) or refuse for the wrong reason: each is now exit 2 naming the
// file, key or line and what was expected.
#include "support/CliRun.h"
#include "support/SyntheticForecast.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using passage::test::CliRun;
using passage::test::NetcdfVariable;
using passage::test::SyntheticGrid;

CliRun run(const std::string& args) { return passage::test::runCli(args); }

std::string writeText(const std::string& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

void expectRefused(const CliRun& r, std::initializer_list<std::string> mentions, int status = 2)
{
    EXPECT_EQ(r.status, status) << r.output;
    for (const std::string& m : mentions)
        EXPECT_NE(r.output.find(m), std::string::npos) << "expected '" << m << "' in: " << r.output.substr(0, 2000);
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output.substr(0, 2000);
}

/// 30N 160W to 30N 150W (about 520 nm), open sea, over the given files.
std::string forecastVoyage(const std::string& dir, const nlohmann::json& files)
{
    const nlohmann::json v = {
        {"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
        {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
        {"time_limit_h", 36.0},
        {"strategies", {"variable-rpm"}},
        {"rpm", {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}}},
        {"grid", {{"stages", 10}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}}},
        {"environment", {{"source", "files"}, {"files", files}, {"bn_from", "wind"}}},
        {"departure_time", "2026-06-01T00:00:00Z"}};
    return writeText(dir + "/voyage.json", v.dump(2));
}

const SyntheticGrid kNorthPacific{-170.0, 1.0, 31, 40.0, -1.0, 21};

} // namespace

TEST(BadInputSilent, AForecastWithUButNoVIsRefused)
{
    const std::string dir = passage::test::scratchDirectory("badinput_u_no_v");
    const std::vector<std::string> both = passage::test::writeWesterly(
        dir, kNorthPacific, 48.0, [](double, double) { return 10.0; });
    const CliRun r = run("plan --quiet " + forecastVoyage(dir, {both[0]}));
    expectRefused(r, {both[0], "u10", "without its other component", "expected both U and V"});
}

TEST(BadInputSilent, NoDataAtTheArrivalIsNamedAsTheCauseNotTheSea)
{
    const std::string dir = passage::test::scratchDirectory("badinput_nodata_hole");
    // No wind value within 1.5° of the arrival, 30N 150W: stored as the
    // packed variable's _FillValue, as a forecast masks a cell.
    std::vector<double> hours;
    for (double h = 0.0; h <= 48.0; h += 3.0)
        hours.push_back(h);
    const auto hole = [](double lon, double lat) { return std::fabs(lat - 30.0) <= 1.5 && std::fabs(lon + 150.0) <= 1.5; };
    passage::test::writeNetcdf(dir + "/u10.nc", kNorthPacific, hours, "2026-06-01T00:00:00",
                               {"u10", "eastward_wind", "m s-1",
                                [&](double lon, double lat, int) { return hole(lon, lat) ? std::nan("") : 8.0; }, 0.01});
    passage::test::writeNetcdf(dir + "/v10.nc", kNorthPacific, hours, "2026-06-01T00:00:00",
                               {"v10", "northward_wind", "m s-1",
                                [&](double lon, double lat, int) { return hole(lon, lat) ? std::nan("") : 0.0; }, 0.01});
    const CliRun r = run("plan --quiet " + forecastVoyage(dir, {dir + "/u10.nc", dir + "/v10.nc"}));
    // The grid: 10 stages of 52 nm (1° of longitude at 30N), one node at each
    // end and 5 across the 9 inner stages: 47. All four cells around a node
    // are in the hole at the arrival (150W) and at the 5 nodes of the stage
    // before it (near 151W); the stage near 152W has the 152W column: 6 of 47.
    expectRefused(r, {"the forecast has a hole on the route, which may be why", "u10", "has no data (NoData) at 6 of 47",
                      "the departure or arrival among them"},
                  3);
}

TEST(BadInputSilent, ADirectoryGivenAsAForecastSaysSo)
{
    const std::string dir = passage::test::scratchDirectory("badinput_forecast_dir");
    std::filesystem::create_directories(dir + "/gfs");
    expectRefused(run("plan --quiet " + forecastVoyage(dir, {dir + "/gfs"})), {dir + "/gfs", "is a directory"});
}

TEST(BadInputSilent, DuplicateKeysInVoyageAndGeoJsonAreRefused)
{
    const std::string dir = passage::test::scratchDirectory("badinput_duplicate_keys");
    const std::string voyage = writeText(dir + "/v.json", "{\"grid\": {\"stages\": 40,\n \"stages\": 80}}");
    expectRefused(run("plan --quiet " + voyage), {voyage, "grid.stages", "given twice"});
    const std::string route = writeText(
        dir + "/r.geojson", "{\"type\": \"LineString\", \"coordinates\": [[140, 30], [150, 31]], \"coordinates\": []}");
    expectRefused(run("evaluate " + route + " --quiet"), {route, "coordinates", "given twice"});
}

// Found by fuzz_voyage in CI: a voyage file that is a number or an array,
// with a --set, was exit 1 "internal error" (nlohmann's type_error 305).
TEST(BadInputSilent, AVoyageFileThatIsNotAnObjectIsRefusedWithOrWithoutSet)
{
    const std::string dir = passage::test::scratchDirectory("badinput_voyage_not_object");
    const std::string number = writeText(dir + "/number.json", "2e7");
    const std::string array = writeText(dir + "/array.json", "[1, 2]");
    expectRefused(run("plan --quiet " + number + " --set departure.port=CNSHA"),
                  {number, "the top level is number", "expected a JSON object"});
    expectRefused(run("plan --quiet " + array + " --set grid.stages=3"),
                  {array, "the top level is array", "expected a JSON object"});
    expectRefused(run("plan --quiet " + array), {array, "the top level is array"});
}

TEST(BadInputSilent, AShipOutsidePhysicalSenseIsRefused)
{
    expectRefused(run("plan --quiet --set ship.lpp_m=1e308"), {"ship.lpp_m", "physical range", "(0, 500]"});
    expectRefused(run("plan --quiet --set ship.draught_m=500"), {"ship.draught_m", "(0, 40]"});
    expectRefused(run("plan --quiet --set ship.draught_m=30"), {"ship.draught_m", "more than the depth_m 24.2"});
    expectRefused(run("plan --quiet --set ship.propeller_blades=2.5"), {"ship.propeller_blades", "2 to 9", "2.5"});
    // K_Q(J) = -0.01 everywhere: every leg would be "unsailable in the sea met".
    expectRefused(run("plan --quiet --set 'ship.kq_coefficients=[0,0,0,-0.01]'"),
                  {"ship.kq_coefficients", "K_Q(", "= -0.01", "expected a positive torque coefficient"});
}

TEST(BadInputSilent, DegenerateImportedRoutesAreRefused)
{
    const std::string dir = passage::test::scratchDirectory("badinput_degenerate_route");
    const std::string same = writeText(dir + "/same.csv", "lat_deg,lon_deg\n30,-160\n30,-160\n");
    expectRefused(run("evaluate " + same + " --quiet"), {same, "leg 0", "both waypoints are at"});
    // 0N 0E to 0N 179.9E: 10 794 nm along the equator, its great circle not unique.
    const std::string antipodal = writeText(dir + "/far.csv", "lat_deg,lon_deg\n0,0\n0,179.9\n");
    expectRefused(run("evaluate " + antipodal + " --quiet"), {antipodal, "nearly antipodal", "at most 9720 nm"});
}

TEST(BadInputSilent, AnImportedRouteOverLandIsRefused)
{
    const std::string dir = passage::test::scratchDirectory("badinput_route_over_land");
    // Off San Francisco to Denver (39.7N 105.0W) and back out to sea.
    const std::string denver = writeText(dir + "/denver.csv", "lat_deg,lon_deg\n37.5,-124\n39.7,-105\n30,-130\n");
    expectRefused(run("evaluate " + denver + " --quiet"), {denver, "leg 0", "crosses land", "expected a route at sea"});
}

TEST(BadInputSilent, NegativeFiguresAndUnknownGeometryInCsvAreRefused)
{
    const std::string dir = passage::test::scratchDirectory("badinput_csv_figures");
    const std::string rpm = writeText(dir + "/rpm.csv", "lat_deg,lon_deg,rpm\n30,-160,-70\n30,-150,\n");
    expectRefused(run("evaluate " + rpm + " --quiet"), {rpm, "waypoint 0", "rpm -70", "0 or more"});
    const std::string fuel = writeText(dir + "/fuel.csv", "lat_deg,lon_deg,fuel_t\n30,-160,5\n30,-150,-1.5\n");
    expectRefused(run("evaluate " + fuel + " --quiet"), {fuel, "waypoint 1", "fuel_t -1.5"});
    const std::string geometry =
        writeText(dir + "/geometry.csv", "lat_deg,lon_deg,geometry_to_next\n30,-160,Sideways\n30,-150,\n");
    expectRefused(run("evaluate " + geometry + " --quiet"), {geometry, "line 2", "'Sideways'", "Orthodrome, Loxodrome"});
}

TEST(BadInputSilent, RtzSamplesMarkedAsErrorsAreRefused)
{
    const std::string errors = std::string(PASSAGE_TEST_DATA_DIR) + "/routefiles/rtz/samples/Errors/";
    const std::pair<const char*, const char*> samples[] = {
        {"Esoteric/EsotericRouteInfoError.rtz", "validityPeriodStart 2014-01-06T10:15:00Z is after"},
        {"Esoteric/EsotericScheduleError.rtz", "windSpeed -10"},
        {"MainlineErrors/NegativeRevisionError.rtz", "revision '-1'"},
        {"MainlineErrors/DuplicateWaypointIdError.rtz", "used twice"},
        {"MainlineErrors/GeometryTypeError.rtz", "'GreatCircle'"},
        {"MainlineErrors/NonsenseGeometryTypeError.rtz", "'Nonsense'"},
        {"MainlineErrors/MissingWaypointIdError.rtz", "id ''"},
        {"MainlineErrors/ScheduleError.rtz", "waypointId '1'"}};
    for (const auto& [file, why] : samples)
        expectRefused(run("evaluate " + errors + file + " --quiet"), {file, why});
}

TEST(BadInputSilent, FlagsTheStrategyDoesNotReadAreRefused)
{
    const std::string dir = passage::test::scratchDirectory("badinput_unread_flags");
    const std::string route = writeText(dir + "/r.csv", "lat_deg,lon_deg\n30,-160\n30,-150\n");
    expectRefused(run("evaluate " + route + " --rpm 70"), {"--rpm", "fixed-rpm only", "variable-rpm"});
    expectRefused(run("evaluate " + route + " --strategy fixed-rpm --rpm 70 --speed-kn 18"),
                  {"--speed-kn", "fixed-speed only"});
    expectRefused(run("sweep --from 2026-06-01T00:00:00Z --to 2026-06-02T00:00:00Z --step inf"),
                  {"--step 'inf'", "finite"});
    expectRefused(run("sweep --from 2026-06-01T00:00:00Z --to 2026-06-02T00:00:00Z --step 1e-300"),
                  {"departures", "at most"});
}

TEST(BadInputSilent, QuietBeforeTheVoyageFileIsAFlagNotItsValue)
{
    const std::string dir = passage::test::scratchDirectory("badinput_quiet_order");
    const CliRun preset = run("preset paper");
    ASSERT_EQ(preset.status, 0);
    const std::string voyage = writeText(dir + "/paper.json", preset.output);
    const CliRun r = run("plan --quiet " + voyage + " --strategy fixed-rpm --json " + dir + "/plan.json");
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream in(dir + "/plan.json");
    const nlohmann::json plan = nlohmann::json::parse(in);
    EXPECT_NEAR(plan["results"][0]["fuel_t"].get<double>(), 1014.8, 0.05);
}

TEST(BadInputSilent, LongValuesAreCutInMessages)
{
    const std::string value(100000, 'x');
    const CliRun r = run("plan --quiet --set grid.stages=" + value);
    expectRefused(r, {"grid.stages", "… (100002 characters)"});
    EXPECT_LT(r.output.size(), 1000u) << r.output.size();
}
