#include "grid/RouteGrid.h"

#include "geo/Geodesy.h"
#include "util/Error.h"

namespace passage::core {

RouteGrid::RouteGrid(const LatLon& departure, const LatLon& arrival, const GridSettings& s,
                     const std::function<bool(const LatLon&)>& usable)
    : stages_(s.stages), lateral_(s.lateralNodes), maxStep_(s.maxLateralStep)
{
    if (stages_ < 1)
        throw InputError("grid.stages: expected at least 1, got " + std::to_string(stages_));
    if (lateral_ < 0)
        throw InputError("grid.lateral_nodes: expected 0 or more, got " + std::to_string(lateral_));
    gcDistance_m_ = geodesicInverse(departure, arrival).distance_m;
    centre_ = geodesicLine(departure, arrival, stages_);
    nodes_.resize(static_cast<size_t>(nodeCount()));
    usable_.assign(static_cast<size_t>(nodeCount()), 0);
    const double spacing_m = s.lateralSpacing_nm * kMetresPerNauticalMile;
    for (int k = 0; k <= stages_; ++k) {
        const LatLon& c = centre_[static_cast<size_t>(k)];
        // The local track direction at stage k, from the geodesic itself.
        double track_deg = 0.0;
        if (k < stages_)
            track_deg = geodesicInverse(c, centre_[static_cast<size_t>(k + 1)]).initialBearing_deg;
        else
            track_deg = geodesicInverse(centre_[static_cast<size_t>(k - 1)], c).finalBearing_deg;
        for (int i = minLateral(k); i <= maxLateral(k); ++i) {
            LatLon p = c;
            if (i != 0)
                p = geodesicDirect(c, track_deg + (i > 0 ? 90.0 : -90.0), std::abs(i) * spacing_m);
            nodes_[static_cast<size_t>(index(k, i))] = p;
            usable_[static_cast<size_t>(index(k, i))] = (!usable || usable(p)) ? 1 : 0;
        }
    }
}

RouteGrid::RouteGrid(const std::vector<LatLon>& waypoints)
    : stages_(static_cast<int>(waypoints.size()) - 1), lateral_(0), maxStep_(0)
{
    if (waypoints.size() < 2)
        throw InputError("route: expected at least two waypoints, got " + std::to_string(waypoints.size()));
    for (const LatLon& p : waypoints) {
        LatLon q{p.lat_deg, normaliseLongitude(p.lon_deg)};
        centre_.push_back(q);
        nodes_.push_back(q);
    }
    usable_.assign(nodes_.size(), 1);
    gcDistance_m_ = geodesicInverse(waypoints.front(), waypoints.back()).distance_m;
}

} // namespace passage::core
