// Speed of the planner on the paper case, and how it grows with the grid:
// stages, lateral nodes and steps, rpm steps; and the fuel–ETA curve against
// separate solves. Counters: edges × options of the full grid (the growth
// fit is done by tests/bench/fit_growth.py over the JSON output), labels,
// the largest gap and the peak memory of the process so far.
//   build/release/tests/bench/bench_plan --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//   build/release/tests/bench/bench_plan --benchmark_format=json | python3 tests/bench/fit_growth.py
#include "plan/Planner.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <sys/resource.h>

using namespace passage::core;

namespace {

Voyage paperVoyage(const std::vector<std::string>& settings)
{
    nlohmann::json doc = voyagePresetJson("paper");
    for (const auto& s : settings)
        applySetting(doc, s);
    return voyageFromJson(doc, "bench");
}

double peakMemory_MB()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

/// Edges of the full grid × the options of the largest strategy (rpm levels).
double edgesTimesOptions(const Planner& planner)
{
    const Voyage& v = planner.voyage();
    return static_cast<double>(planner.passage()->routeGraph().edgeCount()) * static_cast<double>(v.rpm.levels().size());
}

void runPlan(benchmark::State& state, const Voyage& v)
{
    long long expanded = 0;
    double worstGap = 0.0, size = 0.0;
    bool limited = false;
    for (auto _ : state) {
        const Planner planner(v);
        const Plan p = planner.run();
        expanded = 0;
        worstGap = 0.0;
        for (const auto& r : p.results) {
            expanded += r.expandedNodes;
            worstGap = std::max(worstGap, r.gap_pct);
            for (const auto& n : r.notes)
                limited = limited || n.find("label limit") != std::string::npos;
        }
        size = edgesTimesOptions(planner);
        benchmark::DoNotOptimize(p.results.data());
    }
    if (limited)
        state.SkipWithError("a search stopped at its label limit");
    state.counters["expanded"] = static_cast<double>(expanded);
    state.counters["edges_x_options"] = size;
    state.counters["gap_pct"] = worstGap;
    state.counters["peak_MB"] = peakMemory_MB();
}

} // namespace

// All five results of the paper case (model.md §6 grid), wall time.
static void BM_PaperCaseAllFive(benchmark::State& state)
{
    runPlan(state, paperVoyage({}));
}
BENCHMARK(BM_PaperCaseAllFive)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same five solves over a passage prepared once (land, grid, land-checked legs).
static void BM_PaperCaseSolveOnly(benchmark::State& state)
{
    const Planner planner(paperVoyage({}));
    for (auto _ : state)
        benchmark::DoNotOptimize(planner.run().results.data());
}
BENCHMARK(BM_PaperCaseSolveOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_PaperSmoothAllFive(benchmark::State& state)
{
    runPlan(state, paperVoyage({"preset=paper-smooth", "speed_loss.cform_k=22", "environment.bn_angle_unit=degrees", "environment.sampling=distance"}));
}
BENCHMARK(BM_PaperSmoothAllFive)->Unit(benchmark::kMillisecond)->UseRealTime();

// Growth with stages (lateral nodes 10 a side).
static void BM_PaperCaseStages(benchmark::State& state)
{
    runPlan(state, paperVoyage({"grid.stages=" + std::to_string(state.range(0))}));
}
BENCHMARK(BM_PaperCaseStages)->Arg(40)->Arg(80)->Arg(160)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime();

// Lateral nodes a side × the largest lateral step, 40 stages, the corridor
// kept at ±300 nm.
static void BM_PaperCaseLateralAndStep(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    runPlan(state, paperVoyage({"grid.lateral_nodes=" + std::to_string(n),
                                "grid.lateral_spacing_nm=" + std::to_string(300.0 / n),
                                "grid.max_lateral_step=" + std::to_string(state.range(1))}));
}
BENCHMARK(BM_PaperCaseLateralAndStep)->ArgsProduct({{10, 20, 40}, {2, 4, 6}})->Unit(benchmark::kMillisecond)->UseRealTime();

// rpm steps 0.5 (51 levels) and 0.1 (251 levels); the argument is tenths of rpm.
static void BM_PaperCaseRpmStep(benchmark::State& state)
{
    runPlan(state, paperVoyage({"rpm.step=" + std::to_string(static_cast<double>(state.range(0)) / 10.0)}));
}
BENCHMARK(BM_PaperCaseRpmStep)->Arg(5)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The grid: paper-smooth, variable rpm, 20 nodes a side 10 nm apart, step 4.
static void BM_PaperSmoothFineVariableRpm(benchmark::State& state)
{
    runPlan(state, paperVoyage({"preset=paper-smooth", "speed_loss.cform_k=22", "environment.bn_angle_unit=degrees", "environment.sampling=distance",
                                "strategies=[\"variable-rpm\"]", "grid.lateral_nodes=20", "grid.lateral_spacing_nm=10",
                                "grid.max_lateral_step=4"}));
}
BENCHMARK(BM_PaperSmoothFineVariableRpm)->Unit(benchmark::kMillisecond)->UseRealTime();

// The documented size: 400 stages × 40 nodes a side × step 6 × 51 rpm levels.
static void BM_DocumentedLargestGrid(benchmark::State& state)
{
    runPlan(state, paperVoyage({"strategies=[\"variable-rpm\"]", "grid.stages=400", "grid.lateral_nodes=40",
                                "grid.lateral_spacing_nm=7.5", "grid.max_lateral_step=6"}));
}
BENCHMARK(BM_DocumentedLargestGrid)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The paper case's fuel–ETA curve, 200 h to 280 h every 1 h, all five
// strategies, against the same 81 time limits solved one by one on the
// same prepared passage.
static void BM_EtaCurve81(benchmark::State& state)
{
    const Voyage v = paperVoyage({"eta_curve.from_h=200", "eta_curve.to_h=280", "eta_curve.step_h=1"});
    const Planner planner(v);
    for (auto _ : state)
        benchmark::DoNotOptimize(planner.run().results.data());
    state.counters["peak_MB"] = peakMemory_MB();
}
BENCHMARK(BM_EtaCurve81)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_Separate81(benchmark::State& state)
{
    const Planner planner(paperVoyage({}));
    for (auto _ : state)
        for (int h = 200; h <= 280; ++h)
            benchmark::DoNotOptimize(planner.passage()->solve({}, static_cast<double>(h)).results.data());
}
BENCHMARK(BM_Separate81)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// Cancel latency: the time from asking a solve to stop until it returns,
// asked 300 ms into the documented largest grid's solve (its table is then
// being built) and 1.2 s in (preparing the passage and solving take about
// 4.5 s together). The counter cancel_ms is the longest of the runs. A solve
// that ends before the cancel is asked measures nothing, and fails the run.
static void BM_CancelLatency(benchmark::State& state)
{
    const Planner planner(paperVoyage({"strategies=[\"variable-rpm\"]", "grid.stages=400", "grid.lateral_nodes=40",
                                       "grid.lateral_spacing_nm=7.5", "grid.max_lateral_step=6"}));
    double worst_ms = 0.0;
    for (auto _ : state) {
        std::atomic<bool> stop{false};
        std::chrono::steady_clock::time_point asked;
        bool cancelled = false;
        std::thread solve([&] { cancelled = planner.run([&](double, const std::string&) { return !stop.load(); }).cancelled; });
        std::this_thread::sleep_for(std::chrono::milliseconds(state.range(0)));
        asked = std::chrono::steady_clock::now();
        stop.store(true);
        solve.join();
        if (!cancelled) {
            state.SkipWithError("the solve ended before the cancel was asked: ask it earlier");
            return;
        }
        worst_ms = std::max(worst_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - asked).count());
    }
    state.counters["cancel_ms"] = worst_ms;
}
BENCHMARK(BM_CancelLatency)->Arg(300)->Arg(1200)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

BENCHMARK_MAIN();
