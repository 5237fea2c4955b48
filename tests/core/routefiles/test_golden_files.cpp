#include "RouteTestSupport.h"

#include "routefiles/RouteWriter.h"

#include <cstdlib>

using namespace passage::core;
using namespace passage::test;

namespace {

// Four legs over 180° at 47-48N with a departure time: small enough to read
// by eye, and every writer's handling of the meridian shows.
Route goldenRoute()
{
    const StrategyResult plan =
        resultAlong({{47.0, 178.0}, {47.5, 179.5}, {48.0, -179.0}, {48.2, -177.0}, {48.5, -175.0}},
                    [](std::size_t i) { return 72.0 + 0.5 * static_cast<double>(i); }, "fixed-rpm");
    Route route = routeFromResult(plan, "fixed-rpm", "2026-12-14T18:00:00Z");
    route.ship = "MV Passage";
    return route;
}

std::string goldenPath(RouteFormat format)
{
    const std::string stem = routeDataDir() + "/golden/pacific-dateline";
    return format == RouteFormat::Rtz10 ? stem + ".rtz10.rtz" : stem + "." + routeFormatExtension(format);
}

} // namespace

// Exported files are compared byte for byte with reviewed golden files.
// Regenerate them only on purpose: PASSAGE_UPDATE_GOLDEN=1, then review the
// diff and say why in the commit.
TEST(GoldenFiles, ExportsMatchTheReviewedFiles)
{
    const Route route = goldenRoute();
    const bool update = std::getenv("PASSAGE_UPDATE_GOLDEN") != nullptr;
    for (RouteFormat format : {RouteFormat::Rtz10, RouteFormat::Rtz11, RouteFormat::Gpx, RouteFormat::GeoJson,
                               RouteFormat::Kml, RouteFormat::Csv}) {
        const std::string path = goldenPath(format);
        if (update) {
            std::filesystem::create_directories(std::filesystem::path(path).parent_path());
            writeRoute(route, format, path);
            continue;
        }
        ASSERT_TRUE(std::filesystem::exists(path)) << path << " missing; run with PASSAGE_UPDATE_GOLDEN=1";
        EXPECT_EQ(routeToText(route, format), readText(path)) << routeFormatName(format) << " differs from " << path;
    }
}
