// Speed of the planner on the paper case, and how it grows with the grid.
//   build/release/tests/bench/bench_plan --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "plan/Planner.h"

#include <benchmark/benchmark.h>

using namespace passage::core;

namespace {

Voyage paperVoyage(const std::vector<std::string>& settings)
{
    nlohmann::json doc = voyagePresetJson("paper");
    for (const auto& s : settings)
        applySetting(doc, s);
    return voyageFromJson(doc, "bench");
}

void runPlan(benchmark::State& state, const Voyage& v)
{
    long long expanded = 0;
    for (auto _ : state) {
        const Plan p = Planner(v).run();
        expanded = 0;
        for (const auto& r : p.results)
            expanded += r.expandedNodes;
        benchmark::DoNotOptimize(p.results.data());
    }
    state.counters["expanded"] = static_cast<double>(expanded);
}

} // namespace

// All five results of the paper case (model.md §6 grid), wall time.
static void BM_PaperCaseAllFive(benchmark::State& state)
{
    runPlan(state, paperVoyage({}));
}
BENCHMARK(BM_PaperCaseAllFive)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_PaperSmoothAllFive(benchmark::State& state)
{
    runPlan(state, paperVoyage({"preset=paper-smooth", "speed_loss.cform_k=22", "environment.bn_angle_unit=degrees"}));
}
BENCHMARK(BM_PaperSmoothAllFive)->Unit(benchmark::kMillisecond)->UseRealTime();

// Growth with stages (lateral nodes 10 a side).
static void BM_PaperCaseStages(benchmark::State& state)
{
    runPlan(state, paperVoyage({"grid.stages=" + std::to_string(state.range(0))}));
}
BENCHMARK(BM_PaperCaseStages)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond)->UseRealTime();

// Growth with lateral nodes a side (40 stages; spacing scaled so the corridor keeps its width).
static void BM_PaperCaseLateralNodes(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    runPlan(state, paperVoyage({"grid.lateral_nodes=" + std::to_string(n),
                                "grid.lateral_spacing_nm=" + std::to_string(300.0 / n)}));
}
BENCHMARK(BM_PaperCaseLateralNodes)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
