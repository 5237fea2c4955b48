#include "plan/ShipPosition.h"

#include "geo/Geodesy.h"

#include <algorithm>
#include <cmath>

namespace passage::core {

std::optional<ShipPosition> shipPositionAt(const StrategyResult& route, double time_h)
{
    if (route.legs.empty() || !std::isfinite(time_h))
        return std::nullopt;
    const std::vector<Leg>& legs = route.legs;
    ShipPosition s;
    const Leg& last = legs.back();
    if (time_h >= last.start_h + last.duration_h) {
        s.leg = int(legs.size()) - 1;
        s.position = last.to;
        s.course_deg = geodesicInverse(last.from, last.to).finalBearing_deg;
        s.sog_kn = last.sog_kn;
        s.rpm = last.rpm;
        s.arrived = true;
        return s;
    }
    // The first leg whose end lies after time_h (legs are in sailing order).
    const auto it = std::upper_bound(legs.begin(), legs.end(), time_h,
                                     [](double t, const Leg& l) { return t < l.start_h + l.duration_h; });
    const Leg& leg = *it;
    s.leg = int(it - legs.begin());
    const double f = leg.duration_h > 0.0 ? std::clamp((time_h - leg.start_h) / leg.duration_h, 0.0, 1.0) : 0.0;
    const GeodesicInverse inv = geodesicInverse(leg.from, leg.to);
    double bearing = inv.initialBearing_deg;
    s.position = f > 0.0 ? geodesicDirect(leg.from, inv.initialBearing_deg, f * inv.distance_m, &bearing) : leg.from;
    s.course_deg = normaliseBearing(bearing);
    s.sog_kn = leg.sog_kn;
    s.rpm = leg.rpm;
    return s;
}

} // namespace passage::core
