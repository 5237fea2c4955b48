// passage-cli batch, run as a user runs it: a manifest in, one result line a
// job out; shards split the jobs exactly; a rerun skips what is done and
// drops what a killed run left half-written.
#include "core/batch/BatchTestVoyages.h"

#include "support/CliRun.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using passage::test::batchScratch;
using passage::test::coarseForecastVoyage;
using passage::test::kGfsFile;
using passage::test::shippedForecast;

namespace {

/// passage-cli with `environment` ("NAME=value ...") set and no Slurm array
/// variables of the process running the tests.
passage::test::CliRun runWith(const std::string& environment, const std::string& args)
{
    return passage::test::runShell("env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT -u SLURM_ARRAY_TASK_MIN "
                                   "-u SLURM_ARRAY_TASK_MAX -u SLURM_ARRAY_TASK_STEP " +
                                   environment + " " + PASSAGE_CLI_PATH + " " + args);
}

passage::test::CliRun run(const std::string& args) { return runWith("", args); }

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> linesOf(const std::string& path)
{
    std::vector<std::string> lines;
    std::istringstream in(readText(path));
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

/// Result lines by id; fails the test on a line that is not a result or an id seen twice.
std::map<std::string, nlohmann::json> resultsOf(const std::string& path)
{
    std::map<std::string, nlohmann::json> byId;
    for (const std::string& line : linesOf(path)) {
        const nlohmann::json r = nlohmann::json::parse(line);
        EXPECT_TRUE(byId.emplace(r.at("id").get<std::string>(), r).second) << "twice: " << r["id"];
    }
    return byId;
}

/// A folder with the GFS file and a manifest of `lines`.
std::string manifestIn(const std::string& dir, const std::vector<nlohmann::json>& lines,
                       const std::string& extra = "")
{
    std::filesystem::copy_file(shippedForecast(kGfsFile), dir + "/" + kGfsFile,
                               std::filesystem::copy_options::skip_existing);
    std::ofstream out(dir + "/m.jsonl");
    for (const auto& line : lines)
        out << line.dump() << "\n";
    out << extra;
    return dir + "/m.jsonl";
}

/// Six jobs: "fleet" x five departures 6 h apart, and "solo".
std::vector<nlohmann::json> sixJobs()
{
    return {{{"id", "fleet"},
             {"voyage", coarseForecastVoyage(kGfsFile)},
             {"departures",
              {"2011-01-15T12:00:00Z", "2011-01-15T18:00:00Z", "2011-01-16T00:00:00Z", "2011-01-16T06:00:00Z",
               "2011-01-16T12:00:00Z"}}},
            {{"id", "solo"}, {"voyage", coarseForecastVoyage(kGfsFile, "2011-01-20T00:00:00Z")}}};
}

} // namespace

TEST(BatchCli, AMalformedLineInTheMiddleIsNamedByNumberAndTheRestRun)
{
    const std::string dir = batchScratch("cli_malformed");
    const nlohmann::json good = {{"id", "a"}, {"voyage", coarseForecastVoyage(kGfsFile)}};
    std::filesystem::copy_file(shippedForecast(kGfsFile), dir + "/" + kGfsFile);
    std::ofstream(dir + "/m.jsonl") << good.dump() << "\n"
                                    << "{\"id\": \"b\", \"voyage\": \n"                        // line 2: not JSON
                                    << R"({"id": "c", "voyage": {"time_limit_h": 240}})" << "\n" // line 3: no departure
                                    << nlohmann::json({{"id", "d"}, {"voyage", coarseForecastVoyage(kGfsFile)}}).dump()
                                    << "\n";
    const auto r = run("batch " + dir + "/m.jsonl --out " + dir + "/r.jsonl");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("m.jsonl': line 2: not JSON"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("m.jsonl': line 3: job 'c': voyage: departure: missing"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("4 of 4 jobs: 2 planned, 0 already done, 2 failed"), std::string::npos) << r.output;
    const auto results = resultsOf(dir + "/r.jsonl");
    ASSERT_EQ(results.size(), 3u); // line 2 has no readable id: reported, not written
    EXPECT_EQ(results.at("a")["status"], "ok");
    EXPECT_EQ(results.at("c")["status"], "error");
    EXPECT_EQ(results.at("c")["exit"], 2);
    EXPECT_EQ(results.at("d")["status"], "ok");
}

TEST(BatchCli, AJobsPlanIsWhatPlanJsonWrites)
{
    const std::string dir = batchScratch("cli_plan_json");
    const nlohmann::json voyage = coarseForecastVoyage(kGfsFile, "2011-01-16T06:00:00Z");
    manifestIn(dir, {{{"id", "x"}, {"voyage", voyage}}});
    std::ofstream(dir + "/voyage.json") << voyage.dump(2);
    ASSERT_EQ(run("batch " + dir + "/m.jsonl --out " + dir + "/r.jsonl").status, 0);
    const auto p = run("plan " + dir + "/voyage.json --quiet --json " + dir + "/plan.json");
    ASSERT_EQ(p.status, 0) << p.output;
    nlohmann::json planned = nlohmann::json::parse(readText(dir + "/plan.json"));
    for (auto& result : planned["results"])
        result.erase("solve_ms"); // the wall-clock time a batch line leaves out
    EXPECT_EQ(nlohmann::json::diff(resultsOf(dir + "/r.jsonl").at("x")["plan"], planned), nlohmann::json::array());
}

TEST(BatchCli, ShardsRunEveryJobOnceAndWriteWhatAnUnshardedRunWrites)
{
    const std::string dir = batchScratch("cli_shards");
    const std::string manifest = manifestIn(dir, sixJobs());
    ASSERT_EQ(run("batch " + manifest + " --out " + dir + "/all.jsonl").status, 0);
    std::vector<std::string> sharded;
    for (int i = 0; i < 4; ++i) {
        const auto r = run("batch " + manifest + " --shard " + std::to_string(i) + "/4 --out " + dir + "/part.{shard}.jsonl");
        ASSERT_EQ(r.status, 0) << r.output;
        const auto lines = linesOf(dir + "/part." + std::to_string(i) + ".jsonl");
        EXPECT_EQ(lines.size(), i < 2 ? 2u : 1u) << i; // jobs 0..5: shard i takes i and i + 4
        sharded.insert(sharded.end(), lines.begin(), lines.end());
    }
    std::vector<std::string> whole = linesOf(dir + "/all.jsonl");
    ASSERT_EQ(whole.size(), 6u);
    std::sort(whole.begin(), whole.end());
    std::sort(sharded.begin(), sharded.end());
    EXPECT_TRUE(sharded == whole); // the same bytes, each job once
    EXPECT_EQ(resultsOf(dir + "/part.1.jsonl").count("fleet/d1"), 1u);
    EXPECT_EQ(resultsOf(dir + "/part.1.jsonl").count("solo"), 1u); // job 5 = 1 + 4
}

TEST(BatchCli, ASlurmArrayTaskTakesItsShardFromTheEnvironment)
{
    const std::string dir = batchScratch("cli_slurm");
    const std::string manifest = manifestIn(dir, sixJobs());
    // --array=4-6: task 5 is shard 1 of 3, jobs 1 and 4.
    const std::string array = "SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_MAX=6 SLURM_ARRAY_TASK_COUNT=3 ";
    const auto r = runWith(array + "SLURM_ARRAY_TASK_ID=5", "batch " + manifest + " --out " + dir + "/r.{shard}.jsonl");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto results = resultsOf(dir + "/r.1.jsonl");
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results.count("fleet/d1"), 1u);
    EXPECT_EQ(results.count("fleet/d4"), 1u);
    // One file for every task would be written at once by all of them.
    const auto shared = runWith(array + "SLURM_ARRAY_TASK_ID=5", "batch " + manifest + " --out " + dir + "/one.jsonl");
    EXPECT_EQ(shared.status, 2);
    EXPECT_NE(shared.output.find("expected {shard} in it"), std::string::npos) << shared.output;
    // --array=1,2,7 is not evenly spaced: which share is task 7's?
    const auto uneven = runWith("SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=7 SLURM_ARRAY_TASK_COUNT=3 "
                                "SLURM_ARRAY_TASK_ID=7",
                                "batch " + manifest + " --out " + dir + "/r.{shard}.jsonl");
    EXPECT_EQ(uneven.status, 2);
    EXPECT_NE(uneven.output.find("is not an evenly spaced array"), std::string::npos) << uneven.output;
}

TEST(BatchCli, ARerunSkipsTheDoneJobsAndRunsTheFailedOnesAgain)
{
    const std::string dir = batchScratch("cli_rerun");
    nlohmann::json later = coarseForecastVoyage("later.grib2"); // not there yet
    std::vector<nlohmann::json> lines = sixJobs();
    lines.push_back({{"id", "later"}, {"voyage", later}});
    const std::string manifest = manifestIn(dir, lines);
    const std::string out = dir + "/r.jsonl";
    const auto first = run("batch " + manifest + " --out " + out);
    EXPECT_EQ(first.status, 3) << first.output;
    EXPECT_EQ(resultsOf(out).at("later")["exit"], 2);

    std::filesystem::copy_file(shippedForecast(kGfsFile), dir + "/later.grib2");
    const auto second = run("batch " + manifest + " --out " + out);
    EXPECT_EQ(second.status, 0) << second.output;
    EXPECT_NE(second.output.find("7 of 7 jobs: 1 planned, 6 already done, 0 failed"), std::string::npos)
        << second.output;
    const auto results = resultsOf(out); // one line an id: the error line was replaced
    ASSERT_EQ(results.size(), 7u);
    EXPECT_EQ(results.at("later")["status"], "ok");

    const std::string before = readText(out);
    const auto third = run("batch " + manifest + " --out " + out);
    EXPECT_EQ(third.status, 0);
    EXPECT_NE(third.output.find("0 planned, 7 already done"), std::string::npos) << third.output;
    EXPECT_TRUE(readText(out) == before);
}

TEST(BatchCli, APartialLastLineOfAKilledRunIsDroppedAndItsJobRunsAgain)
{
    const std::string dir = batchScratch("cli_partial");
    const std::string manifest = manifestIn(dir, sixJobs());
    const std::string out = dir + "/r.jsonl";
    ASSERT_EQ(run("batch " + manifest + " --out " + out).status, 0);
    const std::string whole = readText(out);
    // Killed while writing the last line: 100 bytes of it on the disk.
    const size_t lastStart = whole.rfind('\n', whole.size() - 2) + 1;
    std::filesystem::resize_file(out, lastStart + 100);
    const auto rerun = run("batch " + manifest + " --out " + out);
    EXPECT_EQ(rerun.status, 0) << rerun.output;
    EXPECT_NE(rerun.output.find("r.jsonl: line 6 is incomplete"), std::string::npos) << rerun.output;
    EXPECT_NE(rerun.output.find("1 planned, 5 already done"), std::string::npos) << rerun.output;
    EXPECT_TRUE(readText(out) == whole); // the same bytes as the run that was not killed
}

TEST(BatchCli, BadArgumentsAndManifestsAreExitTwoWithTheirName)
{
    const std::string dir = batchScratch("cli_bad_args");
    const std::string manifest = manifestIn(dir, sixJobs());
    const auto expectError = [&](const std::string& args, const std::string& message) {
        const auto r = run(args);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    };
    expectError("batch " + manifest, "batch: expected MANIFEST.jsonl --out RESULTS.jsonl");
    expectError("batch " + manifest + " --out x --shard 4/4", "--shard '4/4': I must be less than N");
    expectError("batch " + manifest + " --out x --shard 1-4", "--shard '1-4': no '/'");
    expectError("batch " + manifest + " --out x --shard 0/0", "N must be at least 1");
    expectError("batch " + manifest + " --out x --shard a/4", "I and N must be whole numbers");
    expectError("batch " + dir + "/absent.jsonl --out " + dir + "/x", "manifest '" + dir + "/absent.jsonl' cannot be read");
    std::ofstream(dir + "/dup.jsonl") << nlohmann::json({{"id", "a"}, {"voyage", coarseForecastVoyage(kGfsFile)}}).dump()
                                      << "\n\n"
                                      << nlohmann::json({{"id", "a"}, {"voyage", coarseForecastVoyage(kGfsFile)}}).dump()
                                      << "\n";
    expectError("batch " + dir + "/dup.jsonl --out " + dir + "/x", "line 3: job id 'a' is also the id of a job of line 1");
    EXPECT_FALSE(std::filesystem::exists(dir + "/x")); // nothing written for a manifest that cannot be run

    // Another process writing the same results file (here: this one, holding its lock).
    const int fd = ::open((dir + "/busy.jsonl").c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_EQ(::flock(fd, LOCK_EX), 0);
    expectError("batch " + manifest + " --out " + dir + "/busy.jsonl", "busy.jsonl' is being written by another");
    ::close(fd);
}
