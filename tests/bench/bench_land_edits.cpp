// Cutting the shipped canals out of the Natural Earth 1:50m land, and closing
// straits: the cost a voyage pays once before its sea route is searched.
#include "land/LandEdits.h"
#include "land/LandMask.h"
#include "seaway/SeaPassages.h"

#include <benchmark/benchmark.h>

using namespace passage::core;

namespace {

const LandMask& land()
{
    static const LandMask mask = LandMask::load(defaultLandPath());
    return mask;
}

const SeaPassages& passages()
{
    static const SeaPassages p = SeaPassages::load(defaultSeaPassagesPath());
    return p;
}

void BM_CutThreeCanals(benchmark::State& state)
{
    std::vector<std::vector<LatLon>> channels;
    for (const Canal& c : passages().canals())
        channels.push_back(c.path);
    for (auto _ : state) {
        LandMask cut = editedLandMask(land(), channels, 300.0, {}, "canals");
        benchmark::DoNotOptimize(cut);
    }
}
BENCHMARK(BM_CutThreeCanals)->Unit(benchmark::kMillisecond);

void BM_CutCanalsAndCloseAllStraits(benchmark::State& state)
{
    std::vector<std::vector<LatLon>> channels;
    for (const Canal& c : passages().canals())
        channels.push_back(c.path);
    std::vector<LandPolygon> areas;
    for (const Strait& s : passages().straits())
        areas.push_back(s.closingArea);
    for (auto _ : state) {
        LandMask cut = editedLandMask(land(), channels, 300.0, areas, "canals, straits closed");
        benchmark::DoNotOptimize(cut);
    }
}
BENCHMARK(BM_CutCanalsAndCloseAllStraits)->Unit(benchmark::kMillisecond);

void BM_CopyLandUnedited(benchmark::State& state)
{
    // The LandMask constructor alone (edge index), the floor of any edit.
    for (auto _ : state) {
        LandMask copy(land().polygons(), "copy");
        benchmark::DoNotOptimize(copy);
    }
}
BENCHMARK(BM_CopyLandUnedited)->Unit(benchmark::kMillisecond);

// Reading and indexing the shipped 1:50m land (1420 polygons): what the first
// plan of a process pays, before the planner's per-file cache holds it.
void BM_LoadShippedLand(benchmark::State& state)
{
    const std::string path = defaultLandPath();
    for (auto _ : state)
        benchmark::DoNotOptimize(LandMask::load(path).vertexCount());
}
BENCHMARK(BM_LoadShippedLand)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
