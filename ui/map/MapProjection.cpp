#include "map/MapProjection.h"

#include <algorithm>
#include <cmath>

namespace passage::ui {

using core::kDegToRad;
using core::kRadToDeg;
using core::kPi;

double MercatorProjection::y(double lat_deg) const
{
    const double lat = std::clamp(lat_deg, -maxLatitude_deg(), maxLatitude_deg()) * kDegToRad;
    return std::log(std::tan(kPi / 4.0 + lat / 2.0)) * kRadToDeg;
}

double MercatorProjection::latitude_deg(double y) const
{
    const double lat = (2.0 * std::atan(std::exp(y * kDegToRad)) - kPi / 2.0) * kRadToDeg;
    return std::clamp(lat, -maxLatitude_deg(), maxLatitude_deg());
}

double EquirectangularProjection::y(double lat_deg) const
{
    return std::clamp(lat_deg, -90.0, 90.0);
}

double EquirectangularProjection::latitude_deg(double y) const
{
    return std::clamp(y, -90.0, 90.0);
}

const MapProjection& projectionFor(ProjectionKind kind)
{
    static const MercatorProjection mercator;
    static const EquirectangularProjection equirect;
    return kind == ProjectionKind::Mercator ? static_cast<const MapProjection&>(mercator)
                                            : static_cast<const MapProjection&>(equirect);
}

QString projectionName(ProjectionKind kind)
{
    return projectionFor(kind).name();
}

} // namespace passage::ui
