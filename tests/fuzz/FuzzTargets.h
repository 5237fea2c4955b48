#pragma once
// The bodies of the fuzz harnesses, shared with the test that replays
// tests/data/fuzz/ (test_cli_badinput_fuzz_replay.cpp): each feeds bytes to
// one parser the way passage-cli does and accepts a result or an InputError.
// Anything else (a crash, a sanitizer report, another exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

namespace passage::fuzz {

/// The first line is a --set KEY=VALUE, the rest a voyage file.
void voyageWithSetting(const std::uint8_t* data, std::size_t size);
/// An RTZ route (any version).
void rtz(const std::uint8_t* data, std::size_t size);
/// An RTZP package (ZIP), opened from a file as readRoute opens one.
void rtzp(const std::uint8_t* data, std::size_t size);
void gpx(const std::uint8_t* data, std::size_t size);
void geoJson(const std::uint8_t* data, std::size_t size);
void kml(const std::uint8_t* data, std::size_t size);
void csv(const std::uint8_t* data, std::size_t size);
/// A forecast file opened through GDAL and every variable read, as a plan
/// opens it: NetCDF/HDF first in passage-forecast-probe (ForecastProbe.h),
/// so a libhdf5 crash is an InputError here, not a finding.
void forecast(const std::uint8_t* data, std::size_t size);

/// The target of a name (voyage, rtz, rtzp, gpx, geojson, kml, csv,
/// forecast); nullptr for another.
using Target = void (*)(const std::uint8_t*, std::size_t);
Target targetNamed(const std::string& name);

} // namespace passage::fuzz
