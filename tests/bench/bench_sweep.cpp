// passage-cli sweep prepares the passage once (forecast files read, grid and
// graphs built and checked against the coast) and solves it per departure;
// 9 separate plans prepare it 9 times. Same answers, less time.
//   build/release/tests/bench/bench_sweep --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "support/SyntheticForecast.h"

#include "plan/Planner.h"
#include "plan/Sweep.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace passage::core;
using passage::test::SyntheticGrid;

namespace {

/// 10 m wind over 20N..40N, 170W..140W every 0.5°, every 3 h for 72 h from
/// 2026-06-01T00Z: a westerly breeze with a gale band drifting north.
std::vector<std::string> windFiles()
{
    static const std::vector<std::string> files = [] {
        const std::string dir = passage::test::scratchDirectory("bench_sweep");
        // A gale band 4° wide drifting north at 0.5° an hour through a breeze.
        return passage::test::writeWesterly(dir, SyntheticGrid{-170.0, 0.5, 61, 40.0, -0.5, 41}, 72.0,
                                            [](double lat, double t_h) {
                                                return std::fabs(lat - (22.0 + 0.5 * t_h)) < 2.0 ? 17.0 : 3.0 + 0.02 * t_h;
                                            });
    }();
    return files;
}

/// 30N 160W to 30N 150W (about 520 nm, 28 h), 20 stages × 4 nodes a side.
Voyage sweepVoyage()
{
    const nlohmann::json j = {
        {"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
        {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
        {"time_limit_h", 36.0},
        {"strategies", {"variable-rpm"}},
        {"rpm", {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}}},  // within the paper ship's fitted range
        {"grid", {{"stages", 20}, {"lateral_nodes", 4}, {"lateral_spacing_nm", 8.0}, {"max_lateral_step", 1}}},
        {"speed_loss", {{"cform_k", 22.0}}},
        {"environment",
         {{"source", "files"}, {"files", windFiles()}, {"bn_from", "wind"}, {"beaufort_scale", "continuous"}}},
        {"departure_time", "2026-06-01T00:00:00Z"}};
    return voyageFromJson(j, "bench_sweep");
}

/// Nine departures 3 h apart; the coast is read (once per process) before timing.
const std::vector<UtcSeconds>& departures()
{
    static const std::vector<UtcSeconds> times = [] {
        Planner warmUp(sweepVoyage());
        return sweepDepartureTimes(requireIsoUtc("2026-06-01T00:00:00Z", "bench"), 3.0, 9);
    }();
    return times;
}

double variableRpmFuel_t(const Plan& plan)
{
    const StrategyResult* r = plan.find("variable-rpm");
    return r && r->feasible ? r->fuel_t : kNaN;
}

} // namespace

// One prepared passage, solved at 9 departures (what passage-cli sweep does).
static void Sweep9Departures(benchmark::State& state)
{
    const Voyage v = sweepVoyage();
    double fuel_t = 0.0;
    for (auto _ : state) {
        const Sweep sweep = sweepDepartures(v, departures());
        fuel_t = 0.0;
        for (const SweepRow& row : sweep.rows)
            fuel_t += variableRpmFuel_t(row.plan);
        benchmark::DoNotOptimize(sweep.rows.data());
    }
    state.counters["fuel_t_sum"] = fuel_t;
}
BENCHMARK(Sweep9Departures)->Unit(benchmark::kMillisecond)->UseRealTime();

// 9 separate full plans (9 runs of passage-cli plan, files read each time).
static void NinePlans(benchmark::State& state)
{
    const Voyage base = sweepVoyage();
    double fuel_t = 0.0;
    for (auto _ : state) {
        fuel_t = 0.0;
        for (const UtcSeconds t : departures()) {
            Voyage v = base;
            v.departureTime = UtcTime::fromEpochSeconds(static_cast<double>(t));
            const Plan plan = Planner(v).run();
            fuel_t += variableRpmFuel_t(plan);
            benchmark::DoNotOptimize(plan.results.data());
        }
    }
    state.counters["fuel_t_sum"] = fuel_t;
}
BENCHMARK(NinePlans)->Unit(benchmark::kMillisecond)->UseRealTime();

// What the sweep saves per extra departure: reading the files and building
// and checking the graphs, without any solve.
static void PreparePassageOnly(benchmark::State& state)
{
    const Voyage v = sweepVoyage();
    departures();
    for (auto _ : state) {
        const PreparedPassagePtr passage = PreparedPassage::prepare(v);
        benchmark::DoNotOptimize(passage.get());
    }
}
BENCHMARK(PreparePassageOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
