#pragma once

#include <cmath>

namespace passage::core {

/// A geographic position in degrees, WGS84. Longitude is kept in [-180, 180)
/// by the functions that produce positions; callers may pass any longitude.
struct LatLon {
    double lat_deg = 0.0;
    double lon_deg = 0.0;
};

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
inline constexpr double kMetresPerNauticalMile = 1852.0;
inline constexpr double kMpsPerKnot = 1852.0 / 3600.0;
inline constexpr double kGravity_mps2 = 9.80665;

/// Wraps a longitude into [-180, 180).
inline double normaliseLongitude(double lon_deg)
{
    double l = std::fmod(lon_deg + 180.0, 360.0);
    if (l < 0.0)
        l += 360.0;
    return l - 180.0;
}

/// Signed smallest difference b - a of two longitudes, in (-180, 180].
inline double longitudeDifference(double a_deg, double b_deg)
{
    double d = normaliseLongitude(b_deg - a_deg);
    return d == -180.0 ? 180.0 : d;
}

/// Wraps an angle into [0, 360).
inline double normaliseBearing(double deg)
{
    double b = std::fmod(deg, 360.0);
    return b < 0.0 ? b + 360.0 : b;
}

} // namespace passage::core
