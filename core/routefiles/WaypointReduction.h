#pragma once

#include "routefiles/Route.h"

namespace passage::core {

/// When consecutive legs may be merged into one for the bridge.
struct ReductionSettings {
    /// Each merged leg's initial course must agree with the course of the
    /// merged geodesic at that point within this.
    double courseTolerance_deg = 2.0;
    /// Each merged leg's rpm must agree with the first merged leg's rpm within
    /// this (legs without rpm merge only with legs without rpm).
    double rpmTolerance = 0.5;
    /// A dropped waypoint must lie within this of the point at the same
    /// along-track fraction of the merged geodesic (bounds cross-track and
    /// along-track error together, so ETAs at dropped points stay close).
    double maxDeviation_nm = 1.0;
    /// Longest merged leg; 0 = no limit. ECDIS route checks often want
    /// waypoints at least every few hundred miles on ocean passages.
    double maxLegLength_nm = 0.0;
};

/// A route with the same first and last waypoints and fewer in between:
/// runs of legs that keep course and rpm within the tolerances become one
/// geodesic leg. A merged leg carries the sum of its legs' fuel, their
/// duration-weighted mean rpm, speed through water and power, the speed over
/// ground that covers its geodesic length in their summed time (so an ECDIS
/// recomputing ETAs from speed and distance gets the plan's ETAs), and the
/// lowest and highest speed met. Kept waypoints keep their ETAs.
Route reduceWaypoints(const Route& route, const ReductionSettings& settings = {});

} // namespace passage::core
