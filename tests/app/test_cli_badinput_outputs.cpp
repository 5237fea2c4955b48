// passage-cli's outputs: regular files only, all of a run or none, and no
// hidden .tmp left by a signal.
#include "support/CliRun.h"
#include "support/SyntheticForecast.h"

#include "util/AtomicFile.h"
#include "util/Error.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using passage::test::CliRun;
namespace fs = std::filesystem;

CliRun run(const std::string& args) { return passage::test::runCli(args); }

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> filesIn(const std::string& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

TEST(BadInputOutputs, ASymlinkIsNeitherReplacedNorWrittenThrough)
{
    const std::string dir = passage::test::scratchDirectory("badinput_out_symlink");
    std::ofstream(dir + "/target.json") << "keep";
    fs::create_symlink(dir + "/target.json", dir + "/link.json");
    const CliRun r = run("plan --quiet --strategy fixed-rpm --json " + dir + "/link.json");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("is a symbolic link"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_symlink(dir + "/link.json"));
    EXPECT_EQ(readText(dir + "/target.json"), "keep");
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"link.json", "target.json"}));
}

TEST(BadInputOutputs, AFifoIsRefusedWithoutBlocking)
{
    const std::string dir = passage::test::scratchDirectory("badinput_out_fifo");
    ASSERT_EQ(::mkfifo((dir + "/plan.json").c_str(), 0600), 0);
    const CliRun r = run("plan --quiet --strategy fixed-rpm --json " + dir + "/plan.json");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("is a FIFO"), std::string::npos) << r.output;
    struct stat st {};
    ASSERT_EQ(::lstat((dir + "/plan.json").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    // /dev/null, a device, is never replaced by a file (as root it could be).
    const CliRun device = run("plan --quiet --strategy fixed-rpm --json /dev/null");
    EXPECT_EQ(device.status, 2) << device.output;
    EXPECT_NE(device.output.find("is a device"), std::string::npos) << device.output;
}

TEST(BadInputOutputs, AnExportThatFailsLeavesNoOutputAtAll)
{
    const std::string dir = passage::test::scratchDirectory("badinput_out_all_or_none");
    fs::create_directories(dir + "/routes");
    // The third of three files the run writes cannot be: a directory is in its place.
    fs::create_directories(dir + "/routes/fixed-rpm.csv");
    const CliRun r = run("plan --quiet --strategy fixed-rpm --json " + dir + "/plan.json --export-dir " + dir +
                         "/routes --format geojson,csv");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("fixed-rpm.csv': is a directory"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/plan.json"));
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"routes"}));
    EXPECT_EQ(filesIn(dir + "/routes"), (std::vector<std::string>{"fixed-rpm.csv"}));
    // With the way clear the same run writes all three.
    fs::remove(dir + "/routes/fixed-rpm.csv");
    const CliRun ok = run("plan --quiet --strategy fixed-rpm --json " + dir + "/plan.json --export-dir " + dir +
                          "/routes --format geojson,csv");
    EXPECT_EQ(ok.status, 0) << ok.output;
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"plan.json", "routes"}));
    EXPECT_EQ(filesIn(dir + "/routes"), (std::vector<std::string>{"fixed-rpm.csv", "fixed-rpm.geojson"}));
}

TEST(BadInputOutputs, ASignalRemovesTheTemporaryFiles)
{
    const std::string dir = passage::test::scratchDirectory("badinput_out_signal");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // As passage-cli does: the handlers, a transaction with two files
        // written and not committed, then SIGTERM.
        passage::core::removeTemporaryFilesOnSignals();
        passage::core::OutputTransaction outputs;
        passage::core::writeFileAtomically(dir + "/plan.json", "{}\n");
        passage::core::writeFileAtomically(dir + "/route.csv", "lat_deg,lon_deg\n");
        if (outputs.pending().size() != 2 || filesIn(dir).size() != 2)
            ::_exit(10);
        std::raise(SIGTERM);
        ::_exit(11);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_TRUE(filesIn(dir).empty()) << filesIn(dir).front();
}

// A --set word becomes a JSON string in the plan's "voyage", and JSON text
// is UTF-8: a Latin-1 byte used to pass the voyage reader and then make
// writing the plan throw, exit 1 "internal error" after the solve.
TEST(BadInputOutputs, ASetValueThatIsNotUtf8IsRefusedBeforeTheSolve)
{
    const std::string dir = passage::test::scratchDirectory("badinput_out_not_utf8");
    const CliRun r = run("plan --quiet --strategy fixed-rpm --set 'departure.name=Tokyo Bay \xE9' --json " + dir +
                         "/plan.json");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("argument 6 (after 'departure.name=Tokyo Bay '): byte 0xE9 at offset 25 is not UTF-8"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    EXPECT_TRUE(filesIn(dir).empty());

    // The same name in UTF-8 is planned and written back as given.
    const CliRun ok = run("plan --quiet --strategy fixed-rpm --set grid.stages=10 --set grid.lateral_nodes=2 "
                          "--set 'departure.name=Tokyo Bay \xC3\xA9' --json " + dir + "/plan.json");
    ASSERT_EQ(ok.status, 0) << ok.output;
    EXPECT_NE(readText(dir + "/plan.json").find("\"name\": \"Tokyo Bay \xC3\xA9\""), std::string::npos);
}

// A route's file name is in the plan's notes ("evaluated route: ..."): a
// Latin-1 name made evaluate throw type_error 316 after costing the route.
TEST(BadInputOutputs, AFileNameThatIsNotUtf8IsRefusedNamingTheArgument)
{
    const std::string dir = passage::test::scratchDirectory("badinput_out_name_not_utf8");
    const CliRun planned = run("plan --quiet --strategy fixed-rpm --set grid.stages=10 --set grid.lateral_nodes=2 "
                               "--export-dir " + dir + " --json " + dir + "/plan.json");
    ASSERT_EQ(planned.status, 0) << planned.output;
    fs::rename(dir + "/fixed-rpm.geojson", dir + "/r\xE9.geojson");
    const CliRun r = run("evaluate '" + dir + "/r\xE9.geojson' --json " + dir + "/evaluated.json");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("argument 2 (after '" + dir + "/r'): byte 0xE9"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("rename the file"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/evaluated.json"));
}
