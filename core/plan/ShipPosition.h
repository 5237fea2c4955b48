#pragma once

#include "geo/LatLon.h"
#include "plan/Plan.h"

#include <optional>

namespace passage::core {

/// Where a ship sailing a planned route is at a given time.
struct ShipPosition {
    LatLon position;
    double course_deg = 0.0;   ///< true course over ground at that point, [0, 360)
    int leg = -1;              ///< index of the leg being sailed (the last one once arrived)
    double sog_kn = 0.0;       ///< the leg's speed over ground
    double rpm = 0.0;          ///< the leg's engine setting
    bool arrived = false;      ///< time_h is at or past the ETA: the arrival point
};

/// The ship's position on `route` at time_h hours after departure. Each leg
/// is sailed at constant speed over ground along its geodesic, so the point
/// is the leg's geodesic at fraction (time_h - start_h) / duration_h. Before
/// departure (time_h < 0) it is the first leg's start; at or after the ETA,
/// the last leg's end with `arrived` set. Nothing for a route without legs
/// (infeasible) or a non-finite time.
std::optional<ShipPosition> shipPositionAt(const StrategyResult& route, double time_h);

} // namespace passage::core
