#include "geo/Geodesy.h"
#include "land/LandMask.h"
#include "util/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

using namespace passage::core;

namespace {

const LandMask& naturalEarth50m()
{
    static const LandMask mask = LandMask::load(defaultLandPath());
    return mask;
}

LandPolygon box(double lonW, double latS, double lonE, double latN)
{
    return {{{latS, lonW}, {latS, lonE}, {latN, lonE}, {latN, lonW}, {latS, lonW}}};
}

} // namespace

TEST(LandMask, DefaultPathIsTheShippedFile)
{
    const std::string path = defaultLandPath();
    EXPECT_NE(path.find("land-50m.am_split.geojson"), std::string::npos);
    EXPECT_TRUE(std::ifstream(path).good());
}

TEST(LandMask, LoadsTheShippedFile)
{
    // How long the load takes is bench_land_edits' BM_LoadShippedLand: a
    // timed test failed under ASan on a busy machine.
    const LandMask mask = LandMask::load(defaultLandPath());
    // The file holds 1420 polygons (shared/data SOURCE.md).
    EXPECT_EQ(mask.polygons().size(), 1420u);
}

TEST(LandMask, KnownLandPoints)
{
    const LandMask& land = naturalEarth50m();
    EXPECT_TRUE(land.isLand({36.0, 138.0}));    // central Honshu
    EXPECT_TRUE(land.isLand({35.0, 140.0}));    // Boso peninsula
    EXPECT_TRUE(land.isLand({35.68, 139.69}));  // Tokyo
    EXPECT_TRUE(land.isLand({37.5, -120.5}));   // California, Central Valley
    EXPECT_TRUE(land.isLand({55.75, 37.62}));   // Moscow
    // Both sides of 180° on the pieces cut by the repair:
    EXPECT_TRUE(land.isLand({66.0, -175.0}));   // Chukotka, west longitude
    EXPECT_TRUE(land.isLand({66.0, 175.0}));    // Chukotka, east longitude
    EXPECT_TRUE(land.isLand({71.2, -179.5}));   // Wrangel Island
    EXPECT_TRUE(land.isLand({-16.6, 179.3}));   // Vanua Levu, Fiji
    EXPECT_TRUE(land.isLand({-80.0, 0.0}));     // Antarctica
    EXPECT_TRUE(land.isLand({-85.0, -179.9}));  // Antarctica at the meridian
    EXPECT_TRUE(land.isLand({51.8, -176.6}));   // Adak
    EXPECT_TRUE(land.isLand({51.8, 183.4}));    // Adak, 0..360 longitude
}

TEST(LandMask, KnownSeaPoints)
{
    const LandMask& land = naturalEarth50m();
    EXPECT_FALSE(land.isLand({30.0, -160.0}));   // mid-Pacific
    EXPECT_FALSE(land.isLand({40.0, 180.0}));    // on the meridian
    EXPECT_FALSE(land.isLand({40.0, -180.0}));
    EXPECT_FALSE(land.isLand({40.0, -150.0}));
    EXPECT_FALSE(land.isLand({45.0, 170.0}));
    EXPECT_FALSE(land.isLand({34.80, 140.20}));  // Tokyo departure
    EXPECT_FALSE(land.isLand({37.75, -122.70})); // San Francisco approach
    EXPECT_FALSE(land.isLand({35.3, 139.8}));    // Tokyo Bay
    EXPECT_FALSE(land.isLand({42.0, 50.5}));     // Caspian Sea (a hole-free lake polygon gap)
}

TEST(LandMask, SegmentsAcrossHonshuAndOpenSea)
{
    const LandMask& land = naturalEarth50m();
    // Sea of Japan to the Pacific straight over Honshu; both ends at sea.
    ASSERT_FALSE(land.isLand({37.5, 136.0}));
    ASSERT_FALSE(land.isLand({35.5, 141.5}));
    EXPECT_TRUE(land.segmentCrossesLand({37.5, 136.0}, {35.5, 141.5}));
    // Open Pacific, a long geodesic far from any coast.
    EXPECT_FALSE(land.segmentCrossesLand({30.0, 150.0}, {35.0, -150.0}));
    // Tokyo departure out to sea.
    EXPECT_FALSE(land.segmentCrossesLand({34.80, 140.20}, {34.0, 145.0}));
    // An end on land counts.
    EXPECT_TRUE(land.segmentCrossesLand({36.0, 138.0}, {30.0, 150.0}));
}

TEST(LandMask, SegmentsAcrossTheAntimeridian)
{
    const LandMask& land = naturalEarth50m();
    // Bering Sea south of Chukotka, crossing 180° in open water.
    EXPECT_FALSE(land.segmentCrossesLand({58.0, 178.0}, {58.0, -178.0}));
    // Bering Sea (62N 179W) to the sea north of Chukotka (70N 179.5E): both
    // ends at sea, the geodesic crosses Chukotka and the 180° meridian.
    ASSERT_FALSE(land.isLand({62.0, -179.0}));
    ASSERT_FALSE(land.isLand({70.0, 179.5}));
    EXPECT_TRUE(land.segmentCrossesLand({62.0, -179.0}, {70.0, 179.5}));
    EXPECT_TRUE(land.segmentCrossesLand({70.0, 179.5}, {62.0, -179.0}));
    // Across Vanua Levu (Fiji) from the north to the south, over 180°; both ends at sea.
    ASSERT_FALSE(land.isLand({-15.5, 179.5}));
    ASSERT_FALSE(land.isLand({-17.5, -179.5}));
    EXPECT_TRUE(land.segmentCrossesLand({-15.5, 179.5}, {-17.5, -179.5}));
    // South of Fiji, open water over 180°.
    EXPECT_FALSE(land.segmentCrossesLand({-25.0, 178.0}, {-25.0, -178.0}));
}

TEST(LandMask, SafetyDistance)
{
    // A square island 1° a side at the equator (60 nm), sea all around.
    const LandMask land({box(10.0, -0.5, 11.0, 0.5)}, "test island");
    // A leg 0.1° (6 nm) north of the island's north coast.
    const LatLon a{0.6, 9.0}, b{0.6, 12.0};
    EXPECT_FALSE(land.segmentCrossesLand(a, b));
    EXPECT_FALSE(land.segmentCrossesLand(a, b, 5.0));
    EXPECT_TRUE(land.segmentCrossesLand(a, b, 7.0));
    EXPECT_NEAR(land.distanceToLand_nm({0.6, 10.5}), 6.0, 0.05);
    EXPECT_NEAR(land.distanceToLand_nm({0.0, 12.0}), 60.0, 0.1);
    EXPECT_EQ(land.distanceToLand_nm({0.0, 10.5}), 0.0);
    EXPECT_TRUE(std::isinf(land.distanceToLand_nm({0.0, 40.0}, 500.0)));
}

TEST(LandMask, SafetyDistanceAcrossTheMeridian)
{
    // An island on the east side of 180°, cut at the meridian like am_split.
    const LandMask land({box(-180.0, -0.5, -179.0, 0.5)}, "test island at 180");
    EXPECT_TRUE(land.isLand({0.0, -179.5}));
    EXPECT_TRUE(land.isLand({0.0, 180.5}));
    EXPECT_FALSE(land.isLand({0.0, 179.5}));
    // 0.1° west of the cut edge lies 6 nm from "land" across the meridian.
    EXPECT_NEAR(land.distanceToLand_nm({0.0, 179.9}), 6.0, 0.05);
    EXPECT_FALSE(land.segmentCrossesLand({-2.0, 179.9}, {2.0, 179.9}));
    EXPECT_TRUE(land.segmentCrossesLand({-2.0, 179.9}, {2.0, 179.9}, 7.0));
    EXPECT_TRUE(land.segmentCrossesLand({0.0, 179.0}, {0.0, -178.0}));
}

TEST(LandMask, NearCoastDistanceIsPlausible)
{
    const LandMask& land = naturalEarth50m();
    // Off the Golden Gate, a few miles from the coast.
    const double d = land.distanceToLand_nm({37.75, -122.70});
    EXPECT_GT(d, 1.0);
    EXPECT_LT(d, 15.0);
    // The Tokyo departure lies off the Boso peninsula, about 15 nm from it
    // (the nearest coast, Boso's south-east shore, is 0.2° north).
    const double tokyo = land.distanceToLand_nm({34.80, 140.20});
    EXPECT_GT(tokyo, 10.0);
    EXPECT_LT(tokyo, 20.0);
}

// Natural Earth's raw conversion keeps rings that jump across 180° between
// two vertices (Chukotka, Fiji); read as planar they paint the Pacific as land.
TEST(LandMask, RawAntimeridianRingsAreRefused)
{
    const std::string raw = ::testing::TempDir() + "/raw_chukotka.geojson";
    std::ofstream(raw) << R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
        "geometry": {"type": "Polygon", "coordinates": [[[170, 65], [-170, 65], [-170, 70], [170, 70], [170, 65]]]}}]})";
    try {
        LandMask::load(raw);
        FAIL() << "a ring jumping across 180 degrees must be refused";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("raw_chukotka.geojson"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("180"), std::string::npos) << e.what();
    }
}

TEST(LandMask, MissingFileNamesIt)
{
    try {
        LandMask::load("/nonexistent/coast.shp");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/coast.shp"), std::string::npos);
    }
}

namespace {

/// Even-odd ray casting over every ring, no index: the reference answer.
bool bruteForceIsLand(const LandMask& land, double lat, double lon)
{
    bool inside = false;
    for (const LandPolygon& polygon : land.polygons()) {
        for (const LandRing& ring : polygon) {
            for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
                const LatLon& a = ring[i];
                const LatLon& b = ring[j];
                if ((a.lat_deg > lat) != (b.lat_deg > lat)) {
                    const double x = a.lon_deg + (lat - a.lat_deg) * (b.lon_deg - a.lon_deg) / (b.lat_deg - a.lat_deg);
                    if (x > lon)
                        inside = !inside;
                }
            }
        }
    }
    return inside;
}

} // namespace

TEST(LandMask, IndexAgreesWithBruteForceOnRandomPoints)
{
    const LandMask& land = naturalEarth50m();
    std::mt19937 random(20260601);
    std::uniform_real_distribution<double> lat(-80.0, 80.0), lon(-180.0, 180.0), nearMeridian(-2.0, 2.0);
    int disagreements = 0, landCount = 0;
    for (int i = 0; i < 3000; ++i) {
        // One point in three close to the 180° meridian.
        const double lo = i % 3 == 0 ? normaliseLongitude(180.0 + nearMeridian(random)) : lon(random);
        const double la = lat(random);
        const bool expected = bruteForceIsLand(land, la, lo);
        landCount += expected;
        if (land.isLand({la, lo}) != expected)
            ++disagreements;
    }
    EXPECT_EQ(disagreements, 0);
    // About 29 % of the Earth is land, less between 80S and 80N off the meridian.
    EXPECT_GT(landCount, 300);
    EXPECT_LT(landCount, 1200);
}

TEST(LandMask, SegmentIndexAgreesWithBruteForce)
{
    // Short legs near coasts (around Japan), checked against every edge.
    const LandMask& land = naturalEarth50m();
    auto crosses = [](double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
        auto orient = [](double px, double py, double qx, double qy, double rx, double ry) {
            return (qx - px) * (ry - py) - (qy - py) * (rx - px);
        };
        const double d1 = orient(cx, cy, dx, dy, ax, ay), d2 = orient(cx, cy, dx, dy, bx, by);
        const double d3 = orient(ax, ay, bx, by, cx, cy), d4 = orient(ax, ay, bx, by, dx, dy);
        return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
    };
    std::mt19937 random(7);
    std::uniform_real_distribution<double> lat(30.0, 42.0), lon(128.0, 146.0), step(-0.6, 0.6);
    int disagreements = 0, crossing = 0;
    for (int i = 0; i < 300; ++i) {
        const LatLon a{lat(random), lon(random)};
        const LatLon b{a.lat_deg + step(random), a.lon_deg + step(random)};
        const int pieces = std::max(1, static_cast<int>(std::ceil(geodesicInverse(a, b).distance_m / 10000.0)));
        const std::vector<LatLon> points = pieces == 1 ? std::vector<LatLon>{a, b} : geodesicLine(a, b, pieces);
        bool expected = bruteForceIsLand(land, a.lat_deg, a.lon_deg) || bruteForceIsLand(land, b.lat_deg, b.lon_deg);
        for (std::size_t k = 0; !expected && k + 1 < points.size(); ++k)
            for (const LandPolygon& polygon : land.polygons())
                for (const LandRing& ring : polygon)
                    for (std::size_t e = 0; !expected && e + 1 < ring.size(); ++e)
                        expected = crosses(points[k].lon_deg, points[k].lat_deg, points[k + 1].lon_deg,
                                           points[k + 1].lat_deg, ring[e].lon_deg, ring[e].lat_deg,
                                           ring[e + 1].lon_deg, ring[e + 1].lat_deg);
        crossing += expected;
        if (land.segmentCrossesLand(a, b) != expected)
            ++disagreements;
    }
    EXPECT_EQ(disagreements, 0);
    EXPECT_GT(crossing, 30); // the sample does reach the coasts
    EXPECT_LT(crossing, 290);
}
