#pragma once

#include <string>

namespace passage::core {

/// A damaged NetCDF-4/HDF5 file can crash libhdf5 inside GDAL's netCDF
/// driver (a SIGSEGV in GDALOpenEx: tests/data/fuzz/forecast/), which no
/// exception can catch. So ForecastFile::open reads such a file once in a
/// process of its own first, the probe `passage-forecast-probe FILE`, and
/// turns a crash there into an InputError naming the file.
///
/// Why a separate executable started with posix_spawn, not fork(): the GUI
/// reads forecasts on a worker thread of a multithreaded Qt process, where a
/// forked child may only do async-signal-safe work (GDAL's and malloc's locks
/// may be held by another thread at the fork); exec'ing a fresh program
/// avoids that, and posix_spawn (vfork + exec in glibc) is safe from any
/// thread. What it costs: bench_forecast_probe.
///
/// Which files: NetCDF classic (CDF\1, \2, \5), HDF5 (signature at offset 0,
/// 512, 1024 or 2048) and HDF4 — the formats GDAL hands to libnetcdf and
/// libhdf5. GRIB files are not probed: GDAL's GRIB reader is its own code,
/// fuzzed in-process by tests/fuzz/fuzz_forecast without a crash.
bool readsThroughNetcdfOrHdf(const std::string& path);

/// Runs the probe on `path` and waits for it, at most 60 s + 2 s per MB of
/// file. Returns when the probe read the file or refused it as bad input (the
/// caller then opens it itself and meets the same InputError); throws
/// InputError naming the file when the probe died by a signal, ended with
/// another status (a sanitizer report), or was killed at the time limit.
void requireReadableInAChildProcess(const std::string& path);

/// The probe: $PASSAGE_FORECAST_PROBE, else the installed one
/// (<libexecdir>/passage/passage-forecast-probe), else the one in the build
/// tree. InputError when none exists.
std::string forecastProbePath();

/// The body of passage-forecast-probe: opens `path` in this process and reads
/// every variable, as a plan may. Exit status: 0 read, 2 InputError,
/// 3 another exception; a crash is the process's death.
int probeForecastInThisProcess(const std::string& path);

} // namespace passage::core
