// passage-cli against inputs built to crash or stall it: deep nesting,
// numbers beyond a double, a plan of years, ZIP bombs. Each is refused with
// exit 2, naming the input and the limit, before the work starts.
#include "support/CliRun.h"
#include "support/SyntheticForecast.h"

#include <cpl_vsi.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

namespace {

using passage::test::CliRun;

CliRun run(const std::string& args) { return passage::test::runCli(args); }

std::string writeText(const std::string& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

std::string repeated(const std::string& s, int n)
{
    std::string out;
    for (int i = 0; i < n; ++i)
        out += s;
    return out;
}

/// An .rtzp (ZIP) holding one entry, written through GDAL's /vsizip/.
void writeRtzp(const std::string& path, const std::string& entry, const std::string& contents)
{
    VSILFILE* f = VSIFOpenL(("/vsizip/{" + path + "}/" + entry).c_str(), "wb");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(VSIFWriteL(contents.data(), 1, contents.size(), f), contents.size());
    VSIFCloseL(f);
}

void expectRefused(const CliRun& r, std::initializer_list<std::string> mentions)
{
    EXPECT_EQ(r.status, 2) << r.output;
    for (const std::string& m : mentions)
        EXPECT_NE(r.output.find(m), std::string::npos) << "expected '" << m << "' in: " << r.output.substr(0, 2000);
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output.substr(0, 2000);
}

} // namespace

TEST(BadInputLimits, DeepGeoJsonCoordinatesAreRefusedNotACrash)
{
    const std::string dir = passage::test::scratchDirectory("badinput_deep_geojson");
    // 100 000 levels crashed evaluate (a recursive copy of the document).
    const std::string deep = repeated("[", 100000) + "1" + repeated("]", 100000);
    const std::string route =
        writeText(dir + "/deep.geojson", "{\"type\": \"LineString\", \"coordinates\": " + deep + "}");
    expectRefused(run("evaluate " + route + " --quiet"), {route, "nested deeper than 64", "coordinates"});
}

TEST(BadInputLimits, JsonOneLevelPastTheLimitIsRefusedAndAtItIsRead)
{
    const std::string dir = passage::test::scratchDirectory("badinput_depth_edge");
    // Voyage "departure.name" at depth 2 holding arrays: 62 more levels make
    // 64 (accepted, then refused as not a string); 63 make 65 (over the limit).
    const auto voyageWithNameDepth = [&](int arrays) {
        return writeText(dir + "/v" + std::to_string(arrays) + ".json",
                         "{\"departure\": {\"name\": " + repeated("[", arrays) + repeated("]", arrays) + "}}");
    };
    const CliRun atLimit = run("plan --quiet " + voyageWithNameDepth(62));
    EXPECT_EQ(atLimit.status, 2) << atLimit.output;
    EXPECT_EQ(atLimit.output.find("nested deeper"), std::string::npos) << atLimit.output;
    expectRefused(run("plan --quiet " + voyageWithNameDepth(63)), {"nested deeper than 64", "departure.name"});
}

TEST(BadInputLimits, DeepSetValueAndDeepEnvironmentVariablesAreRefused)
{
    const std::string dir = passage::test::scratchDirectory("badinput_deep_set");
    const std::string deepObject = repeated("{\"a\":", 5000) + "1" + repeated("}", 5000);
    expectRefused(run("plan --quiet --set 'departure.name=" + deepObject + "'"),
                  {"--set 'departure.name'", "nested deeper than 64"});
    const std::string voyage = writeText(
        dir + "/voyage.json", "{\"environment\": {\"source\": \"files\", \"variables\": " + deepObject + "}}");
    expectRefused(run("plan --quiet " + voyage), {voyage, "environment.variables", "nested deeper than 64"});
}

TEST(BadInputLimits, NumbersBeyondADoubleNameTheKey)
{
    const std::string dir = passage::test::scratchDirectory("badinput_1e400");
    const std::string voyage = writeText(dir + "/voyage.json", "{\"grid\": {\"lateral_spacing_nm\": 1e400}}");
    expectRefused(run("plan --quiet " + voyage), {voyage, "grid.lateral_spacing_nm", "out of range for a double"});
    // 400 digits without an exponent overflow too.
    expectRefused(run("plan --quiet --set time_limit_h=1" + std::string(400, '0')),
                  {"--set 'time_limit_h'", "out of range for a double"});
    const std::string route = writeText(dir + "/r.geojson",
                                        "{\"type\": \"LineString\", \"coordinates\": [[140, 30], [150, 1e400]]}");
    expectRefused(run("evaluate " + route + " --quiet"), {route, "coordinates[1][1]", "out of range"});
}

TEST(BadInputLimits, ShipPresetThatIsNotANameIsBadInput)
{
    expectRefused(run("plan --quiet --set ship.preset=5"), {"ship.preset", "expected a preset name", "got 5"});
}

TEST(BadInputLimits, DeepXmlIsRefusedAtLibxmlsLimit)
{
    const std::string dir = passage::test::scratchDirectory("badinput_deep_xml");
    const std::string gpx = writeText(dir + "/deep.gpx", "<?xml version=\"1.0\"?><gpx version=\"1.1\" "
                                                         "xmlns=\"http://www.topografix.com/GPX/1/1\">" +
                                                             repeated("<a>", 300) + repeated("</a>", 300) + "</gpx>");
    expectRefused(run("evaluate " + gpx + " --quiet"), {gpx, "line 1", "nested deeper than 256"});
}

TEST(BadInputLimits, APlanOfYearsIsRefusedAtOnceWithItsFigure)
{
    // Every grid setting inside its own range, together 2000 stages ×
    // (2·500 + 1) nodes × (2·100 + 1) steps × 81 speed levels (17-25 kn by
    // 0.1, the paper's) = 32 599 566 000 leg-levels: it ran for more than
    // 240 s before; now it is refused before the grid is built.
    const auto start = std::chrono::steady_clock::now();
    const CliRun r = run("plan --quiet --set grid.stages=2000 --set grid.lateral_nodes=500 "
                         "--set grid.max_lateral_step=100");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    expectRefused(r, {"3.26e+10 leg-levels", "2000 stages", "1001 nodes", "201 steps", "81 speed or rpm levels",
                      "limit 1e+08", "max_work"});
    EXPECT_LT(seconds, 30.0);
}

TEST(BadInputLimits, TheWorkLimitIsTheVoyagesToRaiseOrLower)
{
    // The paper case: 40 × 21 × 5 × 81 = 340 200 leg-levels.
    expectRefused(run("plan --quiet --set max_work=340199"), {"3.4e+05 leg-levels", "limit 3.4e+05"});
    const CliRun atFigure = run("plan --quiet --set max_work=340200");
    EXPECT_EQ(atFigure.status, 0) << atFigure.output;
    // rpm 65-90 by 0.002 is 12 501 levels: 80 × 21 × 5 × 12 501 = 105 008 400.
    expectRefused(run("plan --quiet --set rpm.step=0.002 --set grid.stages=80"),
                  {"1.05e+08 leg-levels", "80 stages", "12501 speed or rpm levels"});
}

TEST(BadInputLimits, RtzpBombsAreRefusedBeforeInflating)
{
    const std::string dir = passage::test::scratchDirectory("badinput_rtzp_bomb");
    const std::string head = "<?xml version=\"1.0\"?>";
    const std::string big = dir + "/big.rtzp";
    writeRtzp(big, "route.rtz", head + "<!--" + std::string(40u << 20, ' ') + "-->");
    expectRefused(run("evaluate " + big + " --quiet"), {big, "route.rtz", "decompresses to 40.0 MiB", "at most 32.0 MiB"});
    // 2 MiB of spaces pack about 1000 to 1: under the size limit, over the ratio.
    const std::string dense = dir + "/dense.rtzp";
    writeRtzp(dense, "route.rtz", head + "<!--" + std::string(2u << 20, ' ') + "-->");
    expectRefused(run("evaluate " + dense + " --quiet"), {dense, "compression-ratio limit", "at most 100 times"});
}
