// A batch of plans (issue 15): the paper voyage over the shipped GFS 10 m
// wind (tests/data/forecast, one step, held: environment.outside_forecast
// "hold", K = 22 as the README's real-forecast case) x D departures 6 h apart
// x S time limits (240 h, 244 h, ... : the ETA a planner varies), run
//   - BM_BatchCacheSerial: in this process through one BatchCache;
//   - BM_PureSolve: the same plans' solves alone, passages prepared before
//     timing (what a batch costs beyond it is its overhead per job);
//   - BM_CliShards/N: through `passage-cli batch --shard i/N` in N processes at once.
// Counters: plans, ms_per_plan, forecast_reads, peak RSS (getrusage
// ru_maxrss: this process, or the largest child).
//   build/release/tests/bench/bench_batch --departures=25 --settings=8
//       --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include "batch/BatchCache.h"
#include "plan/PlanJson.h"
#include "voyage/Voyage.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace passage::core;

namespace {

int gDepartures = 25;
int gSettings = 8;

const std::string kGfs = std::string(PASSAGE_SOURCE_DIR) + "/tests/data/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2";

/// The README's real-forecast case: the paper preset over the GFS wind, held.
nlohmann::json paperOverGfs()
{
    nlohmann::json v = voyagePresetJson("paper");
    applySetting(v, "environment.source=files");
    v["environment"]["files"] = {kGfs};
    v["environment"]["outside_forecast"] = "hold";
    applySetting(v, "speed_loss.weather_direction=data");
    applySetting(v, "speed_loss.cform_k=22");
    v["departure_time"] = "2011-01-15T12:00:00Z";
    return v;
}

std::string departureText(int i)
{
    return formatUtcTime(UtcTime::fromEpochSeconds(static_cast<double>(requireIsoUtc("2011-01-15T12:00:00Z", "bench")) +
                                                   6.0 * 3600.0 * i));
}

/// One manifest line a time limit, each crossing the departures.
std::vector<nlohmann::json> manifestLines()
{
    std::vector<nlohmann::json> lines;
    for (int s = 0; s < gSettings; ++s) {
        nlohmann::json v = paperOverGfs();
        v["time_limit_h"] = 240.0 + 4.0 * s;
        nlohmann::json departures = nlohmann::json::array();
        for (int d = 0; d < gDepartures; ++d)
            departures.push_back(departureText(d));
        lines.push_back({{"id", "t" + std::to_string(240 + 4 * s)}, {"voyage", v}, {"departures", departures}});
    }
    return lines;
}

std::vector<BatchJob> allJobs()
{
    std::vector<BatchJob> jobs;
    int number = 0;
    for (const auto& line : manifestLines())
        for (BatchJob& job : expandManifestLine(line.dump(), ++number, ""))
            jobs.push_back(std::move(job));
    return jobs;
}

double peakRss_MB(int who)
{
    rusage usage{};
    getrusage(who, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0; // kB on Linux
}

/// The manifest written once, for the CLI runs.
const std::string& manifestFile()
{
    static const std::string path = [] {
        const std::filesystem::path dir = std::filesystem::path(PASSAGE_BINARY_DIR) / "bench_scratch" / "batch";
        std::filesystem::create_directories(dir);
        std::ofstream out(dir / "manifest.jsonl");
        for (const auto& line : manifestLines())
            out << line.dump() << "\n";
        return (dir / "manifest.jsonl").string();
    }();
    return path;
}

} // namespace

static void BM_BatchCacheSerial(benchmark::State& state)
{
    const std::vector<BatchJob> jobs = allJobs();
    int reads = 0, failed = 0;
    for (auto _ : state) {
        BatchCache cache; // cold: the forecast read and the passage prepared inside the timing
        for (const BatchJob& job : jobs) {
            const nlohmann::json line = cache.run(job);
            failed += line["status"] == "ok" ? 0 : 1;
            benchmark::DoNotOptimize(resultLineText(line).size());
        }
        reads = cache.forecastReads();
    }
    state.counters["plans"] = static_cast<double>(jobs.size());
    state.counters["ms_per_plan"] =
        benchmark::Counter(static_cast<double>(jobs.size()) * 1e-3, benchmark::Counter::kIsIterationInvariantRate |
                                                                        benchmark::Counter::kInvert);
    state.counters["forecast_reads"] = reads;
    state.counters["failed"] = failed;
    state.counters["peak_rss_MB"] = peakRss_MB(RUSAGE_SELF);
}
BENCHMARK(BM_BatchCacheSerial)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

static void BM_PureSolve(benchmark::State& state)
{
    const std::vector<BatchJob> jobs = allJobs();
    std::vector<Voyage> voyages;
    std::vector<PreparedPassagePtr> passages;
    BatchCache cache;
    for (const BatchJob& job : jobs) {
        voyages.push_back(jobVoyage(job));
        const PreparedPassagePtr first = passages.empty() ? nullptr : passages.front();
        passages.push_back(PreparedPassage::reuseOrPrepare(voyages.back(), first));
    }
    for (auto _ : state)
        for (size_t k = 0; k < jobs.size(); ++k)
            benchmark::DoNotOptimize(passages[k]->solve(voyages[k].strategies, voyages[k].timeLimit_h).results.size());
    state.counters["plans"] = static_cast<double>(jobs.size());
    state.counters["ms_per_plan"] =
        benchmark::Counter(static_cast<double>(jobs.size()) * 1e-3, benchmark::Counter::kIsIterationInvariantRate |
                                                                        benchmark::Counter::kInvert);
}
BENCHMARK(BM_PureSolve)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

static void BM_CliShards(benchmark::State& state)
{
    const int processes = static_cast<int>(state.range(0));
    const std::filesystem::path dir = std::filesystem::path(manifestFile()).parent_path();
    int failures = 0;
    for (auto _ : state) {
        state.PauseTiming();
        for (int i = 0; i < processes; ++i)
            std::filesystem::remove(dir / ("part." + std::to_string(i) + ".jsonl"));
        state.ResumeTiming();
        std::vector<pid_t> children;
        for (int i = 0; i < processes; ++i) {
            const std::string shard = std::to_string(i) + "/" + std::to_string(processes);
            const std::string out = (dir / "part.{shard}.jsonl").string();
            const pid_t pid = fork();
            if (pid == 0) {
                std::freopen("/dev/null", "w", stdout);
                execl(PASSAGE_CLI_PATH, "passage-cli", "batch", manifestFile().c_str(), "--shard", shard.c_str(),
                      "--out", out.c_str(), static_cast<char*>(nullptr));
                _exit(127);
            }
            children.push_back(pid);
        }
        for (const pid_t pid : children) {
            int status = 0;
            waitpid(pid, &status, 0);
            failures += WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
        }
    }
    const double plans = static_cast<double>(gDepartures) * gSettings;
    state.counters["plans"] = plans;
    state.counters["ms_per_plan"] =
        benchmark::Counter(plans * 1e-3, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["failed_processes"] = failures;
    state.counters["peak_rss_child_MB"] = peakRss_MB(RUSAGE_CHILDREN);
}
BENCHMARK(BM_CliShards)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

/// --departures=N and --settings=N are this program's; the rest go to Google Benchmark.
int main(int argc, char** argv)
{
    std::vector<char*> rest;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--departures=", 13) == 0)
            gDepartures = std::atoi(argv[i] + 13);
        else if (std::strncmp(argv[i], "--settings=", 11) == 0)
            gSettings = std::atoi(argv[i] + 11);
        else
            rest.push_back(argv[i]);
    }
    if (gDepartures < 1 || gSettings < 1)
        return 2;
    int restCount = static_cast<int>(rest.size());
    benchmark::Initialize(&restCount, rest.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
