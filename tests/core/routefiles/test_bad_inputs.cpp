#include "RouteTestSupport.h"

#include "routefiles/RouteReader.h"
#include "routefiles/RouteWriter.h"
#include "util/Error.h"

using namespace passage::core;
using namespace passage::test;

namespace {

/// The InputError message reading `file` gives; fails the test when there is none.
std::string readError(const std::string& file)
{
    try {
        readRoute(file);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for " << file;
    return {};
}

void expectMentions(const std::string& message, const std::vector<std::string>& parts)
{
    for (const std::string& p : parts)
        EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

const char* kRtzHead = R"(<?xml version="1.0" encoding="UTF-8"?>
<route xmlns="http://www.cirm.org/RTZ/1/1" version="1.1">
  <routeInfo routeName="bad"/>
  <waypoints>
)";

std::string rtzWith(const std::string& waypoints)
{
    return std::string(kRtzHead) + waypoints + "  </waypoints>\n</route>\n";
}

const char* kGpxHead = R"(<?xml version="1.0"?>
<gpx version="1.1" creator="t" xmlns="http://www.topografix.com/GPX/1/1">
  <rte>
)";

} // namespace

TEST(BadInputs, MissingAndEmptyFilesInEveryFormat)
{
    ScratchDir dir;
    expectMentions(readError(dir.file("nowhere.rtz")), {"nowhere.rtz", "does not exist"});
    for (const char* ext : {"rtz", "gpx", "geojson", "kml", "csv"}) {
        const std::string file = dir.file(std::string("empty.") + ext);
        writeText(file, "  \n");
        expectMentions(readError(file), {file, "empty"});
    }
    expectMentions(readError(dir.file("route.shp")), {"route.shp", "extension"});
}

TEST(BadInputs, MalformedXmlGivesTheLine)
{
    ScratchDir dir;
    const std::string rtz = dir.file("broken.rtz");
    writeText(rtz, rtzWith("    <waypoint id=\"0\"><position lat=\"1\" lon=\"2\"/>\n    </waypont>\n"));
    expectMentions(readError(rtz), {rtz, "line 6", "malformed XML"});

    const std::string gpx = dir.file("broken.gpx");
    writeText(gpx, std::string(kGpxHead) + "    <rtept lat=\"1\" lon=\"2\">\n  </rte>\n</gpx>\n");
    expectMentions(readError(gpx), {gpx, "line 5", "malformed XML"});

    const std::string kml = dir.file("broken.kml");
    writeText(kml, "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>a & b</name>\n</Document></kml>");
    expectMentions(readError(kml), {kml, "line 3", "malformed XML"});

    const std::string json = dir.file("broken.geojson");
    writeText(json, "{\"type\": \"FeatureCollection\",\n \"features\": [\n  {\"type\": \"Feature\",, }\n]}");
    expectMentions(readError(json), {json, "line 3", "malformed JSON"});
}

TEST(BadInputs, WrongNamespaceOrRootElement)
{
    ScratchDir dir;
    const std::string wrongNs = dir.file("ns.rtz");
    std::string text = rtzWith("    <waypoint id=\"0\"><position lat=\"1\" lon=\"2\"/></waypoint>\n"
                               "    <waypoint id=\"1\"><position lat=\"1\" lon=\"3\"/></waypoint>\n");
    text.replace(text.find("RTZ/1/1"), 7, "RTZ/9/9");
    writeText(wrongNs, text);
    expectMentions(readError(wrongNs), {wrongNs, "line 2", "namespace", "http://www.cirm.org/RTZ/9/9", "RTZ/1/0"});

    const std::string noNs = dir.file("nons.rtz");
    writeText(noNs, "<route version=\"1.1\"><routeInfo routeName=\"x\"/><waypoints/></route>");
    expectMentions(readError(noNs), {noNs, "namespace"});

    const std::string gpxAsRtz = dir.file("gpx.rtz");
    writeText(gpxAsRtz, std::string(kGpxHead) + "  </rte>\n</gpx>\n");
    expectMentions(readError(gpxAsRtz), {gpxAsRtz, "<gpx>", "expected <route>"});

    const std::string gpxNs = dir.file("ns.gpx");
    writeText(gpxNs, "<gpx version=\"1.1\" xmlns=\"http://example.com/gpx\"><rte/></gpx>");
    expectMentions(readError(gpxNs), {gpxNs, "namespace"});
}

TEST(BadInputs, FewerThanTwoWaypointsInEveryFormat)
{
    ScratchDir dir;
    const std::map<std::string, std::string> oneWaypoint = {
        {"one.rtz", rtzWith("    <waypoint id=\"0\"><position lat=\"1\" lon=\"2\"/></waypoint>\n")},
        {"one.gpx", std::string(kGpxHead) + "    <rtept lat=\"1\" lon=\"2\"/>\n  </rte>\n</gpx>\n"},
        {"one.geojson", R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{},
                           "geometry":{"type":"Point","coordinates":[2,1]}}]})"},
        {"one.kml", R"(<kml xmlns="http://www.opengis.net/kml/2.2"><Document><Placemark><name>a</name>
                       <Point><coordinates>2,1</coordinates></Point></Placemark></Document></kml>)"},
        {"one.csv", "lat_deg,lon_deg\n1,2\n"},
    };
    for (const auto& [name, text] : oneWaypoint) {
        const std::string file = dir.file(name);
        writeText(file, text);
        expectMentions(readError(file), {file, "1 waypoint(s)", "at least 2"});
    }
}

TEST(BadInputs, PositionsOutOfRangeNameTheWaypointAndPlace)
{
    ScratchDir dir;
    const std::string lat = dir.file("lat.rtz");
    writeText(lat, rtzWith("    <waypoint id=\"7\"><position lat=\"1\" lon=\"2\"/></waypoint>\n"
                           "    <waypoint id=\"8\">\n      <position lat=\"95\" lon=\"3\"/></waypoint>\n"));
    expectMentions(readError(lat), {lat, "line 7", "waypoint 1 (id 8)", "latitude", "-90..90"});

    const std::string lon = dir.file("lon.gpx");
    writeText(lon, std::string(kGpxHead) + "    <rtept lat=\"1\" lon=\"2\"/>\n    <rtept lat=\"1\" lon=\"200\"/>\n"
                   "  </rte>\n</gpx>\n");
    expectMentions(readError(lon), {lon, "line 5", "<rtept> 1", "longitude", "-180..180"});

    const std::string json = dir.file("lon.geojson");
    writeText(json, R"({"type":"Feature","properties":{},"geometry":{"type":"LineString","coordinates":[[2,1],[-181,1]]}})");
    expectMentions(readError(json), {json, "position 1", "longitude"});

    const std::string csv = dir.file("lat.csv");
    writeText(csv, "name,lat_deg,lon_deg\na,1,2\nb,-90.5,2\n");
    expectMentions(readError(csv), {csv, "line 3", "waypoint 1", "latitude"});

    const std::string kml = dir.file("lat.kml");
    writeText(kml, "<kml xmlns=\"http://www.opengis.net/kml/2.2\"><Document>\n<Placemark><Point><coordinates>2,1</coordinates>"
                   "</Point></Placemark>\n<Placemark><Point><coordinates>2,100</coordinates></Point></Placemark>\n"
                   "</Document></kml>");
    expectMentions(readError(kml), {kml, "line 3", "Placemark 1", "latitude"});
}

TEST(BadInputs, BadValuesSayWhatWasExpected)
{
    ScratchDir dir;
    const std::string speed = dir.file("speed.rtz");
    writeText(speed, rtzWith("    <waypoint id=\"0\"><position lat=\"1\" lon=\"2\"/></waypoint>\n"
                             "    <waypoint id=\"1\"><position lat=\"1\" lon=\"north\"/></waypoint>\n"));
    expectMentions(readError(speed), {speed, "line 6", "'lon'", "'north'", "expected a number"});

    const std::string geometry = dir.file("geometry.rtz");
    writeText(geometry, rtzWith("    <waypoint id=\"0\"><position lat=\"1\" lon=\"2\"/></waypoint>\n"
                                "    <waypoint id=\"1\"><position lat=\"1\" lon=\"3\"/><leg geometryType=\"GreatCircle\"/>"
                                "</waypoint>\n"));
    expectMentions(readError(geometry), {geometry, "GreatCircle", "Loxodrome or Orthodrome"});

    const std::string csvNumber = dir.file("rpm.csv");
    writeText(csvNumber, "lat_deg,lon_deg,rpm\n1,2,70\n1,3,fast\n");
    expectMentions(readError(csvNumber), {csvNumber, "line 3", "'rpm'", "'fast'"});

    const std::string csvHeader = dir.file("header.csv");
    writeText(csvHeader, "x,y\n1,2\n3,4\n");
    expectMentions(readError(csvHeader), {csvHeader, "line 1", "latitude"});

    const std::string jsonType = dir.file("type.geojson");
    writeText(jsonType, R"({"type":"Feature","properties":{},"geometry":{"type":5,"coordinates":[]}})");
    expectMentions(readError(jsonType), {jsonType});
    const std::string jsonCoord = dir.file("coord.geojson");
    writeText(jsonCoord, R"({"type":"LineString","coordinates":[[2,1],["east",1]]})");
    expectMentions(readError(jsonCoord), {jsonCoord, "position 1", "expected a position [lon, lat]"});

    const std::string gpxTime = dir.file("time.gpx");
    writeText(gpxTime, std::string(kGpxHead) + "    <rtept lat=\"1\" lon=\"2\"><time>noon</time></rtept>\n"
                       "    <rtept lat=\"1\" lon=\"3\"/>\n  </rte>\n</gpx>\n");
    expectMentions(readError(gpxTime), {gpxTime, "line 4", "'noon'", "ISO 8601"});
}

TEST(AtomicWrites, AFailedWriteLeavesNoFile)
{
    ScratchDir dir;
    const Route good = routeFromResult(tokyoToSanFrancisco(), "fixed-rpm", "");
    Route single = good;
    single.waypoints.resize(1);
    Route outOfRange = good;
    outOfRange.waypoints[3].position.lat_deg = 123.0;
    for (RouteFormat format : {RouteFormat::Rtz10, RouteFormat::Rtz11, RouteFormat::Gpx, RouteFormat::GeoJson,
                               RouteFormat::Kml, RouteFormat::Csv}) {
        const std::string ext = routeFormatExtension(format);
        const std::string missingDir = dir.file("no-such-dir/route." + ext);
        try {
            writeRoute(good, format, missingDir);
            ADD_FAILURE() << "wrote into a missing directory";
        } catch (const InputError& e) {
            expectMentions(e.what(), {missingDir});
        }
        try {
            writeRoute(single, format, dir.file("single." + ext));
            ADD_FAILURE() << "wrote a one-waypoint route";
        } catch (const InputError& e) {
            expectMentions(e.what(), {dir.file("single." + ext), "at least 2"});
        }
        EXPECT_THROW(writeRoute(outOfRange, format, dir.file("range." + ext)), InputError);
        EXPECT_EQ(dir.entryCount(), 0u) << routeFormatName(format);
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("no-such-dir")));
}

TEST(AtomicWrites, AFailedWriteKeepsTheOldFile)
{
    ScratchDir dir;
    const std::string file = dir.file("route.gpx");
    const Route good = routeFromResult(tokyoToSanFrancisco(), "fixed-rpm", "");
    writeRoute(good, RouteFormat::Gpx, file);
    const std::string before = readText(file);
    Route single = good;
    single.waypoints.resize(1);
    EXPECT_THROW(writeRoute(single, RouteFormat::Gpx, file), InputError);
    EXPECT_EQ(readText(file), before);
    EXPECT_EQ(dir.entryCount(), 1u);
}

TEST(AtomicWrites, ExportResultWritesNothingWhenItCannotWriteEverything)
{
    ScratchDir dir;
    const StrategyResult plan = tokyoToSanFrancisco();
    EXPECT_THROW(exportResult(plan, {RouteFormat::Gpx, RouteFormat::Rtz10, RouteFormat::Rtz11}, dir.path()), InputError);
    StrategyResult infeasible;
    infeasible.strategy = Strategy::FixedSpeed;
    infeasible.infeasibleReason = "time limit";
    EXPECT_THROW(exportResult(infeasible, {RouteFormat::Gpx}, dir.path()), InputError);
    ExportOptions badTime;
    badTime.departureTimeIso = "next Tuesday";
    EXPECT_THROW(exportResult(plan, {RouteFormat::Csv}, dir.path(), badTime), InputError);
    EXPECT_EQ(dir.entryCount(), 0u);
    try {
        exportResult(plan, {RouteFormat::Kml}, dir.file("missing"));
        ADD_FAILURE() << "exported into a missing directory";
    } catch (const InputError& e) {
        expectMentions(e.what(), {dir.file("missing/fixed-rpm.kml")});
    }
}

// Names reach the plan's JSON and the map, which take UTF-8 only. A CSV is
// bytes without a declared encoding, so a Latin-1 export is refused by line
// and column; an XML file says its encoding, so libxml2 converts a declared
// ISO-8859-1 and refuses bytes that contradict the declaration.
TEST(BadInputs, TextThatIsNotUtf8IsRefusedOrConvertedAsItsFormatSays)
{
    ScratchDir dir;
    const std::string csv = dir.file("latin1.csv");
    writeText(csv, "name,lat_deg,lon_deg\nOslo,59.9,10.7\n\xC5lesund,62.5,6.1\n");
    expectMentions(readError(csv), {csv, "line 3, column 1", "byte 0xC5", "not UTF-8", "CSV UTF-8"});

    const std::string utf8Csv = dir.file("utf8.csv");
    writeText(utf8Csv, "name,lat_deg,lon_deg\nOslo,59.9,10.7\n\xC3\x85lesund,62.5,6.1\n");
    EXPECT_EQ(readRoute(utf8Csv).waypoints.at(1).name, "\xC3\x85lesund");

    const std::string rtz = dir.file("latin1.rtz");
    writeText(rtz, rtzWith("    <waypoint id=\"0\" name=\"Oslo\"><position lat=\"59.9\" lon=\"10.7\"/></waypoint>\n"
                           "    <waypoint id=\"1\" name=\"\xC5lesund\"><position lat=\"62.5\" lon=\"6.1\"/></waypoint>\n"));
    expectMentions(readError(rtz), {rtz, "line 6", "malformed XML"});

    const std::string gpx = dir.file("declared-latin1.gpx");
    writeText(gpx, "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
                   "<gpx version=\"1.1\" creator=\"t\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n  <rte>\n"
                   "    <rtept lat=\"59.9\" lon=\"10.7\"><name>Oslo</name></rtept>\n"
                   "    <rtept lat=\"62.5\" lon=\"6.1\"><name>\xC5lesund</name></rtept>\n  </rte>\n</gpx>\n");
    EXPECT_EQ(readRoute(gpx).waypoints.at(1).name, "\xC3\x85lesund");
}
