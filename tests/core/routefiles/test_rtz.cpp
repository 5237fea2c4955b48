#include "RouteTestSupport.h"

#include "util/UtcTime.h"
#include "routefiles/RouteReader.h"
#include "routefiles/RouteWriter.h"
#include "routefiles/WaypointReduction.h"
#include "util/Error.h"

using namespace passage::core;
using namespace passage::test;

namespace {

const char* const kPassageNs = "urn:passage:route-extension:1";

CommandResult validateRtz(const std::string& file, const std::string& version)
{
    return runCommand("xmllint --noout --schema " + quoted(rtzSchema(version)) + " " + quoted(file));
}

/// One XPath value of a file, read by xmllint (an independent XML parser's
/// view). The expression must not contain single quotes (shell quoting).
std::string xpath(const std::string& file, const std::string& expression)
{
    std::string value = runCommand("xmllint --xpath " + quoted(expression) + " " + quoted(file)).output;
    while (!value.empty() && (value.back() == '\n' || value.back() == '\r'))
        value.pop_back();
    return value;
}

std::string rtzVersionOf(const std::string& text)
{
    const std::string key = "http://www.cirm.org/RTZ/1/";
    const std::size_t at = text.find(key);
    return at == std::string::npos ? "" : "1_" + text.substr(at + key.size(), 1);
}

std::vector<std::string> sampleFiles()
{
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(routeDataDir() + "/rtz/samples"))
        if (entry.path().extension() == ".rtz")
            files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

/// Routes that stress the writer: the 40-leg trans-Pacific plan with and
/// without a departure time, its bridge version, and a waypoint exactly on
/// 180° with XML-special characters in its names.
std::vector<Route> routesToWrite()
{
    const StrategyResult plan = tokyoToSanFrancisco();
    Route withTime = routeFromResult(plan, "fixed-rpm", "2026-12-14T18:00:00Z");
    withTime.ship = "MV Test <7000 TEU> & \"friends\"";
    Route onMeridian = routeFromResult(resultAlong({{50.0, 179.0}, {50.5, 180.0}, {51.0, -179.0}},
                                                   [](std::size_t) { return 75.0; }, "fixed-speed"),
                                       "A & B <on 180>", "");
    onMeridian.waypoints[1].name = "180° 'exactly'";
    return {withTime, routeFromResult(plan, "no-time", ""), reduceWaypoints(withTime), onMeridian};
}

} // namespace

TEST(RtzWriter, EveryWriteValidatesAgainstTheOfficialSchema)
{
    ASSERT_TRUE(haveTool("xmllint")) << "xmllint is needed to check RTZ output against the IEC schema";
    ScratchDir dir;
    int n = 0;
    for (const Route& route : routesToWrite()) {
        for (const auto& [format, version] : {std::pair{RouteFormat::Rtz10, "1_0"}, std::pair{RouteFormat::Rtz11, "1_1"},
                                              std::pair{RouteFormat::Rtz12, "1_2"}}) {
            const std::string file = dir.file("route" + std::to_string(n++) + ".rtz");
            writeRoute(route, format, file);
            const CommandResult check = validateRtz(file, version);
            EXPECT_EQ(check.exitCode, 0) << file << " (" << route.name << ", RTZ " << version << "):\n"
                                         << check.output << "\n" << readText(file);
        }
    }
}

TEST(RtzWriter, LongitudeOf180IsWrittenAsMinus180)
{
    ScratchDir dir;
    const std::string file = dir.file("meridian.rtz");
    writeRoute(routesToWrite().back(), RouteFormat::Rtz11, file);
    const std::string text = readText(file);
    EXPECT_NE(text.find("lon=\"-180\""), std::string::npos) << text;
    EXPECT_EQ(text.find("lon=\"180\""), std::string::npos) << text;
}

TEST(RtzWriter, ScheduleLegsAndExtensionsHoldThePlan)
{
    ASSERT_TRUE(haveTool("xmllint"));
    ScratchDir dir;
    const StrategyResult plan = tokyoToSanFrancisco();
    const Route route = routeFromResult(plan, "fixed-rpm", "2026-12-14T18:00:00Z");
    for (RouteFormat format : {RouteFormat::Rtz10, RouteFormat::Rtz11}) {
        const std::string file = dir.file(routeFormatName(format) + ".rtz");
        writeRoute(route, format, file);
        const std::string se = format == RouteFormat::Rtz10 ? "sheduleElement" : "scheduleElement";
        // Waypoint id 3 ends leg 2: RTZ puts leg data on the waypoint at its end.
        EXPECT_EQ(xpath(file, "string(//*[local-name()=\"waypoint\"][@id=\"3\"]/*[local-name()=\"leg\"]/@geometryType)"),
                  "Orthodrome");
        EXPECT_NEAR(std::stod(xpath(file, "string(//*[local-name()=\"" + se + "\"][@waypointId=\"3\"]/@speed)")),
                    plan.legs[2].sog_kn, 1e-6);
        const double eta3_s = parseUtcTime("2026-12-14T18:00:00Z")->epochSeconds() + plan.legs[3].start_h * 3600.0;
        EXPECT_EQ(xpath(file, "string(//*[local-name()=\"" + se + "\"][@waypointId=\"3\"]/@eta)"), formatUtcTime(UtcTime::fromEpochSeconds(eta3_s)));
        EXPECT_EQ(xpath(file, "string(//*[local-name()=\"" + se + "\"][@waypointId=\"0\"]/@etd)"), "2026-12-14T18:00:00Z");
        const std::string leg = "//*[local-name()=\"waypoint\"][@id=\"3\"]//*[local-name()=\"leg\" and namespace-uri()=\""
                                + std::string(kPassageNs) + "\"]";
        EXPECT_NEAR(std::stod(xpath(file, "string(" + leg + "/@rpm)")), plan.legs[2].rpm, 1e-9);
        EXPECT_NEAR(std::stod(xpath(file, "string(" + leg + "/@fuel_t)")), plan.legs[2].fuel_t, 1e-8);
        EXPECT_EQ(xpath(file, "string(/*/*[local-name()=\"routeInfo\"]/@optimizationMethod)"), "fixed-rpm");
    }
}

TEST(RtzReader, KnownSamplesReadAsTheyAre)
{
    const std::string samples = routeDataDir() + "/rtz/samples/";
    const Route r10 = readRoute(samples + "MandatoryElementsRtzSchema10/RTZ1.0MandatoryElementsAndAttributes.rtz");
    ASSERT_EQ(r10.waypoints.size(), 6u);
    EXPECT_EQ(r10.name, "RTZ1.0MandatoryElementsAndAttributes");
    EXPECT_DOUBLE_EQ(r10.waypoints[0].position.lat_deg, 34.25855);
    EXPECT_DOUBLE_EQ(r10.waypoints[0].position.lon_deg, 137.17881667);
    EXPECT_DOUBLE_EQ(r10.waypoints[1].position.lon_deg, -158.686186);
    EXPECT_DOUBLE_EQ(r10.waypoints[5].position.lat_deg, 44.55386667);
    EXPECT_DOUBLE_EQ(r10.waypoints[5].position.lon_deg, -56.39596667);

    const Route r11 = readRoute(samples + "RTZ11AllOptionalElements/RTZ1.1AllOptionalElementsAndAttributes.rtz");
    ASSERT_EQ(r11.waypoints.size(), 6u);
    EXPECT_EQ(r11.ship, "HMS Liverpool");
    EXPECT_EQ(r11.strategy, "Simulated Annealing");
    EXPECT_EQ(r11.waypoints[0].name, "Hitachi LNG Terminal");
    EXPECT_EQ(r11.waypoints[5].name, "Los Angeles Pilots");
    EXPECT_EQ(r11.departureTimeIso, "2020-02-18T00:00:00Z");
    EXPECT_EQ(*r11.waypoints[2].etaUtc, "2020-02-25T17:36:25Z");
    EXPECT_NEAR(*r11.waypoints[2].eta_h, 7 * 24 + 17 + 36 / 60.0 + 25 / 3600.0, 1e-9);
    // Speeds come from the manual schedule (the calculated one has none).
    EXPECT_DOUBLE_EQ(*r11.waypoints[1].speed_kn, 20.0);
    // defaultWaypoint says Orthodrome; the waypoint "Pilots" ends a Loxodrome leg.
    EXPECT_EQ(r11.waypoints[0].geometryToNext, LegLineType::Loxodrome);
    EXPECT_EQ(r11.waypoints[1].geometryToNext, LegLineType::Orthodrome);
    EXPECT_DOUBLE_EQ(*r11.waypoints[1].speedMin_kn, 15.0);
}

TEST(RtzReader, EverySchemaValidSampleImportsAndRoundTrips)
{
    ASSERT_TRUE(haveTool("xmllint"));
    ScratchDir dir;
    int imported = 0, invalid = 0;
    for (const std::string& sample : sampleFiles()) {
        const std::string version = rtzVersionOf(readText(sample));
        ASSERT_FALSE(version.empty()) << sample;
        if (validateRtz(sample, version).exitCode != 0) {
            // Deliberately broken samples: an InputError or a route, never a crash.
            ++invalid;
            try {
                readRoute(sample);
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find(sample), std::string::npos) << e.what();
            }
            continue;
        }
        if (sample.find("DuplicateWaypointIdError") != std::string::npos) {
            // Valid to the XSD, yet two waypoints share id 11: which one a
            // schedule means is undefined, so passage refuses it.
            try {
                readRoute(sample);
                ADD_FAILURE() << "duplicate ids accepted in " << sample;
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find("used twice"), std::string::npos) << e.what();
            }
            continue;
        }
        const Route original = readRoute(sample);
        EXPECT_GE(original.waypoints.size(), 2u) << sample;
        for (RouteFormat format : {RouteFormat::Rtz10, RouteFormat::Rtz11}) {
            const std::string copy = dir.file("copy" + std::to_string(imported) + routeFormatName(format) + ".rtz");
            writeRoute(original, format, copy);
            EXPECT_EQ(validateRtz(copy, format == RouteFormat::Rtz10 ? "1_0" : "1_1").exitCode, 0) << sample;
            const Route back = readRoute(copy);
            EXPECT_EQ(back.name, original.name) << sample;
            expectSameRoute(original, back, true, sample + " via " + routeFormatName(format));
        }
        ++imported;
    }
    // 15 of the 25 samples validate; DuplicateWaypointIdError is one of them.
    EXPECT_EQ(imported, 14);
    EXPECT_EQ(invalid, 10);
}

TEST(RtzReader, PassageWritesReadBackWithEveryValue)
{
    ScratchDir dir;
    for (const Route& route : routesToWrite()) {
        for (RouteFormat format : {RouteFormat::Rtz10, RouteFormat::Rtz11}) {
            const std::string file = dir.file("back.rtz");
            writeRoute(route, format, file);
            const Route back = readRoute(file);
            EXPECT_EQ(back.name, route.name);
            EXPECT_EQ(back.strategy, route.strategy);
            EXPECT_EQ(back.ship, route.ship);
            EXPECT_EQ(back.departureTimeIso, route.departureTimeIso);
            EXPECT_EQ(back.provenance, route.provenance);
            expectSameRoute(route, back, true, route.name + " " + routeFormatName(format));
            for (std::size_t i = 0; i + 1 < route.waypoints.size(); ++i) {
                EXPECT_EQ(back.waypoints[i].geometryToNext, route.waypoints[i].geometryToNext) << i;
                expectOptionalNear(route.waypoints[i].speedMin_kn, back.waypoints[i].speedMin_kn, 1e-6, "speedMin");
                expectOptionalNear(route.waypoints[i].speedMax_kn, back.waypoints[i].speedMax_kn, 1e-6, "speedMax");
            }
        }
    }
}

TEST(RtzReader, RtzpPackagesGiveTheRouteInside)
{
    const std::string samples = routeDataDir() + "/rtz/samples/Rtzp/";
    for (const auto& [package, loose] :
         {std::pair{"Basic/defaultwaypoint.rtzp", "Basic/DefaultWaypoint.rtz"},
          std::pair{"WithAttachments/rtzp_with_attachments.rtzp", "WithAttachments/source/rtzp_with_attachments.rtz"}}) {
        const Route fromPackage = readRoute(samples + package);
        const Route fromFile = readRoute(samples + loose);
        EXPECT_GE(fromPackage.waypoints.size(), 2u) << package;
        EXPECT_EQ(fromPackage.name, fromFile.name) << package;
        expectSameRoute(fromFile, fromPackage, true, package);
    }
    ScratchDir dir;
    const std::string notZip = dir.file("fake.rtzp");
    writeText(notZip, "<route/>");
    try {
        readRoute(notZip);
        ADD_FAILURE() << "read a non-ZIP .rtzp";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(notZip), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("ZIP"), std::string::npos) << e.what();
    }
}
