#pragma once

#include "geo/LatLon.h"

#include <vector>

namespace passage::core {

/// Geodesics on the WGS84 ellipsoid through PROJ's geodesic.h (Karney's
/// algorithms). All functions handle the 180° meridian: inputs may use any
/// longitude convention, outputs are in [-180, 180).
struct GeodesicInverse {
    double distance_m = 0.0;
    double initialBearing_deg = 0.0; ///< true bearing at the first point, [0, 360)
    double finalBearing_deg = 0.0;   ///< true bearing at the second point, [0, 360)
};

GeodesicInverse geodesicInverse(const LatLon& from, const LatLon& to);

/// The point at distance_m along bearing_deg from `from`; the bearing on
/// arrival is returned through finalBearing_deg when given.
LatLon geodesicDirect(const LatLon& from, double bearing_deg, double distance_m,
                      double* finalBearing_deg = nullptr);

/// segments + 1 points equally spaced in distance along the geodesic.
std::vector<LatLon> geodesicLine(const LatLon& from, const LatLon& to, int segments);

/// The point at fraction f (0..1) of the geodesic from `from` to `to`.
LatLon geodesicInterpolate(const LatLon& from, const LatLon& to, double fraction);

} // namespace passage::core
