// Time-dependent planning on a forecast: issue 4's target, under 10 s and
// under 1 GiB for a 10-day forecast at 0.5° every 3 h over the North Pacific,
// 80 stages × 21 nodes a side, variable rpm at 0.5 rpm steps.
//   build/tests/bench/bench_forecast --benchmark_repetitions=3
//   /usr/bin/time -v build/tests/bench/bench_forecast --benchmark_repetitions=3
//   BENCH_SEARCH=astar build/tests/bench/bench_forecast   (the voyage's "search" for comparison)
//   build/tests/bench/bench_forecast --benchmark_filter='Stages|Lateral|Rpm' --benchmark_format=json | python3 tests/bench/fit_growth.py
//   build/tests/bench/bench_forecast --benchmark_filter=ForecastCancelLatency
#include "support/SyntheticForecast.h"

#include "plan/Planner.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <sys/resource.h>

using namespace passage::core;
using passage::test::SyntheticGrid;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Writes wind (u10, v10) and current (uo, vo) once per process: 120E..120W
/// (0..360 longitudes) × 10N..65N at 0.5°, 81 steps 3 h apart (10 days).
/// Weather systems drift east and the gyre turns clockwise.
const std::vector<std::string>& forecastFiles()
{
    static const std::vector<std::string> files = [] {
        const std::string dir = passage::test::scratchDirectory("bench_forecast");
        const SyntheticGrid grid{120.0, 0.5, 241, 65.0, -0.5, 111};
        std::vector<double> hours;
        for (int i = 0; i <= 80; ++i)
            hours.push_back(3.0 * i);
        auto wave = [&](double lon, double lat, int step) {
            const double t_h = hours[static_cast<size_t>(step)];
            return std::sin((lon - 0.4 * t_h) * kPi / 12.0) * std::cos((lat - 40.0) * kPi / 18.0);
        };
        passage::test::writeNetcdf(dir + "/u10.nc", grid, hours, "2026-06-01T00:00:00",
                                   {"u10", "eastward_wind", "m s-1",
                                    [&](double lon, double lat, int s) { return 6.0 + 9.0 * wave(lon, lat, s); }});
        passage::test::writeNetcdf(dir + "/v10.nc", grid, hours, "2026-06-01T00:00:00",
                                   {"v10", "northward_wind", "m s-1",
                                    [&](double lon, double lat, int s) { return 7.0 * wave(lon + 6.0, lat, s); }});
        passage::test::writeNetcdf(dir + "/uo.nc", grid, hours, "2026-06-01T00:00:00",
                                   {"uo", "eastward_sea_water_velocity", "m s-1",
                                    [](double, double lat, int) { return 0.3 * std::sin((lat - 40.0) * kPi / 30.0); }});
        passage::test::writeNetcdf(dir + "/vo.nc", grid, hours, "2026-06-01T00:00:00",
                                   {"vo", "northward_sea_water_velocity", "m s-1",
                                    [](double lon, double, int) { return -0.2 * std::sin((lon - 180.0) * kPi / 60.0); }});
        return std::vector<std::string>{dir + "/u10.nc", dir + "/v10.nc", dir + "/uo.nc", dir + "/vo.nc"};
    }();
    return files;
}

struct ForecastGrid {
    int stages = 80;
    int lateralNodes = 21;
    double spacing_nm = 30.0;
    int maxStep = 2;
    double rpmStep = 0.5;
};

Voyage forecastVoyage(const ForecastGrid& grid = {})
{
    nlohmann::json doc = voyagePresetJson("paper");
    doc["strategies"] = {"variable-rpm"};
    doc["grid"] = {{"stages", grid.stages}, {"lateral_nodes", grid.lateralNodes}, {"lateral_spacing_nm", grid.spacing_nm},
                   {"max_lateral_step", grid.maxStep}};
    doc["rpm"] = {{"min", 65.0}, {"max", 90.0}, {"step", grid.rpmStep}};
    doc["environment"] = {{"source", "files"}, {"files", forecastFiles()}, {"bn_from", "wind"}};
    doc["speed_loss"]["weather_direction"] = "data";
    doc["departure_time"] = "2026-06-01T00:00:00Z";
    if (const char* search = std::getenv("BENCH_SEARCH"))
        doc["search"] = search;
    return voyageFromJson(doc, "bench_forecast");
}

double peakMemory_MB()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

/// One plan of the forecast voyage on `grid`, with the counters of bench_plan
/// (edges × options for tests/bench/fit_growth.py, the gap, peak memory).
void runForecastGrid(benchmark::State& state, const ForecastGrid& grid)
{
    const Voyage v = forecastVoyage(grid);
    double gap_pct = 0.0, size = 0.0, fuel_t = 0.0, expanded = 0.0;
    for (auto _ : state) {
        const Planner planner(v);
        const Plan p = planner.run();
        const StrategyResult* r = p.find("variable-rpm");
        if (!r || !r->feasible) {
            state.SkipWithError(r ? r->infeasibleReason.c_str() : "no variable-rpm result");
            return;
        }
        gap_pct = r->gap_pct;
        fuel_t = r->fuel_t;
        expanded = static_cast<double>(r->expandedNodes);
        size = static_cast<double>(planner.passage()->routeGraph().edgeCount()) *
               static_cast<double>(planner.voyage().rpm.levels().size());
        benchmark::DoNotOptimize(p.results.data());
    }
    state.counters["edges_x_options"] = size;
    state.counters["gap_pct"] = gap_pct;
    state.counters["fuel_t"] = fuel_t;
    state.counters["expanded"] = expanded;
    state.counters["peak_MB"] = peakMemory_MB();
}

} // namespace

// Reading the four files, the land check and the exact time-dependent solve
// (variable-rpm, plus the great circle at fixed rpm it is measured against).
static void BM_ForecastVariableRpm(benchmark::State& state)
{
    runForecastGrid(state, {});
}
BENCHMARK(BM_ForecastVariableRpm)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);


// bench_plan's growth matrix on the 10-day forecast (variable rpm; the
// corridor kept at ±630 nm as in the run above): stages, then lateral nodes
// a side × the largest step at 80 stages, then rpm steps 0.5 and 0.1.
static void BM_ForecastStages(benchmark::State& state)
{
    runForecastGrid(state, {static_cast<int>(state.range(0))});
}
BENCHMARK(BM_ForecastStages)->Arg(40)->Arg(80)->Arg(160)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

static void BM_ForecastLateralAndStep(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    runForecastGrid(state, {80, n, 630.0 / n, static_cast<int>(state.range(1))});
}
BENCHMARK(BM_ForecastLateralAndStep)->ArgsProduct({{10, 20, 40}, {2, 4, 6}})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

static void BM_ForecastRpmStep(benchmark::State& state)
{
    ForecastGrid grid;
    grid.rpmStep = static_cast<double>(state.range(0)) / 10.0;
    runForecastGrid(state, grid);
}
BENCHMARK(BM_ForecastRpmStep)->Arg(5)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// Cancel latency on the 10-day voyage: the time from asking the plan to stop
// until it returns, asked 20 s and 35 s in (the whole plan takes about
// 47 s: 20 s in it is filling the narrowed table and its fuel to go by
// departure time, 35 s in searching the last round). The counter cancel_ms is the longest
// of the runs. A plan that ends before the cancel is asked measures nothing,
// and fails the run.
static void BM_ForecastCancelLatency(benchmark::State& state)
{
    const Planner planner(forecastVoyage());
    double worst_ms = 0.0;
    for (auto _ : state) {
        std::atomic<bool> stop{false};
        bool cancelled = false;
        std::thread solve([&] { cancelled = planner.run([&](double, const std::string&) { return !stop.load(); }).cancelled; });
        std::this_thread::sleep_for(std::chrono::seconds(state.range(0)));
        const auto asked = std::chrono::steady_clock::now();
        stop.store(true);
        solve.join();
        if (!cancelled) {
            state.SkipWithError("the plan ended before the cancel was asked: ask it earlier");
            return;
        }
        worst_ms = std::max(worst_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - asked).count());
    }
    state.counters["cancel_ms"] = worst_ms;
}
BENCHMARK(BM_ForecastCancelLatency)->Arg(20)->Arg(35)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
