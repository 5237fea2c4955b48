#include "RouteTestSupport.h"

#include "routefiles/RouteReader.h"
#include "routefiles/RouteWriter.h"

#include <nlohmann/json.hpp>

using namespace passage::core;
using namespace passage::test;

namespace {

const std::vector<RouteFormat> kAllFormats = {RouteFormat::Rtz10, RouteFormat::Rtz11, RouteFormat::Gpx,
                                              RouteFormat::GeoJson, RouteFormat::Kml, RouteFormat::Csv};

Route pacificRoute(const std::string& departure)
{
    Route route = routeFromResult(tokyoToSanFrancisco(), "fixed-rpm", departure);
    route.ship = "MV Passage";
    return route;
}

int countOf(const std::string& text, const std::string& what)
{
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

} // namespace

TEST(RoundTrip, EveryFormatKeepsWaypointsAndScheduleAcross180)
{
    ScratchDir dir;
    for (const std::string departure : {"2026-12-14T18:00:00Z", ""}) {
        const Route route = pacificRoute(departure);
        // The test route must cross the antimeridian.
        bool crosses = false;
        for (std::size_t i = 0; i + 1 < route.waypoints.size(); ++i)
            crosses = crosses || (route.waypoints[i].position.lon_deg > 0 && route.waypoints[i + 1].position.lon_deg < 0
                                  && route.waypoints[i].position.lon_deg > 170);
        ASSERT_TRUE(crosses);
        for (RouteFormat format : kAllFormats) {
            const std::string file = dir.file("pacific." + routeFormatExtension(format));
            writeRoute(route, format, file);
            const Route back = readRoute(file);
            const std::string what = routeFormatName(format) + (departure.empty() ? " without" : " with") + " departure";
            expectSameRoute(route, back, true, what);
            EXPECT_EQ(back.departureTimeIso, departure) << what;
            if (format != RouteFormat::Csv) {  // a CSV table has no route-level fields
                EXPECT_EQ(back.name, route.name) << what;
                EXPECT_EQ(back.strategy, route.strategy) << what;
                EXPECT_EQ(back.ship, route.ship) << what;
            }
            for (std::size_t i = 0; i + 1 < route.waypoints.size(); ++i)
                EXPECT_EQ(back.waypoints[i].geometryToNext, route.waypoints[i].geometryToNext) << what << " leg " << i;
        }
    }
}

TEST(RoundTrip, GeoJsonSplitsTheLineAtTheAntimeridian)
{
    const Route route = pacificRoute("");
    const nlohmann::json doc = nlohmann::json::parse(geoJsonText(route));
    ASSERT_EQ(doc["features"].size(), route.waypoints.size() + 1);
    const nlohmann::json& line = doc["features"][0]["geometry"];
    ASSERT_EQ(line["type"], "MultiLineString");
    ASSERT_EQ(line["coordinates"].size(), 2u);
    const auto& west = line["coordinates"][0];
    const auto& east = line["coordinates"][1];
    EXPECT_DOUBLE_EQ(west.back()[0].get<double>(), 180.0);
    EXPECT_DOUBLE_EQ(east.front()[0].get<double>(), -180.0);
    EXPECT_DOUBLE_EQ(west.back()[1].get<double>(), east.front()[1].get<double>());
    // Every part stays on its side: no segment spans more than 180° of longitude.
    for (const auto& part : line["coordinates"])
        for (std::size_t i = 0; i + 1 < part.size(); ++i)
            EXPECT_LT(std::abs(part[i + 1][0].get<double>() - part[i][0].get<double>()), 180.0);
    EXPECT_EQ(west.size() + east.size(), route.waypoints.size() + 2);  // plus the crossing, twice
    const nlohmann::json& p7 = doc["features"][8]["properties"];
    EXPECT_EQ(p7["index"], 7);
    EXPECT_DOUBLE_EQ(p7["rpm"].get<double>(), *route.waypoints[7].rpm);
    EXPECT_DOUBLE_EQ(p7["fuel_t"].get<double>(), *route.waypoints[7].fuel_t);
}

TEST(RoundTrip, KmlSplitsTheLineToo)
{
    const std::string kml = kmlText(pacificRoute(""));
    EXPECT_EQ(countOf(kml, "<MultiGeometry>"), 1);
    EXPECT_EQ(countOf(kml, "<LineString>"), 2);
    EXPECT_EQ(countOf(kml, "<Point>"), 41);
}

TEST(RoundTrip, GdalReadsTheGpxGeoJsonAndKml)
{
    ASSERT_TRUE(haveTool("ogrinfo")) << "GDAL's ogrinfo is needed to check the files GIS tools read";
    ScratchDir dir;
    const Route route = pacificRoute("2026-12-14T18:00:00Z");
    struct Expect {
        RouteFormat format;
        std::vector<std::string> mustAppear;
    };
    const std::vector<Expect> cases = {
        {RouteFormat::Gpx, {"Layer name: routes", "Layer name: route_points", "Feature Count: 41", "Feature Count: 1"}},
        {RouteFormat::GeoJson, {"Layer name: fixed-rpm", "Feature Count: 42"}},
        {RouteFormat::Kml, {"Layer name: fixed-rpm", "Feature Count: 42"}},
    };
    for (const Expect& c : cases) {
        const std::string file = dir.file("gdal." + routeFormatExtension(c.format));
        writeRoute(route, c.format, file);
        const CommandResult info = runCommand("ogrinfo -ro -so -al " + quoted(file));
        EXPECT_EQ(info.exitCode, 0) << info.output;
        for (const std::string& s : c.mustAppear)
            EXPECT_NE(info.output.find(s), std::string::npos) << routeFormatName(c.format) << ": no '" << s << "' in\n"
                                                              << info.output;
        EXPECT_EQ(info.output.find("ERROR"), std::string::npos) << info.output;
    }
    // GDAL sees the GPX time and our extension values on the route points.
    const CommandResult points = runCommand("ogrinfo -ro -q --config GPX_USE_EXTENSIONS YES " + quoted(dir.file("gdal.gpx"))
                                            + " route_points -where 'route_point_id = 3'");
    EXPECT_NE(points.output.find("2026/12/"), std::string::npos) << points.output;
    EXPECT_NE(points.output.find("passage_rpm"), std::string::npos) << points.output;
}

TEST(RoundTrip, ExportResultWritesOneFilePerFormatNamedAfterTheStrategy)
{
    ASSERT_TRUE(haveTool("xmllint"));
    ScratchDir dir;
    ExportOptions options;
    options.departureTimeIso = "2026-12-14T18:00:00Z";
    options.shipName = "MV Passage";
    const StrategyResult plan = tokyoToSanFrancisco("great-circle-fixed-rpm");
    const std::vector<std::string> written =
        exportResult(plan, parseRouteFormats("rtz,gpx,geojson,kml,csv"), dir.path(), options);
    const std::vector<std::string> expected = {dir.file("great-circle-fixed-rpm.rtz"), dir.file("great-circle-fixed-rpm.gpx"),
                                               dir.file("great-circle-fixed-rpm.geojson"),
                                               dir.file("great-circle-fixed-rpm.kml"), dir.file("great-circle-fixed-rpm.csv")};
    EXPECT_EQ(written, expected);
    EXPECT_EQ(dir.entryCount(), 5u);  // no temporary files left
    const Route rtz = readRoute(expected[0]);
    const Route csv = readRoute(expected[4]);
    EXPECT_EQ(rtz.name, "great-circle-fixed-rpm");
    EXPECT_EQ(csv.waypoints.size(), 41u);           // analysis formats keep every leg
    EXPECT_LT(rtz.waypoints.size(), csv.waypoints.size());  // the bridge gets merged legs
    EXPECT_NEAR(*totalFuel_t(rtz), plan.fuel_t, 1e-3 * plan.fuel_t);
    EXPECT_NEAR(*rtz.waypoints.back().eta_h, plan.eta_h, 1e-6);
    const CommandResult check =
        runCommand("xmllint --noout --schema " + quoted(rtzSchema("1_1")) + " " + quoted(expected[0]));
    EXPECT_EQ(check.exitCode, 0) << check.output;
}

TEST(RoundTrip, GpxTracksAndTimesOnlyAreRead)
{
    ScratchDir dir;
    const std::string file = dir.file("track.gpx");
    writeText(file, R"(<?xml version="1.0"?>
<gpx version="1.1" creator="someone" xmlns="http://www.topografix.com/GPX/1/1">
  <trk><name>sailed</name>
    <trkseg>
      <trkpt lat="47.0" lon="179.5"><time>2026-12-14T18:00:00Z</time></trkpt>
      <trkpt lat="47.1" lon="-179.5"><time>2026-12-14T20:30:00Z</time></trkpt>
    </trkseg>
    <trkseg>
      <trkpt lat="47.2" lon="-178.0"><time>2026-12-15T00:00:00+01:00</time></trkpt>
    </trkseg>
  </trk>
</gpx>)");
    const Route route = readRoute(file);
    EXPECT_EQ(route.name, "sailed");
    ASSERT_EQ(route.waypoints.size(), 3u);
    EXPECT_DOUBLE_EQ(route.waypoints[1].position.lon_deg, -179.5);
    EXPECT_EQ(route.departureTimeIso, "2026-12-14T18:00:00Z");
    EXPECT_DOUBLE_EQ(*route.waypoints[1].eta_h, 2.5);
    EXPECT_DOUBLE_EQ(*route.waypoints[2].eta_h, 5.0);
    EXPECT_EQ(*route.waypoints[2].etaUtc, "2026-12-14T23:00:00Z");
}

TEST(RoundTrip, ForeignCsvAndLineOnlyGeoJsonAreRead)
{
    ScratchDir dir;
    const std::string csv = dir.file("foreign.csv");
    writeText(csv, "Name,Latitude,Longitude\r\n\"Start, Tokyo\",34.8,140.2\r\n\"Mid \"\"Pacific\"\"\",47.5,180\r\nEnd,37.75,-122.7\r\n");
    const Route fromCsv = readRoute(csv);
    ASSERT_EQ(fromCsv.waypoints.size(), 3u);
    EXPECT_EQ(fromCsv.waypoints[0].name, "Start, Tokyo");
    EXPECT_EQ(fromCsv.waypoints[1].name, "Mid \"Pacific\"");
    EXPECT_DOUBLE_EQ(fromCsv.waypoints[1].position.lon_deg, -180.0);
    EXPECT_EQ(fromCsv.name, "foreign");

    const std::string geojson = dir.file("line.geojson");
    writeText(geojson, R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"name":"split"},
      "geometry":{"type":"MultiLineString","coordinates":[[[170,40],[180,45]],[[-180,45],[-170,50],[-160,50]]]}}]})");
    const Route fromLine = readRoute(geojson);
    EXPECT_EQ(fromLine.name, "split");
    ASSERT_EQ(fromLine.waypoints.size(), 4u);
    EXPECT_DOUBLE_EQ(fromLine.waypoints[1].position.lon_deg, -180.0);
    EXPECT_DOUBLE_EQ(fromLine.waypoints[1].position.lat_deg, 45.0);
    EXPECT_DOUBLE_EQ(fromLine.waypoints[3].position.lon_deg, -160.0);
}

TEST(RoundTrip, OldGoogleKmlNamespaceIsRead)
{
    const Route route = routeFromText(R"(<kml xmlns="http://earth.google.com/kml/2.1"><Document><name>old</name>
      <Placemark><LineString><coordinates>139.8,35.4,0 140.2,34.8,0 150,40</coordinates></LineString></Placemark>
      </Document></kml>)", RouteFormat::Kml, "old.kml");
    EXPECT_EQ(route.name, "old");
    ASSERT_EQ(route.waypoints.size(), 3u);
    EXPECT_DOUBLE_EQ(route.waypoints[1].position.lat_deg, 34.8);
    EXPECT_DOUBLE_EQ(route.waypoints[2].position.lon_deg, 150.0);
}
