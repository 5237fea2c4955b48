#pragma once

#include "routefiles/Route.h"
#include "routefiles/RouteFormat.h"

#include <cstdint>
#include <string>

namespace passage::core {

/// The largest .rtz an .rtzp package may inflate to (32 MiB: a route of
/// about 100 000 waypoints), and the largest inflation ratio once an entry is
/// past kRtzpRatioFreeBytes (route XML packs 10-30 times): both refused
/// before the entry is inflated, so a ZIP bomb costs nothing.
inline constexpr std::uint64_t kMaxRtzpEntryBytes = 32ull * 1024 * 1024;
inline constexpr std::uint64_t kRtzpRatioFreeBytes = 1ull * 1024 * 1024;
inline constexpr std::uint64_t kMaxRtzpRatio = 100;

/// A leg shorter than this (about 2 m) has two waypoints at one place; one
/// longer (nine tenths of the way to the antipode) has no single great circle
/// a reader and a writer would agree on.
inline constexpr double kMinLegLength_nm = 0.001;
inline constexpr double kMaxLegLength_nm = 9720.0;

/// Reads a route file, the format taken from the extension (.rtz, .rtzp,
/// .gpx, .geojson/.json, .kml, .csv). An .rtzp package (ZIP) must hold one
/// .rtz at its root; attachments are ignored. Throws InputError naming the file, the place
/// (line, element, waypoint) and what was expected for: a missing or empty
/// file, malformed XML/JSON/CSV, a wrong RTZ namespace, fewer than two
/// waypoints, latitudes or longitudes out of range. Longitudes come back in
/// [-180, 180).
Route readRoute(const std::string& path);
Route readRoute(const std::string& path, RouteFormat format);

/// The same from text in memory; `where` names the source in messages.
/// Rtz10 and Rtz11 both read any RTZ version (1.0, 1.1, 1.2).
Route routeFromText(const std::string& text, RouteFormat format, const std::string& where);

} // namespace passage::core
