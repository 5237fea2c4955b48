// What reading a NetCDF forecast in passage-forecast-probe first costs
// (core/environment/ForecastProbe.h): ForecastFile::open with the probe
// against openInThisProcess, on the repository's CMEMS/GFS NetCDF-4 sample
// (tests/data/forecast/reduced_testdata_weather.nc, 8 variables, 315 KB),
// and the probe's own start-up (a file it refuses at once).
#include "environment/ForecastFile.h"
#include "environment/ForecastProbe.h"

#include <benchmark/benchmark.h>

using namespace passage::core;

namespace {

const std::string kNetcdf = std::string(PASSAGE_TEST_DATA_DIR) + "/forecast/reduced_testdata_weather.nc";

void BM_OpenNetcdfInThisProcess(benchmark::State& state)
{
    for (auto _ : state) {
        ForecastFile file = ForecastFile::openInThisProcess(kNetcdf);
        benchmark::DoNotOptimize(file);
    }
}
BENCHMARK(BM_OpenNetcdfInThisProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OpenNetcdfWithProbe(benchmark::State& state)
{
    for (auto _ : state) {
        ForecastFile file = ForecastFile::open(kNetcdf);
        benchmark::DoNotOptimize(file);
    }
}
BENCHMARK(BM_OpenNetcdfWithProbe)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The probe's start-up alone: loading libgdal and its libraries, and
/// GDALAllRegister, for a file it refuses before opening (not NetCDF).
void BM_ProbeStartUp(benchmark::State& state)
{
    const std::string notForecast = std::string(PASSAGE_TEST_DATA_DIR) + "/fuzz/README.md";
    for (auto _ : state)
        requireReadableInAChildProcess(notForecast);
}
BENCHMARK(BM_ProbeStartUp)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
