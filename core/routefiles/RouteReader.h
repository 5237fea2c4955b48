#pragma once

#include "routefiles/Route.h"
#include "routefiles/RouteFormat.h"

#include <string>

namespace passage::core {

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
