#pragma once

// The per-format readers behind routeFromText (RouteReader.h). Each throws
// InputError naming `where` and the place; none calls validateRoute itself:
// finishRoute does, once, for all of them.

#include "routefiles/Route.h"

#include <string>

namespace passage::core {

Route rtzRouteFromText(const std::string& text, const std::string& where);
Route gpxRouteFromText(const std::string& text, const std::string& where);
Route geoJsonRouteFromText(const std::string& text, const std::string& where);
Route kmlRouteFromText(const std::string& text, const std::string& where);
Route csvRouteFromText(const std::string& text, const std::string& where);

/// Throws InputError "<place>latitude/longitude ... out of range" unless the
/// position is in range; returns it with the longitude in [-180, 180).
LatLon checkedPosition(double lat_deg, double lon_deg, const std::string& place);

/// Fills eta_h from the absolute ETAs where only those were read (relative to
/// the route's departure time, or the first waypoint's time when there is
/// none), then validates the route.
void finishRoute(Route& route, const std::string& where);

} // namespace passage::core
