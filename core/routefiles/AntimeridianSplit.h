#pragma once

#include "geo/LatLon.h"

#include <vector>

namespace passage::core {

/// A polyline (legs drawn straight in longitude/latitude, as GeoJSON and
/// KML lines are) cut where it crosses the 180° meridian, RFC 7946 §3.1.9:
/// each part ends on +180 or -180 at the interpolated crossing and the next
/// starts there on the other side. Longitudes in [-180, 180] on output; one
/// part when the line does not cross. Parts of fewer than two positions
/// (a route starting exactly on the meridian) are dropped.
std::vector<std::vector<LatLon>> splitAtAntimeridian(const std::vector<LatLon>& line);

/// Joins parts written by splitAtAntimeridian (or any tool that does the
/// same): where one part ends and the next starts on the meridian at the same
/// latitude, the two become one position (longitude -180).
std::vector<LatLon> joinAntimeridianParts(const std::vector<std::vector<LatLon>>& parts);

} // namespace passage::core
