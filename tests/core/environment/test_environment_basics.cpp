// SHA-256, ISO 8601 times, Beaufort conversions and GriddedField rules.
#include "environment/Beaufort.h"
#include "environment/GriddedField.h"
#include "environment/Sha256.h"
#include "util/UtcTime.h"
#include "util/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace passage::core;

TEST(Sha256, FipsVectors)
{
    // FIPS 180-2 appendix B and the empty string.
    EXPECT_EQ(Sha256::ofBytes(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(Sha256::ofBytes("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(Sha256::ofBytes("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    Sha256 million;
    const std::string chunk(1000, 'a');
    for (int i = 0; i < 1000; ++i)
        million.update(chunk);
    EXPECT_EQ(million.hexDigest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    // 55, 56 and 64 bytes: the padding boundaries.
    EXPECT_EQ(Sha256::ofBytes(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
    EXPECT_EQ(Sha256::ofBytes(std::string(56, 'a')), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
    EXPECT_EQ(Sha256::ofBytes(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(Sha256, OfFileMatchesSha256sum)
{
    // sha256sum tests/data/forecast/wind_20x20.grib
    EXPECT_EQ(Sha256::ofFile(PASSAGE_TEST_DATA_DIR "/forecast/wind_20x20.grib"),
              "0740f903fb914ded8dc32aa1ce9ed92189485b16c43f5df181f01123ea2b4152");
    EXPECT_THROW(Sha256::ofFile("/nonexistent/file.grib2"), InputError);
}

TEST(UtcTime, ParsesIso8601)
{
    // date -u -d 2023-07-20T10:00:00Z +%s → 1689847200
    EXPECT_EQ(parseIsoUtc("2023-07-20T10:00:00Z"), 1689847200);
    EXPECT_EQ(parseIsoUtc("2023-07-20T10:00Z"), 1689847200);
    EXPECT_EQ(parseIsoUtc("2023-07-20 10:00:00"), 1689847200);
    EXPECT_EQ(parseIsoUtc("2023-07-20T12:00:00+02:00"), 1689847200);
    EXPECT_EQ(parseIsoUtc("2023-07-20T10:00:00.750Z"), 1689847200);
    EXPECT_EQ(parseIsoUtc("2023-07-20"), 1689811200);
    EXPECT_EQ(parseIsoUtc("1900-1-1 0:00:00"), -2208988800);
    EXPECT_FALSE(parseIsoUtc("2023-02-30T00:00:00Z"));
    EXPECT_FALSE(parseIsoUtc("20 July 2023"));
    EXPECT_FALSE(parseIsoUtc("2023-07-20T10:00:00 PST"));
    EXPECT_EQ(formatIsoUtc(1689847200), "2023-07-20T10:00:00Z");
    EXPECT_THROW(requireIsoUtc("tomorrow", "departure_time"), InputError);
}

TEST(UtcTime, ParsesCfUnits)
{
    const auto hours = parseCfTimeUnits("hours since 2023-07-20T10:00:00");
    ASSERT_TRUE(hours);
    EXPECT_EQ(hours->epoch, 1689847200);
    EXPECT_EQ(hours->unit_s, 3600.0);
    const auto days = parseCfTimeUnits("days since 1950-01-01 00:00:00");
    ASSERT_TRUE(days);
    EXPECT_EQ(days->unit_s, 86400.0);
    EXPECT_EQ(days->epoch, -631152000);
    EXPECT_FALSE(parseCfTimeUnits("m s-1"));
}

TEST(Beaufort, FromWindSpeed)
{
    // Band lower bounds (model.md §9).
    EXPECT_EQ(beaufortBandFromWindSpeed(0.0), 0.0);
    EXPECT_EQ(beaufortBandFromWindSpeed(0.29), 0.0);
    EXPECT_EQ(beaufortBandFromWindSpeed(0.3), 1.0);
    EXPECT_EQ(beaufortBandFromWindSpeed(10.79), 5.0);
    EXPECT_EQ(beaufortBandFromWindSpeed(10.8), 6.0);
    EXPECT_EQ(beaufortBandFromWindSpeed(32.7), 12.0);
    EXPECT_EQ(beaufortBandFromWindSpeed(60.0), 12.0);
    EXPECT_TRUE(std::isnan(beaufortBandFromWindSpeed(std::numeric_limits<double>::quiet_NaN())));
    // (U / 0.836)^(2/3): 0.836 m/s is BN 1; 0.836 * 8 m/s is BN 4.
    EXPECT_NEAR(beaufortFromWindSpeed(0.836), 1.0, 1e-12);
    EXPECT_NEAR(beaufortFromWindSpeed(0.836 * 8.0), 4.0, 1e-12);
    EXPECT_NEAR(beaufortFromWindSpeed(0.836 * 27.0), 9.0, 1e-12);
}

TEST(Beaufort, FromWaveHeight)
{
    // The WMO probable heights map back to their BN; between them linearly.
    EXPECT_EQ(beaufortFromWaveHeight(0.0), 0.0);
    EXPECT_NEAR(beaufortFromWaveHeight(0.1), 1.0, 1e-12);
    EXPECT_NEAR(beaufortFromWaveHeight(0.6), 3.0, 1e-12);
    EXPECT_NEAR(beaufortFromWaveHeight(1.0), 4.0, 1e-12);
    EXPECT_NEAR(beaufortFromWaveHeight(1.5), 4.5, 1e-12);
    EXPECT_NEAR(beaufortFromWaveHeight(4.75), 7.5, 1e-12);
    EXPECT_NEAR(beaufortFromWaveHeight(14.0), 12.0, 1e-12);
    EXPECT_EQ(beaufortFromWaveHeight(20.0), 12.0);
    EXPECT_EQ(beaufortBandFromWaveHeight(1.4), 4.0);
    EXPECT_EQ(beaufortBandFromWaveHeight(1.5), 5.0);
}

TEST(GriddedField, DirectionsAverageAsVectors)
{
    // Two columns, 350° and 10°: half-way is north, not south.
    const GriddedField f("dir", GriddedField::Kind::DirectionDeg, {0.0, 1.0, 2}, {0.0, 1.0, 1}, {0},
                         {350.0f, 10.0f});
    EXPECT_NEAR(f.valueAt({0.0, 0.5}, 0.0), 0.0, 1e-4);
    // Weights 3/4 and 1/4: the direction of the weighted sum of unit vectors.
    const double deg = 3.14159265358979323846 / 180.0;
    const double expected =
        360.0 + std::atan2(0.75 * std::sin(350 * deg) + 0.25 * std::sin(10 * deg),
                           0.75 * std::cos(350 * deg) + 0.25 * std::cos(10 * deg)) / deg;
    EXPECT_NEAR(f.valueAt({0.0, 0.25}, 0.0), expected, 1e-4);
}

TEST(GriddedField, EdgeCellsHoldToTheirOuterEdge)
{
    // Centres at 10 and 11 E: the grid covers 9.5 .. 11.5 E.
    const GriddedField f("x", GriddedField::Kind::Scalar, {10.0, 1.0, 2}, {0.0, 1.0, 1}, {0}, {1.0f, 3.0f});
    EXPECT_EQ(f.valueAt({0.0, 9.6}, 0.0), 1.0);
    EXPECT_EQ(f.valueAt({0.0, 10.5}, 0.0), 2.0);
    EXPECT_EQ(f.valueAt({0.0, 11.4}, 0.0), 3.0);
    EXPECT_TRUE(std::isnan(f.valueAt({0.0, 11.6}, 0.0)));
    EXPECT_TRUE(std::isnan(f.valueAt({0.0, 9.4}, 0.0)));
    EXPECT_TRUE(std::isnan(f.valueAt({0.6, 10.0}, 0.0)));
}
