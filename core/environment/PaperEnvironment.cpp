#include "environment/PaperEnvironment.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace passage::core {

PaperEnvironment::PaperEnvironment(const Settings& settings) : settings_(settings) {}

double PaperEnvironment::beaufort(const LatLon& p) const
{
    const double lon = normaliseLongitude(p.lon_deg);
    const double scale = settings_.anglesInRadians ? 1.0 : kDegToRad;
    // std::round rounds half away from zero, as model.md §5 asks.
    const double bn = 3.0 + std::round(3.3 * std::cos(p.lat_deg * scale) * std::sin(lon * scale));
    return std::clamp(bn, 0.0, 12.0);
}

Conditions PaperEnvironment::at(const LatLon& p, double) const
{
    Conditions c;
    c.beaufort = beaufort(p);
    // Tangent of the ellipse (x/a)² + (y/b)² = r² through the point, in the
    // (longitude°, latitude°) plane, clockwise: x = a r sin φ, y = b r cos φ.
    const double x = longitudeDifference(settings_.centreLon_deg, p.lon_deg);
    const double y = p.lat_deg - settings_.centreLat_deg;
    const double a = settings_.semiAxisLon_deg;
    const double b = settings_.semiAxisLat_deg;
    const double dx = a * y / b;   // d(lon°)/dφ up to the common factor r
    const double dy = -b * x / a;  // d(lat°)/dφ
    // A degree of longitude is cos(lat) as long on the ground as one of latitude.
    const double east = dx * std::cos(p.lat_deg * kDegToRad);
    const double north = dy;
    const double norm = std::hypot(east, north);
    if (norm > 1e-12) {
        c.currentEast_mps = settings_.currentSpeed_mps * east / norm;
        c.currentNorth_mps = settings_.currentSpeed_mps * north / norm;
    }
    return c;
}

std::string PaperEnvironment::describe() const
{
    std::ostringstream s;
    s << "paper analytic field: BN = 3 + round(3.3 cos(lat) sin(lon)) with angles in "
      << (settings_.anglesInRadians ? "radians" : "degrees") << "; gyre current " << settings_.currentSpeed_mps
      << " m/s around " << settings_.centreLat_deg << "N " << settings_.centreLon_deg << "E (semi-axes "
      << settings_.semiAxisLon_deg << " deg lon, " << settings_.semiAxisLat_deg << " deg lat)";
    return s.str();
}

} // namespace passage::core
