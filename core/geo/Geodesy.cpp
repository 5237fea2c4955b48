#include "geo/Geodesy.h"

#include <geodesic.h>

#include <stdexcept>

namespace passage::core {
namespace {

const geod_geodesic& wgs84()
{
    static const geod_geodesic g = [] {
        geod_geodesic geod{};
        geod_init(&geod, 6378137.0, 1.0 / 298.257223563);
        return geod;
    }();
    return g;
}

} // namespace

GeodesicInverse geodesicInverse(const LatLon& from, const LatLon& to)
{
    double s12 = 0.0, azi1 = 0.0, azi2 = 0.0;
    geod_inverse(&wgs84(), from.lat_deg, from.lon_deg, to.lat_deg, to.lon_deg, &s12, &azi1, &azi2);
    return {s12, normaliseBearing(azi1), normaliseBearing(azi2)};
}

LatLon geodesicDirect(const LatLon& from, double bearing_deg, double distance_m, double* finalBearing_deg)
{
    double lat2 = 0.0, lon2 = 0.0, azi2 = 0.0;
    geod_direct(&wgs84(), from.lat_deg, from.lon_deg, bearing_deg, distance_m, &lat2, &lon2, &azi2);
    if (finalBearing_deg)
        *finalBearing_deg = normaliseBearing(azi2);
    return {lat2, normaliseLongitude(lon2)};
}

std::vector<LatLon> geodesicLine(const LatLon& from, const LatLon& to, int segments)
{
    if (segments < 1)
        throw std::invalid_argument("geodesicLine: segments must be at least 1");
    geod_geodesicline line{};
    geod_inverseline(&line, &wgs84(), from.lat_deg, from.lon_deg, to.lat_deg, to.lon_deg, 0U);
    std::vector<LatLon> points;
    points.reserve(static_cast<size_t>(segments) + 1);
    for (int i = 0; i <= segments; ++i) {
        double lat = 0.0, lon = 0.0;
        geod_position(&line, line.s13 * i / segments, &lat, &lon, nullptr);
        points.push_back({lat, normaliseLongitude(lon)});
    }
    points.front() = {from.lat_deg, normaliseLongitude(from.lon_deg)};
    points.back() = {to.lat_deg, normaliseLongitude(to.lon_deg)};
    return points;
}

LatLon geodesicInterpolate(const LatLon& from, const LatLon& to, double fraction)
{
    geod_geodesicline line{};
    geod_inverseline(&line, &wgs84(), from.lat_deg, from.lon_deg, to.lat_deg, to.lon_deg, 0U);
    double lat = 0.0, lon = 0.0;
    geod_position(&line, line.s13 * fraction, &lat, &lon, nullptr);
    return {lat, normaliseLongitude(lon)};
}

} // namespace passage::core
