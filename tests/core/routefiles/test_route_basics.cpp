#include "RouteTestSupport.h"

#include "routefiles/AntimeridianSplit.h"
#include "util/UtcTime.h"
#include "routefiles/NumberText.h"
#include "routefiles/RouteFormat.h"
#include "util/Error.h"

using namespace passage::core;
using namespace passage::test;

TEST(UtcTime, ParsesUtcZonesAndFractions)
{
    // 2026-12-14T17:45:00Z = 20801 days after the epoch + 63900 s (Python: 1797270300).
    EXPECT_DOUBLE_EQ(parseUtcTime("2026-12-14T17:45:00Z")->epochSeconds(), 20801.0 * 86400.0 + 63900.0);
    EXPECT_DOUBLE_EQ(parseUtcTime("2026-12-14T19:45:00+02:00")->epochSeconds(), parseUtcTime("2026-12-14T17:45:00Z")->epochSeconds());
    EXPECT_DOUBLE_EQ(parseUtcTime("2026-12-14T17:45:00.250Z")->epochSeconds(), parseUtcTime("2026-12-14T17:45:00Z")->epochSeconds() + 0.25);
    EXPECT_DOUBLE_EQ(parseUtcTime("1970-01-01T00:00:00Z")->epochSeconds(), 0.0);
    EXPECT_DOUBLE_EQ(parseUtcTime("2024-02-29T00:00:00Z")->epochSeconds(), parseUtcTime("2024-02-28T00:00:00Z")->epochSeconds() + 86400.0);
    EXPECT_FALSE(parseUtcTime("2023-02-29T00:00:00Z"));
    EXPECT_FALSE(parseUtcTime("2026-13-01T00:00:00Z"));
    EXPECT_FALSE(parseUtcTime("yesterday"));
    EXPECT_FALSE(parseUtcTime("2026-12-14T17:45:00Zjunk"));
}

TEST(UtcTime, FormatsRoundedToTheSecondAcrossYearEnd)
{
    const double t_s = parseUtcTime("2026-12-31T23:59:59Z")->epochSeconds();
    EXPECT_EQ(formatUtcTime(UtcTime::fromEpochSeconds(t_s)), "2026-12-31T23:59:59Z");
    EXPECT_EQ(formatUtcTime(UtcTime::fromEpochSeconds(t_s + 0.6)), "2027-01-01T00:00:00Z");
    EXPECT_EQ(formatUtcTime(UtcTime::fromEpochSeconds(t_s + 86400.0 * 60)), "2027-03-01T23:59:59Z");
}

TEST(RouteFromResult, OneWaypointPerLegEndWithScheduleAndLegValues)
{
    const StrategyResult r = tokyoToSanFrancisco();
    const Route route = routeFromResult(r, "Tokyo - San Francisco", "2026-12-14T18:00:00Z");
    ASSERT_EQ(route.waypoints.size(), 41u);
    EXPECT_EQ(route.name, "Tokyo - San Francisco");
    EXPECT_EQ(route.strategy, "fixed-rpm");
    EXPECT_NEAR(route.waypoints.front().position.lat_deg, 34.8, 1e-12);
    EXPECT_NEAR(route.waypoints.back().position.lon_deg, -122.7, 1e-9);
    EXPECT_DOUBLE_EQ(*route.waypoints[5].rpm, r.legs[5].rpm);
    EXPECT_DOUBLE_EQ(*route.waypoints[5].fuel_t, r.legs[5].fuel_t);
    EXPECT_DOUBLE_EQ(*route.waypoints[5].speed_kn, r.legs[5].sog_kn);
    EXPECT_DOUBLE_EQ(*route.waypoints[5].eta_h, r.legs[5].start_h);
    EXPECT_FALSE(route.waypoints.back().fuel_t);
    EXPECT_NEAR(*route.waypoints.back().eta_h, r.eta_h, 1e-9);
    EXPECT_NEAR(*totalFuel_t(route), r.fuel_t, 1e-9);
    EXPECT_EQ(*route.waypoints.front().etaUtc, "2026-12-14T18:00:00Z");
    // 10.5 h after an 18:00 departure is 04:30 the next day.
    StrategyResult equator;
    equator.strategy = Strategy::FixedSpeed;
    Leg leg;
    leg.from = {0.0, 10.0};
    leg.to = {0.0, 13.0};
    leg.duration_h = 10.5;
    equator.legs.push_back(leg);
    const Route short_ = routeFromResult(equator, "r", "2026-12-14T18:00:00Z");
    EXPECT_EQ(*short_.waypoints[1].etaUtc, "2026-12-15T04:30:00Z");
    // A long east-west leg at 47N is a great circle; a meridian leg is a rhumb line too.
    EXPECT_EQ(route.waypoints[20].geometryToNext, LegLineType::Orthodrome);
    EXPECT_EQ(short_.waypoints[0].geometryToNext, LegLineType::Loxodrome);  // along the equator
}

TEST(RouteFromResult, RejectsEmptyResultsAndBadDepartureTimes)
{
    StrategyResult empty;
    empty.strategy = Strategy::FixedSpeed;
    EXPECT_THROW(routeFromResult(empty, "r", ""), InputError);
    EXPECT_THROW(routeFromResult(tokyoToSanFrancisco(), "r", "14/12/2026 18:00"), InputError);
    EXPECT_FALSE(routeFromResult(tokyoToSanFrancisco(), "r", "").waypoints[3].etaUtc);
}

TEST(ValidateRoute, NamesWhereAndWaypoint)
{
    Route route = routeFromResult(tokyoToSanFrancisco(), "r", "");
    route.waypoints[7].position.lat_deg = 91.0;
    try {
        validateRoute(route, "file 'x.rtz'");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("file 'x.rtz'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("waypoint 7"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("latitude"), std::string::npos) << e.what();
    }
    route.waypoints.resize(1);
    EXPECT_THROW(validateRoute(route, "x"), InputError);
}

TEST(RouteFormat, ParsesTheCliNames)
{
    const std::vector<RouteFormat> all = parseRouteFormats("rtz,gpx, geojson ,KML,csv,gpx");
    const std::vector<RouteFormat> expected = {RouteFormat::Rtz11, RouteFormat::Gpx, RouteFormat::GeoJson,
                                               RouteFormat::Kml, RouteFormat::Csv};
    EXPECT_EQ(all, expected);
    EXPECT_EQ(parseRouteFormat("rtz1.0"), RouteFormat::Rtz10);
    for (RouteFormat f : expected)
        EXPECT_EQ(parseRouteFormat(routeFormatName(f)), f);
    EXPECT_EQ(routeFormatExtension(RouteFormat::GeoJson), "geojson");
    EXPECT_EQ(routeFormatForPath("/a/b/route.GPX"), RouteFormat::Gpx);
    EXPECT_FALSE(routeFormatForPath("/a/b/route.shp"));
    try {
        parseRouteFormats("rtz,shp");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'shp'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("geojson"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parseRouteFormats("rtz,,gpx"), InputError);
}

TEST(AntimeridianSplit, EastboundCrossingInterpolatesTheLatitude)
{
    const auto parts = splitAtAntimeridian({{40.0, 170.0}, {50.0, -170.0}, {50.0, -160.0}});
    ASSERT_EQ(parts.size(), 2u);
    ASSERT_EQ(parts[0].size(), 2u);
    EXPECT_DOUBLE_EQ(parts[0][1].lon_deg, 180.0);
    EXPECT_DOUBLE_EQ(parts[0][1].lat_deg, 45.0);
    EXPECT_DOUBLE_EQ(parts[1][0].lon_deg, -180.0);
    EXPECT_DOUBLE_EQ(parts[1][0].lat_deg, 45.0);
    EXPECT_EQ(parts[1].size(), 3u);
    const auto joined = joinAntimeridianParts(parts);
    ASSERT_EQ(joined.size(), 4u);  // the crossing stays as one point on the line
    EXPECT_DOUBLE_EQ(joined[1].lon_deg, -180.0);
}

TEST(AntimeridianSplit, WestboundAndOnTheMeridianAndNoCrossing)
{
    const auto west = splitAtAntimeridian({{0.0, -175.0}, {10.0, 175.0}});
    ASSERT_EQ(west.size(), 2u);
    EXPECT_DOUBLE_EQ(west[0].back().lon_deg, -180.0);
    EXPECT_DOUBLE_EQ(west[1].front().lon_deg, 180.0);
    EXPECT_DOUBLE_EQ(west[0].back().lat_deg, 5.0);

    // A waypoint exactly on 180 is not doubled.
    const auto on = splitAtAntimeridian({{0.0, 179.0}, {1.0, 180.0}, {2.0, -179.0}});
    ASSERT_EQ(on.size(), 2u);
    EXPECT_EQ(on[0].size(), 2u);
    EXPECT_EQ(on[1].size(), 2u);
    EXPECT_DOUBLE_EQ(on[0].back().lat_deg, 1.0);

    EXPECT_EQ(splitAtAntimeridian({{0.0, 10.0}, {1.0, 20.0}, {2.0, 30.0}}).size(), 1u);
}

TEST(NumberText, LocaleFreeFixedTextAndStrictParsing)
{
    EXPECT_EQ(trimmedFixedText(140.2), "140.2");
    EXPECT_EQ(trimmedFixedText(-1e-10), "0");
    EXPECT_EQ(trimmedFixedText(12.0), "12");
    EXPECT_EQ(trimmedFixedText(1e300).size(), 301u);
    EXPECT_EQ(schemaLongitudeText(179.9999999999), "-180");
    EXPECT_EQ(schemaLongitudeText(180.0), "-180");
    EXPECT_EQ(schemaLongitudeText(-122.7), "-122.7");
    EXPECT_EQ(schemaLongitudeText(237.3), "-122.7");
    EXPECT_DOUBLE_EQ(*parseNumber(" +12.5 "), 12.5);
    EXPECT_DOUBLE_EQ(*parseNumber("-4e2"), -400.0);
    EXPECT_FALSE(parseNumber("12.5x"));
    EXPECT_FALSE(parseNumber("nan"));
    EXPECT_FALSE(parseNumber("inf"));
    EXPECT_FALSE(parseNumber(""));
    EXPECT_FALSE(parseNumber("1,5"));
}
