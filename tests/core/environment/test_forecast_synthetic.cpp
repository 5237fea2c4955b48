// Files the tests write themselves through GDAL with known fields: the
// value read back must be the analytic value.
#include "support/ForecastOptions.h"
#include "support/SyntheticForecast.h"

#include "environment/ForecastFile.h"
#include "environment/GriddedEnvironment.h"
#include "geo/Geodesy.h"
#include "plan/PlanJson.h"
#include "plan/Planner.h"
#include "sailing/LegModel.h"
#include "util/Error.h"
#include "support/InputErrorOf.h"
#include "voyage/Voyage.h"

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

using namespace passage::core;
using passage::test::inputErrorOf;
using passage::test::GribField;
using passage::test::NetcdfVariable;
using passage::test::SyntheticGrid;

namespace {

constexpr double kTol = 1e-5;
constexpr UtcSeconds kEpoch2026 = 1780272000; // 2026-06-01T00:00:00Z

/// Linear in the 0..360 longitude, in latitude and in time, so bilinear and
/// linear-in-time interpolation reproduce it exactly anywhere in the grid.
double analytic(double lon_deg, double lat_deg, double hours)
{
    const double lon360 = lon_deg < 0.0 ? lon_deg + 360.0 : lon_deg;
    return 0.5 + 0.01 * (lon360 - 170.0) + 0.02 * (lat_deg - 35.0) + 0.1 * hours;
}

} // namespace

TEST(SyntheticForecast, NetcdfAcross180InZeroTo360Longitudes)
{
    const std::string dir = passage::test::scratchDirectory("netcdf_across_180");
    const std::string path = dir + "/current.nc";
    // Cell centres 170E .. 190E (= 170W) every 5°, 50N .. 35N; steps 0, 3, 6 h.
    const SyntheticGrid grid{170.0, 5.0, 5, 50.0, -5.0, 4};
    const std::vector<double> hours = {0.0, 3.0, 6.0};
    writeNetcdf(path, grid, hours, "2026-06-01T00:00:00",
                {"uo", "eastward_sea_water_velocity", "m s-1",
                 [&](double lon, double lat, int step) { return analytic(lon, lat, hours[step]); }});

    const ForecastFile file = ForecastFile::open(path);
    const GriddedField u = file.read(*file.find("uo"), GriddedField::Kind::Scalar);
    ASSERT_EQ(u.validTimes().size(), 3u);
    EXPECT_EQ(u.validTimes()[0], kEpoch2026);
    EXPECT_EQ(u.validTimes()[2], kEpoch2026 + 6 * 3600);
    const double t = kEpoch2026 + 1.5 * 3600; // half-way between the first two steps
    EXPECT_NEAR(u.valueAt({45.0, 179.9}, t), analytic(179.9, 45.0, 1.5), kTol);
    EXPECT_NEAR(u.valueAt({45.0, -179.9}, t), analytic(-179.9, 45.0, 1.5), kTol);
    EXPECT_NEAR(u.valueAt({41.3, 183.7}, t), analytic(-176.3, 41.3, 1.5), kTol);
    EXPECT_NEAR(u.valueAt({37.2, -171.0}, kEpoch2026 + 4.5 * 3600), analytic(-171.0, 37.2, 4.5), kTol);
    // At the steps themselves.
    EXPECT_NEAR(u.valueAt({40.0, 180.0}, static_cast<double>(kEpoch2026 + 3 * 3600)), analytic(180.0, 40.0, 3.0), kTol);

    const GeoExtent e = u.extent();
    EXPECT_NEAR(e.west_deg, 167.5, 1e-9);
    EXPECT_NEAR(e.east_deg, 192.5, 1e-9);
    EXPECT_NEAR(e.south_deg, 32.5, 1e-9);
    EXPECT_NEAR(e.north_deg, 52.5, 1e-9);
    EXPECT_TRUE(u.covers({45.0, -170.0}));
    EXPECT_FALSE(u.covers({45.0, 160.0}));
    EXPECT_FALSE(u.covers({55.0, 180.0}));
    EXPECT_TRUE(std::isnan(u.valueAt({45.0, 160.0}, t)));
    EXPECT_TRUE(std::isnan(u.valueAt({45.0, 180.0}, static_cast<double>(kEpoch2026 + 7 * 3600))));
}

TEST(SyntheticForecast, NetcdfScaleOffsetAndFillValue)
{
    const std::string dir = passage::test::scratchDirectory("netcdf_packed");
    const std::string path = dir + "/waves.nc";
    const SyntheticGrid grid{-10.0, 1.0, 4, 50.0, -1.0, 3};
    // Int16 packed with scale 0.01, offset 1: Hs = 1 + 0.01 * k exactly; one
    // cell (column 1, row 1) is the _FillValue.
    writeNetcdf(path, grid, {0.0}, "2026-06-01T00:00:00",
                {"VHM0", "sea_surface_wave_significant_height", "m",
                 [&](double lon, double lat, int) {
                     if (lon == -9.0 && lat == 49.0)
                         return std::numeric_limits<double>::quiet_NaN();
                     return 1.0 + 0.01 * ((lon + 10.0) * 10.0 + (50.0 - lat));
                 },
                 0.01, 1.0});
    const ForecastFile file = ForecastFile::open(path);
    const GriddedField hs = file.read(*file.find("VHM0"), GriddedField::Kind::Scalar);
    EXPECT_NEAR(hs.valueAt({50.0, -10.0}, 0.0), 1.00, kTol);
    EXPECT_NEAR(hs.valueAt({48.0, -7.0}, 0.0), 1.32, kTol);
    EXPECT_NEAR(hs.valueAt({50.0, -8.0}, 0.0), 1.20, kTol);
    EXPECT_TRUE(std::isnan(hs.valueAt({49.0, -9.0}, 0.0)));
    // Near the missing cell: the present corners carry 3/4 of the weight
    // at the mid-point of the four cells around it → their weighted mean.
    // Corners (-10,50)=1.00, (-9,50)=1.10, (-10,49)=1.01; weights 1/4 each.
    EXPECT_NEAR(hs.valueAt({49.5, -9.5}, 0.0), (1.00 + 1.10 + 1.01) / 3.0, kTol);
    // Closer to the missing cell than to the others: missing.
    EXPECT_TRUE(std::isnan(hs.valueAt({49.2, -9.2}, 0.0)));
    // One step: holds at all times.
    EXPECT_NEAR(hs.valueAt({48.0, -7.0}, 1e9), 1.32, kTol);
}

TEST(SyntheticForecast, Grib2WindWrittenByGdal)
{
    const std::string dir = passage::test::scratchDirectory("grib2_wind");
    const std::string path = dir + "/wind.grib2";
    // Global 10° grid in 0..350 longitudes. Step +6 h: a 10 m/s westerly
    // (u = 10, v = 0); step +12 h: a 20 m/s northerly (u = 0, v = -20).
    const SyntheticGrid grid{0.0, 10.0, 36, 90.0, -10.0, 19};
    const std::vector<GribField> fields = {
        {2, 2, 6, 103, 10}, {2, 3, 6, 103, 10}, {2, 2, 12, 103, 10}, {2, 3, 12, 103, 10}};
    writeGrib2(path, grid, 0, "2026-06-01T00:00:00Z", fields, [](double, double, int band) {
        const double values[4] = {10.0, 0.0, 0.0, -20.0};
        return values[band];
    });

    GriddedEnvironmentOptions o;
    o.files = {path};
    o.departureTime_utc = kEpoch2026 + 6 * 3600;
    const GriddedEnvironment env(o);
    EXPECT_TRUE(env.timeDependent());
    const auto sources = env.sources();
    ASSERT_EQ(sources.size(), 1u);
    EXPECT_EQ(sources[0].referenceTime, "2026-06-01T00:00:00Z");
    EXPECT_EQ(sources[0].firstValidTime, "2026-06-01T06:00:00Z");
    EXPECT_EQ(sources[0].lastValidTime, "2026-06-01T12:00:00Z");

    // At departure: from the west, 270°, 10 m/s → band 5 (8.0..10.8).
    for (const LatLon p : {LatLon{40.0, -150.0}, LatLon{0.0, 355.0}, LatLon{-30.0, 179.9}, LatLon{10.0, -179.9}}) {
        const Conditions c = env.at(p, 0.0);
        EXPECT_NEAR(c.weatherFrom_deg, 270.0, 1e-9);
        EXPECT_EQ(c.beaufort, 5.0);
    }
    EXPECT_NEAR(env.beaufortAt({40.0, -150.0}, 0.0).continuous, std::pow(10.0 / 0.836, 2.0 / 3.0), 1e-9);
    // Six hours later: from the north, 20 m/s → band 8 (17.2..20.8).
    const Conditions later = env.at({40.0, -150.0}, 6 * 3600.0);
    EXPECT_NEAR(later.weatherFrom_deg, 0.0, 1e-9);
    EXPECT_EQ(later.beaufort, 8.0);
    // Half-way: u = 5, v = -10 → from atan2(-5, 10) = 333.435°, 11.18 m/s → band 6.
    const Conditions mid = env.at({40.0, -150.0}, 3 * 3600.0);
    EXPECT_NEAR(mid.weatherFrom_deg, 360.0 + std::atan2(-5.0, 10.0) * 180.0 / 3.14159265358979323846, 1e-6);
    EXPECT_EQ(mid.beaufort, 6.0);

    // The voyage asks for more than the file holds.
    const std::string message = inputErrorOf([&] { env.requireCoverage({{35.0, 140.0}, {37.7, -122.7}}, 0.0, 86400.0); });
    EXPECT_NE(message.find("valid times 2026-06-01T06:00:00Z .. 2026-06-01T12:00:00Z"), std::string::npos) << message;
    EXPECT_NE(message.find("needs 2026-06-01T06:00:00Z .. 2026-06-02T06:00:00Z"), std::string::npos) << message;
    EXPECT_NO_THROW(env.requireCoverage({{35.0, 140.0}, {37.7, -122.7}}, 0.0, 6 * 3600.0));
}

TEST(SyntheticForecast, Grib2Across180ReadAt179_9EastAndWest)
{
    const std::string dir = passage::test::scratchDirectory("grib2_across_180");
    const std::string path = dir + "/current.grib2";
    // GRIB2 ocean currents (discipline 10, category 1: UOGRD 2, VOGRD 3) on
    // 170E..190E: GRIB stores 0..360, GDAL keeps the origin at 167.5.
    const SyntheticGrid grid{170.0, 5.0, 5, 50.0, -5.0, 4};
    writeGrib2(path, grid, 10, "2026-06-01T00:00:00Z", {{1, 2, 0, 1, 0}, {1, 3, 0, 1, 0}},
               [](double lon, double lat, int band) { return band == 0 ? analytic(lon, lat, 0.0) : -0.25; });
    GriddedEnvironmentOptions o;
    o.files = {path};
    o.outsideForecast = OutsideForecast::Hold; // one step: a steady current
    const GriddedEnvironment env(o);
    ASSERT_NE(env.field(ForecastRole::CurrentU), nullptr);
    EXPECT_NEAR(env.at({45.0, 179.9}, 0.0).currentEast_mps, analytic(179.9, 45.0, 0.0), kTol);
    EXPECT_NEAR(env.at({45.0, -179.9}, 0.0).currentEast_mps, analytic(-179.9, 45.0, 0.0), kTol);
    EXPECT_NEAR(env.at({45.0, -179.9}, 0.0).currentNorth_mps, -0.25, kTol);
    // No wind or waves in the file: calm, and the notes say so.
    EXPECT_EQ(env.at({45.0, 179.9}, 0.0).beaufort, 0.0);
    EXPECT_EQ(env.beaufortSource(), BeaufortSource::None);

    // Coverage: a corridor from 175E to 175W is inside; one reaching 160E is not.
    EXPECT_TRUE(env.covers({40.0, -172.0}));
    EXPECT_NO_THROW(env.requireCoverage({{40.0, 175.0}, {42.0, 180.0}, {44.0, -175.0}}, 0.0, 1e6));
    const std::string message = inputErrorOf([&] { env.requireCoverage({{40.0, 160.0}, {44.0, -175.0}}, 0.0, 0.0); });
    EXPECT_NE(message.find("holds lon 167.50..192.50, lat 32.50..52.50"), std::string::npos) << message;
    EXPECT_NE(message.find("needs lon 160.00..185.00"), std::string::npos) << message;
    EXPECT_NE(message.find("40.00N 160.00E"), std::string::npos) << message;
}

TEST(SyntheticForecast, FromJsonWithExplicitVariableNames)
{
    const std::string dir = passage::test::scratchDirectory("json_names");
    const SyntheticGrid grid{-20.0, 2.0, 11, 60.0, -2.0, 11};
    // A wind file whose variables have names and no standard names that
    // nothing recognises.
    writeNetcdf(dir + "/wind_u.nc", grid, {0.0, 24.0}, "2026-06-01T00:00:00",
                {"myu", "", "m/s", [](double, double, int step) { return step == 0 ? -8.0 : -12.0; }});
    writeNetcdf(dir + "/wind_v.nc", grid, {0.0, 24.0}, "2026-06-01T00:00:00",
                {"myv", "", "m/s", [](double, double, int) { return 0.0; }});

    const nlohmann::json unnamed = {{"source", "files"}, {"files", {"wind_u.nc", "wind_v.nc"}}};
    const std::string message = inputErrorOf([&] {
        GriddedEnvironment env(passage::test::forecastOptions(unnamed, dir, "2026-06-01T00:00:00Z"));
    });
    EXPECT_NE(message.find("wind_u.nc: no wind, wave or current variable recognised"), std::string::npos) << message;
    EXPECT_NE(message.find("myu"), std::string::npos) << message;

    const nlohmann::json named = {{"source", "files"},
                                  {"files", {"wind_u.nc", "wind_v.nc"}},
                                  {"variables", {{"wind_u", "myu"}, {"wind_v", "myv"}}},
                                  {"bn_from", "wind"},
                                  {"beaufort_scale", "continuous"}};
    const GriddedEnvironment env(passage::test::forecastOptions(named, dir, "2026-06-01T12:00:00Z"));
    EXPECT_EQ(env.departureTime_utc(), kEpoch2026 + 12 * 3600);
    // Twelve hours after the first step: u = -10, an easterly.
    const Conditions c = env.at({50.0, -10.0}, 0.0);
    EXPECT_NEAR(c.weatherFrom_deg, 90.0, 1e-9);
    EXPECT_NEAR(c.beaufort, std::pow(10.0 / 0.836, 2.0 / 3.0), 1e-6);
    EXPECT_EQ(env.sources().size(), 2u);

    const nlohmann::json badKey = {{"files", {"wind_u.nc"}}, {"variables", {{"wind_speed", "x"}}}};
    EXPECT_NE(inputErrorOf([&] { passage::test::forecastOptions(badKey, dir); }).find("environment.variables.wind_speed"),
              std::string::npos);
    const nlohmann::json badBn = {{"files", {"wind_u.nc"}}, {"bn_from", "swell"}};
    EXPECT_NE(inputErrorOf([&] { passage::test::forecastOptions(badBn, dir); }).find("environment.bn_from"),
              std::string::npos);
    const nlohmann::json noFiles = {{"source", "files"}};
    EXPECT_NE(inputErrorOf([&] { passage::test::forecastOptions(noFiles, dir); }).find("environment.files"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { passage::test::forecastOptions(named, dir, "June 1st"); }).find("departure_time"),
              std::string::npos);
}

TEST(SyntheticForecast, BnFromWavesWithoutWavesIsCalmAndSaysSo)
{
    const std::string dir = passage::test::scratchDirectory("bn_from_waves_missing");
    const SyntheticGrid grid{0.0, 1.0, 3, 1.0, -1.0, 3};
    writeNetcdf(dir + "/u.nc", grid, {0.0}, "2026-06-01T00:00:00",
                {"u10", "", "m s-1", [](double, double, int) { return 5.0; }});
    writeNetcdf(dir + "/v.nc", grid, {0.0}, "2026-06-01T00:00:00",
                {"v10", "", "m s-1", [](double, double, int) { return 5.0; }});
    GriddedEnvironmentOptions o;
    o.files = {dir + "/u.nc", dir + "/v.nc"};
    // u10 and v10 in different files: each is recognised, and the pair is
    // made across the files.
    const GriddedEnvironment byWind(o);
    EXPECT_EQ(byWind.beaufortSource(), BeaufortSource::Wind);
    EXPECT_NEAR(byWind.at({0.0, 1.0}, 0.0).weatherFrom_deg, 225.0, 1e-9); // u = v = +5: from the south-west
    EXPECT_EQ(byWind.at({0.0, 1.0}, 0.0).beaufort, 4.0);                  // 7.07 m/s: 5.5..8.0
    EXPECT_EQ(byWind.sources().size(), 2u);

    o.bnFrom = BeaufortSource::Waves;
    const GriddedEnvironment env(o);
    EXPECT_EQ(env.beaufortSource(), BeaufortSource::None);
    EXPECT_EQ(env.at({0.0, 1.0}, 0.0).beaufort, 0.0);
    const auto notes = env.notes();
    EXPECT_TRUE(std::any_of(notes.begin(), notes.end(),
                            [](const std::string& n) { return n.find("bn_from is \"waves\"") != std::string::npos; }));
}

TEST(SyntheticForecast, Grib2WavePeriodIsBilinearBetweenNodes)
{
    const std::string dir = passage::test::scratchDirectory("grib2_wave_period");
    const std::string path = dir + "/waves.grib2";
    // GRIB2 waves (discipline 10, category 0): HTSGW (3) and PERPW (11) at
    // the surface, cell centres 160W..156W, 30N..27N every 0.5°. The period
    // is quadratic in longitude, so a bilinear value differs from the
    // function between the nodes and the check below can tell them apart.
    const SyntheticGrid grid{-160.0, 0.5, 9, 30.0, -0.5, 7};
    auto period = [](double lon, double lat) { return 6.0 + 0.8 * (lon + 160.0) * (lon + 160.0) + 0.3 * (30.0 - lat); };
    writeGrib2(path, grid, 10, "2026-06-01T00:00:00Z", {{0, 3, 0, 1, 0}, {0, 11, 0, 1, 0}},
               [&](double lon, double lat, int band) { return band == 0 ? 1.5 : period(lon, lat); });
    GriddedEnvironmentOptions o;
    o.files = {path};
    const GriddedEnvironment env(o);
    ASSERT_NE(env.field(ForecastRole::WavePeriod), nullptr);
    EXPECT_EQ(env.field(ForecastRole::WavePeriod)->name(), path + ":PERPW@0-SFC");
    // GRIB's "s" is a known unit: no note about it.
    for (const auto& n : env.notes())
        EXPECT_EQ(n.find("not recognised"), std::string::npos) << n;

    // At a node: the node's value.
    EXPECT_NEAR(env.at({29.0, -159.0}, 0.0).wavePeriod_s, period(-159.0, 29.0), kTol);
    // 29.3N 158.8W lies in the cell 159.0W..158.5W, 29.5N..29.0N at
    // fractions 0.4 east and 0.4 south of its north-west corner.
    const double fx = 0.4, fy = 0.4;
    const double bilinear = (1 - fx) * (1 - fy) * period(-159.0, 29.5) + fx * (1 - fy) * period(-158.5, 29.5) +
                            (1 - fx) * fy * period(-159.0, 29.0) + fx * fy * period(-158.5, 29.0);
    const double between = env.at({29.3, -158.8}, 0.0).wavePeriod_s;
    EXPECT_NEAR(between, bilinear, kTol);
    // 0.8 (0.6·1² + 0.4·1.5² − 1.2²) = 0.048 s: the interpolation, not the function.
    EXPECT_GT(std::fabs(between - period(-158.8, 29.3)), 0.04);
    EXPECT_NEAR(env.at({29.3, -158.8}, 0.0).waveHeight_m, 1.5, kTol);
}

TEST(SyntheticForecast, NetcdfCfMeanPeriodByStandardNameWithMissingValues)
{
    const std::string dir = passage::test::scratchDirectory("netcdf_wave_period");
    const SyntheticGrid grid{-10.0, 1.0, 4, 50.0, -1.0, 3};
    // A name nothing recognises, the CF standard name that says what it is;
    // packed as Int16 (0.01 s) with one cell missing (column 1, row 1).
    writeNetcdf(dir + "/period.nc", grid, {0.0}, "2026-06-01T00:00:00",
                {"tm", "sea_surface_wave_mean_period", "s",
                 [](double lon, double lat, int) {
                     if (lon == -9.0 && lat == 49.0)
                         return std::numeric_limits<double>::quiet_NaN();
                     return 7.0 + 0.5 * (lon + 10.0) + 0.25 * (50.0 - lat);
                 },
                 0.01, 0.0});
    writeNetcdf(dir + "/hs.nc", grid, {0.0}, "2026-06-01T00:00:00",
                {"VHM0", "sea_surface_wave_significant_height", "m", [](double, double, int) { return 2.0; }});

    GriddedEnvironmentOptions o;
    o.files = {dir + "/hs.nc", dir + "/period.nc"};
    const GriddedEnvironment env(o);
    ASSERT_NE(env.field(ForecastRole::WavePeriod), nullptr);
    EXPECT_EQ(env.field(ForecastRole::WavePeriod)->name(), dir + "/period.nc:tm");
    EXPECT_NEAR(env.at({48.0, -7.0}, 0.0).wavePeriod_s, 7.0 + 1.5 + 0.5, kTol);
    // Linear in both axes: between nodes bilinear gives the function itself.
    EXPECT_NEAR(env.at({48.4, -7.7}, 0.0).wavePeriod_s, 7.0 + 0.5 * 2.3 + 0.25 * 1.6, kTol);
    // Missing stays missing, and a mean of the present corners where they
    // carry at least half the weight: (-10,50) 7.00, (-9,50) 7.50, (-10,49) 7.25.
    EXPECT_TRUE(std::isnan(env.at({49.0, -9.0}, 0.0).wavePeriod_s));
    EXPECT_NEAR(env.at({49.5, -9.5}, 0.0).wavePeriod_s, (7.00 + 7.50 + 7.25) / 3.0, kTol);
    EXPECT_NEAR(env.at({49.0, -9.0}, 0.0).waveHeight_m, 2.0, kTol);

    // The wave-height file alone has no period: NaN, not 0.
    o.files = {dir + "/hs.nc"};
    const GriddedEnvironment noPeriod(o);
    EXPECT_EQ(noPeriod.field(ForecastRole::WavePeriod), nullptr);
    EXPECT_TRUE(std::isnan(noPeriod.at({48.0, -7.0}, 0.0).wavePeriod_s));
    EXPECT_NEAR(noPeriod.at({48.0, -7.0}, 0.0).waveHeight_m, 2.0, kTol);
}

namespace {

/// 28.5N 159.5W eastwards to `arrivalLat` 156.5W in three great-circle legs
/// at fixed rpm, over one one-step forecast file held as a steady sea, land off.
nlohmann::json threeLegVoyage(const std::string& file, double arrivalLat)
{
    return {{"departure", {{"name", "A"}, {"lat", 28.5}, {"lon", -159.5}}},
            {"arrival", {{"name", "B"}, {"lat", arrivalLat}, {"lon", -156.5}}},
            {"time_limit_h", 24.0},
            {"strategies", {"fixed-rpm"}},
            {"land", "none"},
            {"grid", {{"stages", 3}, {"lateral_nodes", 0}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 0}}},
            {"environment", {{"source", "files"}, {"files", {file}}, {"outside_forecast", "hold"}}},
            // Three legs of known midpoints: this grid's, not a refined one's.
            {"refinement", {{"max_rounds", 0}}}};
}

} // namespace

TEST(SyntheticForecast, WavePeriodIsReportedWithEveryLegInJsonAndCsv)
{
    const std::string dir = passage::test::scratchDirectory("wave_period_legs");
    const std::string path = dir + "/waves.grib2";
    const SyntheticGrid grid{-160.0, 0.5, 9, 30.0, -0.5, 7};
    // Linear, so the value at a leg's midpoint is the function there.
    auto period = [](double lon, double lat) { return 8.0 + 0.5 * (lon + 160.0) + 0.2 * (30.0 - lat); };
    writeGrib2(path, grid, 10, "2026-06-01T00:00:00Z", {{0, 3, 0, 1, 0}, {0, 11, 0, 1, 0}},
               [&](double lon, double lat, int band) { return band == 0 ? 1.5 : period(lon, lat); });
    nlohmann::json j = threeLegVoyage(path, 28.0);
    const Plan plan = Planner(voyageFromJson(j, "wave period")).run();
    const StrategyResult* r = plan.find("fixed-rpm");
    ASSERT_NE(r, nullptr);
    ASSERT_TRUE(r->feasible) << r->infeasibleReason;
    ASSERT_EQ(r->legs.size(), 3u);
    const nlohmann::json legs = resultToJson(*r).at("legs");
    std::istringstream rows(legsCsv(*r));
    std::string row;
    std::getline(rows, row);
    EXPECT_EQ(row.substr(row.rfind(',') + 1), "wave_period_s") << row;
    for (size_t i = 0; i < r->legs.size(); ++i) {
        const Leg& leg = r->legs[i];
        const LatLon mid = geodesicInterpolate(leg.from, leg.to, 0.5);
        EXPECT_NEAR(leg.wavePeriod_s, period(mid.lon_deg, mid.lat_deg), 1e-4) << "leg " << i;
        EXPECT_DOUBLE_EQ(legs.at(i).at("wave_period_s").get<double>(), leg.wavePeriod_s);
        ASSERT_TRUE(std::getline(rows, row));
        EXPECT_NEAR(std::stod(row.substr(row.rfind(',') + 1)), leg.wavePeriod_s, 1e-6) << row;
    }

    // No period in the sea: null in the JSON, an empty last cell in the CSV.
    j["environment"] = {{"source", "calm"}};
    const Plan calm = Planner(voyageFromJson(j, "calm")).run();
    const StrategyResult* c = calm.find("fixed-rpm");
    ASSERT_NE(c, nullptr);
    ASSERT_TRUE(c->feasible) << c->infeasibleReason;
    for (const Leg& leg : c->legs)
        EXPECT_TRUE(std::isnan(leg.wavePeriod_s));
    EXPECT_TRUE(resultToJson(*c).at("legs").at(0).at("wave_period_s").is_null());
    std::istringstream calmRows(legsCsv(*c));
    std::getline(calmRows, row);
    ASSERT_TRUE(std::getline(calmRows, row));
    EXPECT_EQ(row.back(), ',') << row;
}

TEST(SyntheticForecast, HighestWaveHeightOfEachLegIsReportedInJsonAndCsv)
{
    const std::string dir = passage::test::scratchDirectory("wave_height_legs");
    const std::string path = dir + "/waves.grib2";
    const SyntheticGrid grid{-160.0, 0.5, 9, 30.0, -0.5, 7};
    // Rising eastwards, so on an eastbound leg sampled three times (at 1/6,
    // 1/2 and 5/6 of it) the highest is met at 5/6 of the leg.
    auto hs = [](double lon, double) { return 1.0 + 0.4 * (lon + 160.0); };
    writeGrib2(path, grid, 10, "2026-06-01T00:00:00Z", {{0, 3, 0, 1, 0}},
               [&](double lon, double lat, int) { return hs(lon, lat); });
    nlohmann::json j = threeLegVoyage(path, 28.5);
    j["environment"]["samples_per_leg"] = 3;
    j["environment"]["sample_spacing_nm"] = 10000; // three pieces a leg, whatever its length
    const Plan plan = Planner(voyageFromJson(j, "wave height")).run();
    const StrategyResult* r = plan.find("fixed-rpm");
    ASSERT_NE(r, nullptr);
    ASSERT_TRUE(r->feasible) << r->infeasibleReason;
    ASSERT_EQ(r->legs.size(), 3u);
    const nlohmann::json legs = resultToJson(*r).at("legs");
    std::istringstream rows(legsCsv(*r));
    std::string row;
    std::getline(rows, row);
    EXPECT_NE(row.find(",wave_height_m,wave_period_s"), std::string::npos) << row;
    for (size_t i = 0; i < r->legs.size(); ++i) {
        const Leg& leg = r->legs[i];
        const LatLon last = geodesicInterpolate(leg.from, leg.to, 5.0 / 6.0);
        const LatLon mid = geodesicInterpolate(leg.from, leg.to, 0.5);
        EXPECT_NEAR(leg.waveHeight_m, hs(last.lon_deg, last.lat_deg), 1e-4) << "leg " << i;
        EXPECT_GT(leg.waveHeight_m, hs(mid.lon_deg, mid.lat_deg) + 0.1) << "the highest, not the middle";
        EXPECT_DOUBLE_EQ(legs.at(i).at("wave_height_m").get<double>(), leg.waveHeight_m);
        ASSERT_TRUE(std::getline(rows, row));
        // wave_height_m is the next-to-last cell; no period in the file, so the last is empty.
        EXPECT_EQ(row.back(), ',') << row;
        const std::string head = row.substr(0, row.size() - 1);
        EXPECT_NEAR(std::stod(head.substr(head.rfind(',') + 1)), leg.waveHeight_m, 1e-6) << row;
    }

    // No wave data: null, not 0.
    j["environment"] = {{"source", "calm"}};
    const Plan calm = Planner(voyageFromJson(j, "calm")).run();
    ASSERT_TRUE(calm.find("fixed-rpm")->feasible);
    EXPECT_TRUE(resultToJson(*calm.find("fixed-rpm")).at("legs").at(0).at("wave_height_m").is_null());
}

namespace {

/// A wind that turns and strengthens over a day, with a dry cell (NaN) in
/// the middle of the grid, and an eddying current, every 3 h: nothing
/// bilinear reproduces exactly, so equal results mean the same arithmetic.
std::shared_ptr<const GriddedEnvironment> turningWind(const std::string& dir, OutsideForecast outside)
{
    const SyntheticGrid grid{170.0, 0.5, 21, 40.0, -0.5, 11};
    const std::vector<double> hours{0.0, 3.0, 6.0, 9.0, 12.0, 15.0, 18.0, 21.0, 24.0};
    const auto dry = [](double lon, double lat) { return lon == 175.0 && lat == 37.5; };
    const auto nanOr = [&](double lon, double lat, double v) {
        return dry(lon, lat) ? std::numeric_limits<double>::quiet_NaN() : v;
    };
    writeNetcdf(dir + "/u10.nc", grid, hours, "2026-06-01T00:00:00",
                {"u10", "eastward_wind", "m s-1", [&](double lon, double lat, int s) {
                     return nanOr(lon, lat, 4.0 + 9.0 * std::sin(0.3 * lon + 0.7 * s) * std::cos(0.2 * lat));
                 }});
    writeNetcdf(dir + "/v10.nc", grid, hours, "2026-06-01T00:00:00",
                {"v10", "northward_wind", "m s-1", [&](double lon, double lat, int s) {
                     return nanOr(lon, lat, 6.0 * std::cos(0.25 * lon - 0.5 * s + 0.1 * lat));
                 }});
    writeNetcdf(dir + "/uo.nc", grid, hours, "2026-06-01T00:00:00",
                {"uo", "eastward_sea_water_velocity", "m s-1",
                 [&](double lon, double lat, int s) { return nanOr(lon, lat, 0.4 * std::sin(lat + 0.2 * s)); }});
    writeNetcdf(dir + "/vo.nc", grid, hours, "2026-06-01T00:00:00",
                {"vo", "northward_sea_water_velocity", "m s-1",
                 [&](double lon, double lat, int) { return nanOr(lon, lat, -0.3 * std::cos(lon)); }});
    GriddedEnvironmentOptions o;
    o.files = {dir + "/u10.nc", dir + "/v10.nc", dir + "/uo.nc", dir + "/vo.nc"};
    o.outsideForecast = outside;
    o.departureTime_utc = kEpoch2026;
    return std::make_shared<const GriddedEnvironment>(o);
}

void expectSameBits(const Conditions& a, const Conditions& b, const std::string& where)
{
    // NaN == NaN here: the same bits, missing or not.
    const auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
    EXPECT_TRUE(same(a.beaufort, b.beaufort)) << where << ": BN " << a.beaufort << " vs " << b.beaufort;
    EXPECT_TRUE(same(a.weatherFrom_deg, b.weatherFrom_deg)) << where;
    EXPECT_TRUE(same(a.waveHeight_m, b.waveHeight_m)) << where;
    EXPECT_TRUE(same(a.currentEast_mps, b.currentEast_mps)) << where;
    EXPECT_TRUE(same(a.currentNorth_mps, b.currentNorth_mps)) << where;
}

} // namespace

// The rpm levels of a leg read each of its pieces through atTimes(), the
// place found once: it must give what at() gives, bit for bit, everywhere
// (by a dry cell, at a grid edge, across 180°, outside the forecast held).
TEST(SyntheticForecast, OnePlaceAtManyTimesReadsWhatEachTimeAloneReads)
{
    const std::string dir = passage::test::scratchDirectory("forecast_at_times");
    for (OutsideForecast outside : {OutsideForecast::Error, OutsideForecast::Hold}) {
        const auto envPtr = turningWind(dir, outside);
        const GriddedEnvironment& env = *envPtr;
        ASSERT_TRUE(env.timeDependent());
        const std::vector<double> times{0.0, 1.0, 5399.0, 10800.0, 33333.3, 86399.9, 86400.0, 90000.0, -60.0};
        for (const LatLon& p : std::vector<LatLon>{{37.6, 174.9}, {37.5, 175.0}, {39.99, -179.9}, {35.25, 170.1},
                                                   {38.13, 172.71}, {40.2, 179.0}}) {
            std::vector<Conditions> batch(times.size());
            env.atTimes(p, times.data(), static_cast<int>(times.size()), batch.data());
            for (size_t i = 0; i < times.size(); ++i)
                expectSameBits(batch[i], env.at(p, times[i]),
                               "at " + std::to_string(p.lat_deg) + ", " + std::to_string(p.lon_deg) + " and " +
                                   std::to_string(times[i]) + " s");
        }
    }
}

// The levels of variable-rpm are costed together (LegModel::atRpsLevels) and
// the route's legs one by one (atRps): the same bits, including a level too
// slow to stem the sea and a leg through the dry cell.
TEST(SyntheticForecast, RpmLevelsTogetherCostWhatEachLevelAloneCosts)
{
    const std::string dir = passage::test::scratchDirectory("forecast_rpm_levels");
    const auto env = turningWind(dir, OutsideForecast::Hold);
    nlohmann::json doc = voyagePresetJson("paper");
    doc["speed_loss"]["weather_direction"] = "data";
    const LegModel legs(voyageFromJson(doc, "test").legModelSettings(), env);
    const std::vector<double> rps{20.0 / 60.0, 55.0 / 60.0, 72.5 / 60.0, 90.0 / 60.0, 64.0 / 60.0};
    int feasible = 0, infeasible = 0;
    // North of the dry cell, through it, and south of it westwards.
    for (const auto& [from, to] : std::vector<std::pair<LatLon, LatLon>>{{{39.5, 171.0}, {38.5, 179.5}},
                                                                        {{37.5, 173.0}, {37.5, 177.0}},
                                                                        {{35.5, 179.0}, {36.5, 171.5}}}) {
        const LegGeometry leg = makeLegGeometry(from, to, SeaSampling{SeaReading::Distance, 5.0, 1});
        ASSERT_GT(leg.samples.size(), 20u);
        for (double departure_s : {0.0, 4000.0, 50000.0}) {
            std::vector<LegOutcome> together(rps.size());
            legs.atRpsLevels(leg, rps.data(), static_cast<int>(rps.size()), departure_s, together.data());
            for (size_t i = 0; i < rps.size(); ++i) {
                const LegOutcome alone = legs.atRps(leg, rps[i], departure_s);
                ASSERT_EQ(together[i].feasible, alone.feasible) << rps[i] * 60.0 << " rpm";
                ++(alone.feasible ? feasible : infeasible);
                EXPECT_EQ(together[i].fuel_kg, alone.fuel_kg) << rps[i] * 60.0 << " rpm";
                EXPECT_EQ(together[i].time_s, alone.time_s) << rps[i] * 60.0 << " rpm";
                EXPECT_EQ(together[i].beaufort, alone.beaufort) << rps[i] * 60.0 << " rpm";
            }
        }
    }
    // Both kinds met: levels that sail the legs and levels that cannot.
    EXPECT_GE(feasible, 20);
    EXPECT_GE(infeasible, 3);
}
