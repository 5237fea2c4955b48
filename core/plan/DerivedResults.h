#pragma once

#include "environment/Environment.h"
#include "geo/LatLon.h"
#include "grid/RouteGrid.h"
#include "land/LandMask.h"
#include "plan/Planner.h"
#include "search/RouteGraph.h"
#include "voyage/Voyage.h"

#include <vector>

namespace passage::core {

/// What is derived from a plan, computed here once so that the window, the
/// map and the writers read the same numbers instead of each working them out.

/// A route's fuel against the plan's reference (the great circle at fixed
/// rpm), in percent; NaN when the route is infeasible or the plan has no
/// feasible reference. The planner fills StrategyResult::relativeFuel_pct
/// with this; imported routes shown beside a plan use it too.
double relativeFuel_pct(const StrategyResult& result, const Plan& plan);

/// The nodes of `grid` a route may pass, whose forecast coverage the
/// planner requires: the usable nodes (RouteGrid::usable), less those `land`
/// puts on land when it is given (a grid built without land marks none).
std::vector<LatLon> seaCorridor(const RouteGrid& grid, const LandMask* land = nullptr);

/// A leg that the hard limits close, with the limits it breaks
/// (SeaLimits::broken bits: 1 max BN, 2 max wave height).
struct ClosedLeg {
    LatLon from;
    LatLon to;
    int broken = 0;
};

/// The legs of `graph` that `limits` close at `time_s` after departure: a
/// leg is closed when the conditions at one of its sample points break a
/// limit, as in the solve (LegModel::limitsBroken). In edge order.
std::vector<ClosedLeg> closedLegs(const RouteGraph& graph, const SeaLimits& limits, const Environment& environment,
                                  double time_s);

/// The same over the graph the plan's strategies were solved on (sea legs
/// only, Plan::graph) with the plan's limits; empty when the plan has no
/// graph or no limits.
std::vector<ClosedLeg> closedLegs(const Plan& plan, const Environment& environment, double time_s);

} // namespace passage::core
