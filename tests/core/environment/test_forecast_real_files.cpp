// Real forecast files from shared/data (copies in tests/data/forecast). The
// expected numbers come from GDAL's own gdallocationinfo on the same files,
// quoted above each check; values are stored as float, hence the tolerances.
#include "environment/ForecastFile.h"
#include "environment/GriddedEnvironment.h"
#include "util/Error.h"
#include "support/ForecastOptions.h"
#include "support/InputErrorOf.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

using namespace passage::core;
using passage::test::inputErrorOf;

namespace {

const std::string kDir = PASSAGE_TEST_DATA_DIR "/forecast/";
const std::string kGfs = kDir + "gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";
const std::string kEcmwf = kDir + "wind_20x20.grib";
const std::string kMetNo = kDir + "mywavewam4_weatherapi_n-northsea.grb";
const std::string kBaltic = kDir + "reduced_testdata_weather.nc";
const std::string kGfsWave = kDir + "gfswave.t18z.atlocn.0p16.f001.grib2";
const std::string kCcsds = kDir + "meteofrance.mfwam.arome-SWELL.grib2";

constexpr double kTol = 1e-5;

GriddedField readVariable(const std::string& path, const std::string& name,
                          GriddedField::Kind kind = GriddedField::Kind::Scalar)
{
    const ForecastFile file = ForecastFile::open(path);
    const ForecastVariable* v = file.find(name);
    if (!v)
        throw std::runtime_error(name + " not in " + path + ": " + file.variableList());
    return file.read(*v, kind);
}

GriddedEnvironmentOptions optionsFor(std::vector<std::string> files)
{
    GriddedEnvironmentOptions o;
    o.files = std::move(files);
    return o;
}

bool hasNoteContaining(const Environment& env, const std::string& text)
{
    const auto notes = env.notes();
    return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

} // namespace

TEST(RealForecast, GfsTenMetreWindPackedInOneMessage)
{
    const ForecastFile file = ForecastFile::open(kGfs);
    // U and V share one GRIB2 message; both must appear.
    ASSERT_NE(file.find("UGRD@10-HTGL"), nullptr);
    ASSERT_NE(file.find("VGRD@10-HTGL"), nullptr);
    const GriddedField u = file.read(*file.find("UGRD@10-HTGL"), GriddedField::Kind::Scalar);
    const GriddedField v = file.read(*file.find("VGRD@10-HTGL"), GriddedField::Kind::Scalar);
    const double t = 1295092800; // GRIB_VALID_TIME, 2011-01-15T12:00:00Z
    // gdallocationinfo -valonly -wgs84 gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2 -150 40 → 4.3600001335144 / 14.0099992752075
    EXPECT_NEAR(u.valueAt({40.0, -150.0}, t), 4.3600001335144, kTol);
    EXPECT_NEAR(v.valueAt({40.0, -150.0}, t), 14.0099992752075, kTol);
    // GRIB_ADJUST_LONGITUDE_RANGE=NO gdallocationinfo -valonly -wgs84 ... 210 40 → the same values: 210E = 150W.
    EXPECT_NEAR(u.valueAt({40.0, 210.0}, t), 4.3600001335144, kTol);
    // gdallocationinfo -valonly -wgs84 ... 140 35 → 11.3699998855591 / 0.979999959468842
    EXPECT_NEAR(u.valueAt({35.0, 140.0}, t), 11.3699998855591, kTol);
    EXPECT_NEAR(v.valueAt({35.0, 140.0}, t), 0.979999959468842, kTol);
    // gdallocationinfo -valonly -wgs84 ... -180 50 → -4.48999977111816 / 4.83999967575073;
    // +180 is the same column (gdallocationinfo itself answers nothing there).
    EXPECT_NEAR(u.valueAt({50.0, -180.0}, t), -4.48999977111816, kTol);
    EXPECT_NEAR(u.valueAt({50.0, 180.0}, t), -4.48999977111816, kTol);
    EXPECT_NEAR(v.valueAt({50.0, 180.0}, t), 4.83999967575073, kTol);
    // gdallocationinfo -valonly -wgs84 ... -2.5 60 → -7.6399998664856; 357.5E is the same place.
    EXPECT_NEAR(u.valueAt({60.0, 357.5}, t), -7.6399998664856, kTol);
    // gdallocationinfo -valonly -wgs84 ... 0 60 → -6.78999996185303; 358.75E lies half-way.
    EXPECT_NEAR(u.valueAt({60.0, 358.75}, t), (-7.6399998664856 + -6.78999996185303) / 2.0, kTol);
    // The grid's seam (GDAL puts it at 180°): half-way between 177.5E and 180°.
    // gdallocationinfo -valonly -wgs84 ... 177.5 60 → -14.4499998092651; ... -180 60 → -13.789999961853
    EXPECT_NEAR(u.valueAt({60.0, 178.75}, t), (-14.4499998092651 + -13.789999961853) / 2.0, kTol);
    EXPECT_NEAR(u.valueAt({60.0, -181.25}, t), (-14.4499998092651 + -13.789999961853) / 2.0, kTol);
    EXPECT_TRUE(u.extent().global);
    EXPECT_FALSE(u.timeDependent()); // one step: holds at all times
    EXPECT_NEAR(u.valueAt({40.0, -150.0}, 0.0), 4.3600001335144, kTol);
}

TEST(RealForecast, GfsEnvironmentDirectionBeaufortProvenance)
{
    GriddedEnvironmentOptions o = optionsFor({kGfs});
    o.departureTime_utc = 1295092800;
    const GriddedEnvironment env(o);
    const Conditions c = env.at({40.0, -150.0}, 0.0);
    // u 4.36, v 14.01 (above): wind blowing towards NNE, coming from
    // atan2(-u, -v) = 197.286°; speed 14.673 m/s → WMO band 7 (13.9..17.2),
    // continuous (14.673/0.836)^(2/3) = 6.7536.
    EXPECT_NEAR(c.weatherFrom_deg, 197.28647, 1e-3);
    EXPECT_EQ(c.beaufort, 7.0);
    EXPECT_NEAR(env.beaufortAt({40.0, -150.0}, 0.0).continuous, 6.75362, 1e-4);
    EXPECT_EQ(c.currentEast_mps, 0.0);
    EXPECT_TRUE(std::isnan(c.waveHeight_m));
    EXPECT_TRUE(hasNoteContaining(env, "no current data: still water"));
    EXPECT_TRUE(hasNoteContaining(env, "no wave data"));
    EXPECT_EQ(env.beaufortSource(), BeaufortSource::Wind);
    EXPECT_FALSE(env.timeDependent());

    const auto sources = env.sources();
    ASSERT_EQ(sources.size(), 1u);
    // sha256sum gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2
    EXPECT_EQ(sources[0].sha256, "1ffbc3f3149f1997df8130ce89b13e50d5faaf4e19efabd4206bb225b8ceea03");
    EXPECT_EQ(sources[0].referenceTime, "2011-01-10T12:00:00Z");
    EXPECT_EQ(sources[0].firstValidTime, "2011-01-15T12:00:00Z");
    EXPECT_EQ(sources[0].lastValidTime, "2011-01-15T12:00:00Z");
    EXPECT_EQ(sources[0].variables, "UGRD@10-HTGL, VGRD@10-HTGL");
}

TEST(RealForecast, EcmwfGrib1TenMetreWind)
{
    const GriddedField u = readVariable(kEcmwf, "10U");
    const GriddedField v = readVariable(kEcmwf, "10V");
    const double t = 1715688000; // 2024-05-14T12:00:00Z
    // gdallocationinfo -valonly -wgs84 wind_20x20.grib 0 0 → -1.57820129394531 / 6.05458068847656
    EXPECT_NEAR(u.valueAt({0.0, 0.0}, t), -1.57820129394531, kTol);
    EXPECT_NEAR(v.valueAt({0.0, 0.0}, t), 6.05458068847656, kTol);
    // gdallocationinfo -valonly -wgs84 wind_20x20.grib 160 20 → -9.49275207519531 / -1.87901306152344
    EXPECT_NEAR(u.valueAt({20.0, 160.0}, t), -9.49275207519531, kTol);
    EXPECT_NEAR(v.valueAt({20.0, 160.0}, t), -1.87901306152344, kTol);
    // gdallocationinfo -valonly -wgs84 wind_20x20.grib -180 0 → -5.28474426269531 (also at +180)
    EXPECT_NEAR(u.valueAt({0.0, 180.0}, t), -5.28474426269531, kTol);

    // Recognised without configuration (10U/10V at level 0-SFC).
    const GriddedEnvironment env(optionsFor({kEcmwf}));
    EXPECT_EQ(env.beaufortSource(), BeaufortSource::Wind);
    // From (-1.578, 6.055): wind from atan2(1.578, -6.055) = 165.390°, 6.26 m/s → band 4 (5.5..8.0).
    const Conditions c = env.at({0.0, 0.0}, 0.0);
    EXPECT_NEAR(c.weatherFrom_deg, 165.39024, 1e-3);
    EXPECT_EQ(c.beaufort, 4.0);
}

TEST(RealForecast, MetNorwayGrib1WavesWithTimeInterpolation)
{
    const GriddedField hs = readVariable(kMetNo, "HTSGW");
    const GriddedField dir = readVariable(kMetNo, "DIRPW", GriddedField::Kind::DirectionDeg);
    ASSERT_EQ(hs.validTimes().size(), 73u);
    EXPECT_EQ(hs.validTimes().front(), 1573063200); // 2019-11-06T18:00:00Z
    EXPECT_EQ(hs.validTimes().back(), 1573322400);  // 2019-11-09T18:00:00Z
    // gdallocationinfo -valonly -b 1 -wgs84 mywavewam4_weatherapi_n-northsea.grb 2 60 → 1.5207222700119
    EXPECT_NEAR(hs.valueAt({60.0, 2.0}, 1573063200.0), 1.5207222700119, kTol);
    // ... -b 3 ... 2 60 → 1.53508740663528 (valid one hour later)
    EXPECT_NEAR(hs.valueAt({60.0, 2.0}, 1573066800.0), 1.53508740663528, kTol);
    // Half-way: (1.5207222700119 + 1.53508740663528) / 2
    EXPECT_NEAR(hs.valueAt({60.0, 2.0}, 1573065000.0), 1.52790483832359, kTol);
    // ... -b 145 ... 2 60 → 1.32800674438477 (last step)
    EXPECT_NEAR(hs.valueAt({60.0, 2.0}, 1573322400.0), 1.32800674438477, kTol);
    // ... -b 2 ... 2 60 → 185.043002605438; -b 4 → 185.37978553772
    EXPECT_NEAR(dir.valueAt({60.0, 2.0}, 1573063200.0), 185.043002605438, 1e-3);
    EXPECT_NEAR(dir.valueAt({60.0, 2.0}, 1573065000.0), (185.043002605438 + 185.37978553772) / 2.0, 1e-3);
    // ... -b 1 ... 4 61 → 1.50780546665192, -b 2 ... 0 59 → 193.75293302536
    EXPECT_NEAR(hs.valueAt({61.0, 4.0}, 1573063200.0), 1.50780546665192, kTol);
    EXPECT_NEAR(dir.valueAt({59.0, 0.0}, 1573063200.0), 193.75293302536, 1e-3);
    // Outside the forecast window there is no value.
    EXPECT_TRUE(std::isnan(hs.valueAt({60.0, 2.0}, 1573322400.0 + 3600.0)));

    // Waves only: BN from Hs by the WMO table, direction from DIRPW.
    const GriddedEnvironment env(optionsFor({kMetNo}));
    EXPECT_EQ(env.beaufortSource(), BeaufortSource::Waves);
    EXPECT_TRUE(env.timeDependent());
    EXPECT_EQ(env.departureTime_utc(), 1573063200);
    const Conditions c = env.at({60.0, 2.0}, 1800.0);
    EXPECT_NEAR(c.waveHeight_m, 1.52790483832359, kTol);
    // Hs 1.528 lies between the BN 4 (1.0 m) and BN 5 (2.0 m) heights: 4.528 → band 5.
    EXPECT_NEAR(env.beaufortAt({60.0, 2.0}, 1800.0).continuous, 4.52790483832359, kTol);
    EXPECT_EQ(c.beaufort, 5.0);
    EXPECT_NEAR(c.weatherFrom_deg, (185.043002605438 + 185.37978553772) / 2.0, 1e-3);
    // A departure three hours later sees, at its own start, what the first
    // saw three hours in; the fields are shared, not re-read.
    const auto later = env.withDepartureTime(1573063200 + 3 * 3600);
    EXPECT_EQ(later->departureTime_utc(), 1573063200 + 3 * 3600);
    EXPECT_DOUBLE_EQ(later->at({60.0, 2.0}, 0.0).waveHeight_m, env.at({60.0, 2.0}, 3 * 3600.0).waveHeight_m);
    EXPECT_EQ(later->field(ForecastRole::WaveHeight), env.field(ForecastRole::WaveHeight));
    EXPECT_FALSE(hasNoteContaining(*later, "no departure time given"));
    const auto sources = env.sources();
    ASSERT_EQ(sources.size(), 1u);
    EXPECT_EQ(sources[0].firstValidTime, "2019-11-06T18:00:00Z");
    EXPECT_EQ(sources[0].lastValidTime, "2019-11-09T18:00:00Z");
    EXPECT_EQ(sources[0].referenceTime, "2019-11-06T18:00:00Z");
}

TEST(RealForecast, BalticNetcdfCurrentsWavesWind)
{
    // Pixel (5, 4) has its centre at 13.0375 + 5.5 * 0.083 E, 55.0335 - 4.5 * 0.083 N.
    const LatLon p{55.0335 - 4.5 * 0.083, 13.0375 + 5.5 * 0.083};
    const double t0 = 1689847200; // hours since 2023-07-20T10:00:00, step 0
    const GriddedField u = readVariable(kBaltic, "utotal");
    const GriddedField v = readVariable(kBaltic, "vtotal");
    ASSERT_EQ(u.validTimes().size(), 10u);
    EXPECT_EQ(u.validTimes()[1] - u.validTimes()[0], 3 * 3600);
    // gdallocationinfo -valonly -b 1 NETCDF:reduced_testdata_weather.nc:utotal 5 4 → 0.148498336496235
    EXPECT_NEAR(u.valueAt(p, t0), 0.148498336496235, kTol);
    // ... -b 2 ... utotal 5 4 → 0.163885927362015; half-way 0.156192131929125
    EXPECT_NEAR(u.valueAt(p, t0 + 3 * 3600), 0.163885927362015, kTol);
    EXPECT_NEAR(u.valueAt(p, t0 + 1.5 * 3600), 0.156192131929125, kTol);
    // ... -b 1 ... vtotal 5 4 → -0.0647310159463703
    EXPECT_NEAR(v.valueAt(p, t0), -0.0647310159463703, kTol);
    // ... -b 10 ... utotal 5 4 → 0.1195899408905 (last step, +27 h)
    EXPECT_NEAR(u.valueAt(p, t0 + 27 * 3600), 0.1195899408905, kTol);

    const GriddedField hs = readVariable(kBaltic, "VHM0");
    const GriddedField mdir = readVariable(kBaltic, "VMDR", GriddedField::Kind::DirectionDeg);
    // ... -b 1 ... VHM0 5 4 → nan (missing stays missing)
    EXPECT_TRUE(std::isnan(hs.valueAt(p, t0)));
    // ... -b 1 ... VHM0 0 0 → 0.683459912591307 (pixel 0,0: 13.079E, 54.992N)
    EXPECT_NEAR(hs.valueAt({54.992, 13.079}, t0), 0.683459912591307, kTol);
    // ... -b 1 ... VMDR 5 4 → 283.387944954429
    EXPECT_NEAR(mdir.valueAt(p, t0), 283.387944954429, 1e-3);

    // Wind at 7 heights: the 10 m level is picked.
    const GriddedField wu = readVariable(kBaltic, "u-component_of_wind_height_above_ground");
    // ... -b 1 NETCDF:...:u-component_of_wind_height_above_ground 5 4 → 8.76906998352044 (10 m, t 0)
    EXPECT_NEAR(wu.valueAt(p, t0), 8.76906998352044, kTol);
    // ... -b 8 (10 m, t 3 h) → 9.4951512065633
    EXPECT_NEAR(wu.valueAt(p, t0 + 3 * 3600), 9.4951512065633, kTol);

    // The whole file as one environment, recognised without configuration.
    const GriddedEnvironment env(optionsFor({kBaltic}));
    EXPECT_EQ(env.departureTime_utc(), 1689847200);
    EXPECT_TRUE(hasNoteContaining(env, "no departure time given"));
    const Conditions c = env.at(p, 0.0);
    // Wind u 8.769, v -0.698 (-b 1 of the v variable): a westerly, from
    // atan2(-u, -v) = 274.550°; 8.80 m/s → band 5 (8.0..10.8).
    EXPECT_NEAR(c.weatherFrom_deg, 274.55010, 1e-3);
    EXPECT_EQ(c.beaufort, 5.0);
    EXPECT_NEAR(c.currentEast_mps, 0.148498336496235, kTol);
    EXPECT_NEAR(c.currentNorth_mps, -0.0647310159463703, kTol);
    EXPECT_TRUE(std::isnan(c.waveHeight_m));
    EXPECT_EQ(env.field(ForecastRole::CurrentU)->name(), kBaltic + ":utotal");
    EXPECT_EQ(env.field(ForecastRole::WaveDirection)->name(), kBaltic + ":VMDR");
    const auto sources = env.sources();
    ASSERT_EQ(sources.size(), 1u);
    // sha256sum reduced_testdata_weather.nc
    EXPECT_EQ(sources[0].sha256, "7306eb3c52d63d1ed1f8ae5d749ea25edcd9a5be44c61c833061778ccc4a762c");
    EXPECT_EQ(sources[0].firstValidTime, "2023-07-20T10:00:00Z");
    EXPECT_EQ(sources[0].lastValidTime, "2023-07-21T13:00:00Z");
    // The 10 m level picked from the height dimension is part of the record.
    EXPECT_NE(sources[0].variables.find("u-component_of_wind_height_above_ground (height_above_ground=10)"),
              std::string::npos)
        << sources[0].variables;
}

TEST(RealForecast, GfsWaveGrib2MaskedLandIsMissing)
{
    const GriddedField hs = readVariable(kGfsWave, "HTSGW");
    const double t = 1692817200; // 2023-08-23T19:00:00Z
    // gdallocationinfo -valonly -b 5 -wgs84 gfswave.t18z.atlocn.0p16.f001.grib2 -70 30 → 0.949999988079071
    EXPECT_NEAR(hs.valueAt({30.0, -70.0}, t), 0.949999988079071, kTol);
    // ... -b 5 ... -75 38 → 0.989999949932098
    EXPECT_NEAR(hs.valueAt({38.0, -75.0}, t), 0.989999949932098, kTol);
    // ... -b 5 ... -90 40 → 9999 (NoData: land, Illinois) → NaN, never 0
    EXPECT_TRUE(std::isnan(hs.valueAt({40.0, -90.0}, t)));
    EXPECT_TRUE(hs.covers({40.0, -90.0}));

    // Wave-model wind sits at the surface level (1-SFC), direction: DIRPW
    // (primary) is preferred to WVDIR (wind sea) when no mean direction exists.
    const GriddedEnvironment env(optionsFor({kGfsWave}));
    EXPECT_EQ(env.field(ForecastRole::WindU)->name(), kGfsWave + ":UGRD@1-SFC");
    EXPECT_EQ(env.field(ForecastRole::WaveDirection)->name(), kGfsWave + ":DIRPW@1-SFC");
    const Conditions c = env.at({30.0, -70.0}, 0.0);
    // ... -b 3 / -b 4 ... -70 30 → U 1.35000002384186, V -1.55999994277954:
    // from atan2(-1.35, 1.56) = 319.128°, 2.06 m/s → band 2 (1.6..3.4).
    EXPECT_NEAR(c.weatherFrom_deg, 319.12759, 1e-3);
    EXPECT_EQ(c.beaufort, 2.0);
    EXPECT_NEAR(c.waveHeight_m, 0.949999988079071, kTol);
    const Conditions land = env.at({40.0, -90.0}, 0.0);
    EXPECT_TRUE(std::isnan(land.beaufort));
    EXPECT_TRUE(std::isnan(land.waveHeight_m));

    // With waves as the BN source, the direction is the wave direction.
    GriddedEnvironmentOptions o = optionsFor({kGfsWave});
    o.bnFrom = BeaufortSource::Waves;
    const GriddedEnvironment byWaves(o);
    // ... -b 7 ... -70 30 → DIRPW 117.790000915527
    EXPECT_NEAR(byWaves.at({30.0, -70.0}, 0.0).weatherFrom_deg, 117.790000915527, 1e-3);
}

TEST(RealForecast, GfsWavePrimaryMeanPeriodIsTheWavePeriod)
{
    // The file holds PERPW (primary wave mean period, band 6), WVPER (wind
    // sea, band 12) and three SWPER swell partitions: the primary mean
    // period is taken, without configuration.
    const GriddedEnvironment env(optionsFor({kGfsWave}));
    ASSERT_NE(env.field(ForecastRole::WavePeriod), nullptr);
    EXPECT_EQ(env.field(ForecastRole::WavePeriod)->name(), kGfsWave + ":PERPW@1-SFC");
    EXPECT_NE(env.describe().find("period PERPW"), std::string::npos) << env.describe();
    // gdallocationinfo -wgs84 -valonly gfswave.t18z.atlocn.0p16.f001.grib2 -b 6 -70 30 → 8.97999954223633
    EXPECT_NEAR(env.at({30.0, -70.0}, 0.0).wavePeriod_s, 8.97999954223633, kTol);
    // ... -b 6 -75 38 → 6.33999967575073
    EXPECT_NEAR(env.at({38.0, -75.0}, 0.0).wavePeriod_s, 6.33999967575073, kTol);
    // ... -b 6 -60 20 → 10.5
    EXPECT_NEAR(env.at({20.0, -60.0}, 0.0).wavePeriod_s, 10.5, kTol);
    // ... -b 6 -90 40 → 9999 (NoData, land) → NaN
    EXPECT_TRUE(std::isnan(env.at({40.0, -90.0}, 0.0).wavePeriod_s));
    // The period is reported only: BN and the wave height are as without it.
    EXPECT_EQ(env.at({30.0, -70.0}, 0.0).beaufort, 2.0);
    EXPECT_NEAR(env.at({30.0, -70.0}, 0.0).waveHeight_m, 0.949999988079071, kTol);

    // Named, the wind-sea period is used instead, from the voyage's key.
    const nlohmann::json named = {{"files", {kGfsWave}}, {"variables", {{"wave_period", "WVPER"}}}};
    const GriddedEnvironment windSea(passage::test::forecastOptions(named));
    EXPECT_EQ(windSea.field(ForecastRole::WavePeriod)->name(), kGfsWave + ":WVPER@1-SFC");
    // ... -b 12 -60 20 → 10.5299997329712; -b 12 -70 30 → 9999 (no wind sea there)
    EXPECT_NEAR(windSea.at({20.0, -60.0}, 0.0).wavePeriod_s, 10.5299997329712, kTol);
    EXPECT_TRUE(std::isnan(windSea.at({30.0, -70.0}, 0.0).wavePeriod_s));

    // A file without any period: NaN everywhere, and the roles still work.
    GriddedEnvironmentOptions gfs = optionsFor({kGfs});
    gfs.departureTime_utc = 1295092800;
    const GriddedEnvironment wind(gfs);
    EXPECT_EQ(wind.field(ForecastRole::WavePeriod), nullptr);
    EXPECT_TRUE(std::isnan(wind.at({40.0, -150.0}, 0.0).wavePeriod_s));
    EXPECT_EQ(wind.at({40.0, -150.0}, 0.0).beaufort, 7.0);
}

TEST(RealForecast, CopernicusPeakPeriodWhenItIsTheOnlyOne)
{
    // The Baltic file's only period is VTPK (CF ..._at_variance_spectral_density_maximum).
    const GriddedEnvironment env(optionsFor({kBaltic}));
    ASSERT_NE(env.field(ForecastRole::WavePeriod), nullptr);
    EXPECT_EQ(env.field(ForecastRole::WavePeriod)->name(), kBaltic + ":VTPK");
    // gdallocationinfo -valonly -b 1 NETCDF:reduced_testdata_weather.nc:VTPK 0 0 → 3.67431319323479
    // (pixel 0,0: 13.079E, 54.992N); -b 2 (3 h later) → 3.84414327745058
    EXPECT_NEAR(env.at({54.992, 13.079}, 0.0).wavePeriod_s, 3.67431319323479, kTol);
    EXPECT_NEAR(env.at({54.992, 13.079}, 1.5 * 3600.0).wavePeriod_s, (3.67431319323479 + 3.84414327745058) / 2.0,
                kTol);
    // ... -b 1 ... VTPK 3 2 → 3.78272580034383 (13.328E, 54.826N)
    EXPECT_NEAR(env.at({55.0335 - 2.5 * 0.083, 13.0375 + 3.5 * 0.083}, 0.0).wavePeriod_s, 3.78272580034383, kTol);
    // ... -b 1 ... VTPK 5 4 → nan
    EXPECT_TRUE(std::isnan(env.at({55.0335 - 4.5 * 0.083, 13.0375 + 5.5 * 0.083}, 0.0).wavePeriod_s));
}

TEST(RealForecast, WindFromTheAtmosphericModelBeatsWaveModelWind)
{
    // Whichever order the files come in, 10 m wind (10-HTGL) is preferred
    // to a wave model's surface wind, and waves come from the wave file.
    const GriddedEnvironment env(optionsFor({kGfsWave, kGfs}));
    EXPECT_EQ(env.field(ForecastRole::WindU)->name(), kGfs + ":UGRD@10-HTGL");
    EXPECT_EQ(env.field(ForecastRole::WaveHeight)->name(), kGfsWave + ":HTSGW@1-SFC");
    EXPECT_EQ(env.sources().size(), 2u);
}

TEST(RealForecast, MissingFileNamesIt)
{
    const std::string missing = kDir + "no-such-forecast.grib2";
    const std::string message = inputErrorOf([&] { GriddedEnvironment env(optionsFor({missing})); });
    EXPECT_NE(message.find(missing), std::string::npos) << message;
    EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

TEST(RealForecast, CcsdsGrib2IsRefusedWithTheReason)
{
    const std::string message = inputErrorOf([&] { ForecastFile::open(kCcsds); });
    EXPECT_NE(message.find("meteofrance.mfwam.arome-SWELL.grib2"), std::string::npos) << message;
    EXPECT_NE(message.find("template 5.42"), std::string::npos) << message;
    EXPECT_NE(message.find("CCSDS"), std::string::npos) << message;
    // The packing scan finds nothing wrong in files GDAL decodes (GRIB2
    // complex packing 5.3, JPEG2000 5.40; GRIB1 is not scanned).
    EXPECT_EQ(gribPackingProblem(kGfs), "");
    EXPECT_EQ(gribPackingProblem(kGfsWave), "");
    EXPECT_EQ(gribPackingProblem(kMetNo), "");
}

TEST(RealForecast, MissingNamedVariableListsWhatTheFileHolds)
{
    GriddedEnvironmentOptions o = optionsFor({kGfs});
    o.variables[ForecastRole::CurrentU] = "uo";
    o.variables[ForecastRole::CurrentV] = "vo";
    const std::string message = inputErrorOf([&] { GriddedEnvironment env(o); });
    EXPECT_NE(message.find("current_u"), std::string::npos) << message;
    EXPECT_NE(message.find("'uo'"), std::string::npos) << message;
    EXPECT_NE(message.find(kGfs), std::string::npos) << message;
    EXPECT_NE(message.find("UGRD@10-HTGL"), std::string::npos) << message;
}

TEST(RealForecast, NamedVariablesOverrideRecognition)
{
    // Take the wind-sea direction instead of the primary one, by name.
    GriddedEnvironmentOptions o = optionsFor({kGfsWave});
    o.variables[ForecastRole::WaveDirection] = "WVDIR";
    const GriddedEnvironment env(o);
    EXPECT_EQ(env.field(ForecastRole::WaveDirection)->name(), kGfsWave + ":WVDIR@1-SFC");
}

TEST(RealForecast, CoverageOfATransPacificCorridor)
{
    // Tokyo → San Francisco over the 180° meridian: the global GFS grid
    // covers it, the Baltic file does not, and the error says what each holds.
    const std::vector<LatLon> corridor = {{34.80, 140.20}, {45.0, 180.0}, {37.75, -122.70}};
    GriddedEnvironmentOptions gfs = optionsFor({kGfs});
    gfs.departureTime_utc = 1295092800;
    gfs.outsideForecast = OutsideForecast::Hold; // one step, held for the passage
    EXPECT_NO_THROW(GriddedEnvironment(gfs).requireCoverage(corridor, 0.0, 10 * 86400.0));

    const GriddedEnvironment baltic(optionsFor({kBaltic}));
    const std::string message = inputErrorOf([&] { baltic.requireCoverage(corridor, 0.0, 3600.0); });
    EXPECT_NE(message.find(kBaltic), std::string::npos) << message;
    EXPECT_NE(message.find("holds lon 13.04..14.03, lat 54.04..55.03"), std::string::npos) << message;
    EXPECT_NE(message.find("needs lon 140.20..237.30, lat 34.80..45.00"), std::string::npos) << message;
    EXPECT_NE(message.find("34.80N 140.20E"), std::string::npos) << message;

    // Inside the Baltic grid, the 27 h of data bound the voyage's time.
    const std::vector<LatLon> local = {{54.3, 13.2}, {54.9, 13.9}};
    EXPECT_NO_THROW(baltic.requireCoverage(local, 0.0, 27 * 3600.0));
    const std::string late = inputErrorOf([&] { baltic.requireCoverage(local, 0.0, 30 * 3600.0); });
    EXPECT_NE(late.find("holds valid times 2023-07-20T10:00:00Z .. 2023-07-21T13:00:00Z"), std::string::npos) << late;
    EXPECT_NE(late.find("(departure + 0.0 h .. + 30.0 h)"), std::string::npos) << late;
    for (const auto& field : baltic.fields()) {
        ASSERT_TRUE(field.validTimes.has_value());
        EXPECT_EQ(field.validTimes->first_utc, 1689847200);
        EXPECT_EQ(field.validTimes->last_utc, 1689847200 + 27 * 3600);
    }
}
