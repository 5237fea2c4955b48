// The ship's fitted ranges and --export-dir, through passage-cli as a user
// meets them: the command, the exit status, the message.
#include "support/CliRun.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

using passage::test::CliRun;
namespace fs = std::filesystem;

CliRun run(const std::string& args) { return passage::test::runCli(args); }

fs::path freshDir(const std::string& name)
{
    const fs::path dir = fs::path(::testing::TempDir()) / ("passage_ship_export_" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// One strategy keeps these runs short; the ranges are checked for any.
const std::string kOneStrategy = " --set 'strategies=[\"great-circle-fixed-rpm\"]'";

/// The paper's V_calm(n) (eq. 26) sampled at 1.0, 1.1, ... 1.7 rps
/// (60-102 rpm): a ship given by points, fitted there.
std::string calmSpeedPointsSetting()
{
    std::string points;
    for (int i = 0; i <= 7; ++i) {
        const double n = 1.0 + 0.1 * i;
        const double v = -3.5878 * n * n + 16.564 * n - 4.6553;
        if (!points.empty())
            points += ",";
        points += "[";
        points += std::to_string(n);
        points += ",";
        points += std::to_string(v);
        points += "]";
    }
    // Built step by step: GCC 12 warns falsely (-Wrestrict) on "..." + std::string.
    std::string setting = " --set 'ship.calm_speed_mps_coefficients={\"points\":[";
    setting += points;
    setting += "]}'";
    return setting;
}

} // namespace

TEST(CliShipRange, RpmMaxBeyondTheFittedRangeIsRefusedWithTheWayOut)
{
    const CliRun r = run("plan --set rpm.max=200" + kOneStrategy);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("rpm.max: 200 rpm is above the ship's fitted range 62.76–98.42 rpm"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("ship.extrapolate: true"), std::string::npos) << r.output;
}

TEST(CliShipRange, ExtrapolateTruePlansAndSaysSoInTheNotes)
{
    const CliRun r = run("plan --set rpm.max=200 --set ship.extrapolate=true" + kOneStrategy);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("note: rpm 65–200 rpm: outside the ship's fitted range 62.76–98.42 rpm; results extrapolated"),
              std::string::npos)
        << r.output;
}

TEST(CliShipRange, ThePaperCaseNeedsNoExtrapolation)
{
    const CliRun r = run("plan" + kOneStrategy);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("extrapolated"), std::string::npos) << r.output;
}

TEST(CliShipRange, AShipGivenByPointsIsFittedOverThePoints)
{
    const CliRun refused = run("plan --set rpm.max=105" + calmSpeedPointsSetting() + kOneStrategy);
    EXPECT_EQ(refused.status, 2) << refused.output;
    EXPECT_NE(refused.output.find("rpm.max: 105 rpm is above the ship's fitted range 60–102 rpm"), std::string::npos)
        << refused.output;
    // 100 rpm lies outside the paper preset's range but inside the points'.
    const CliRun planned = run("plan --set rpm.max=100" + calmSpeedPointsSetting() + kOneStrategy);
    EXPECT_EQ(planned.status, 0) << planned.output;
}

TEST(CliExportDir, MissingDirectoriesAreCreatedAndHoldTheFiles)
{
    const fs::path dir = freshDir("created") / "a" / "b" / "c";
    ASSERT_FALSE(fs::exists(dir));
    const CliRun r = run("plan --quiet --export-dir " + dir.string() + " --format rtz,csv" + kOneStrategy);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(dir / "great-circle-fixed-rpm.rtz"));
    EXPECT_TRUE(fs::is_regular_file(dir / "great-circle-fixed-rpm.csv"));
}

TEST(CliExportDir, AFileInTheWayExitsTwoNamingIt)
{
    const fs::path base = freshDir("blocked");
    const fs::path file = base / "routes";
    std::ofstream(file) << "not a directory\n";
    for (const fs::path& dir : {file, file / "sub"}) {
        const CliRun r = run("plan --quiet --export-dir " + dir.string() + kOneStrategy);
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find("--export-dir '" + dir.string() + "': '" + file.string() + "' is a file, not a directory"),
                  std::string::npos)
            << r.output;
    }
    EXPECT_TRUE(fs::is_regular_file(file));
}
