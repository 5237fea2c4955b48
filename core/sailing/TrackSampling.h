#pragma once

#include "geo/LatLon.h"
#include "sailing/LegModel.h"
#include "sailing/SailingSettings.h"

#include <vector>

namespace passage::core {

/// The stage lines of the paper's grid (model.md §6): the great circle from
/// departure to arrival cut into `stages` equal parts, and at each inner
/// stage point the geodesic across the track, as RouteGrid lays its nodes.
/// A grid node lies on its stage's line, so a grid leg runs from one line
/// to the next.
class StageLines {
public:
    StageLines(const LatLon& departure, const LatLon& arrival, int stages);

    int stages() const { return static_cast<int>(centre_.size()) - 1; }
    /// How far `p` lies ahead of inner line k (1 … stages-1) along the track
    /// there, metres: negative before it, 0 on it.
    double ahead_m(int line, const LatLon& p) const;

private:
    std::vector<LatLon> centre_;
    std::vector<double> track_deg_;
};

/// The legs of `track` (waypoints in order) as the sea is read along it:
/// with SeaReading::Distance each leg by makeLegGeometry; with
/// SeaReading::Stage the route is cut where it crosses the stage lines, and
/// every piece between two cuts (or a cut and a waypoint) is sailed in the
/// sea at the midpoint, by distance along the route, of the part between
/// its two stage lines. A leg split at a waypoint inside a stage therefore
/// meets the same sea as the whole leg. `lines` is required with Stage.
std::vector<LegGeometry> trackGeometry(const std::vector<LatLon>& track, const SeaSampling& sampling,
                                       const StageLines* lines = nullptr);

} // namespace passage::core
