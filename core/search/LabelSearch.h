#pragma once

#include "search/ArcCosts.h"
#include "search/LagrangianBound.h"
#include "search/SearchSettings.h"

#include <functional>
#include <vector>

namespace passage::core {

struct LabelSearchResult {
    bool found = false;          ///< a path better than the incumbent was found
    bool cancelled = false;
    bool exhausted = false;      ///< stopped at maxLabels without an answer
    double fuel_kg = kInfinity;
    double time_s = kInfinity;
    std::vector<PathStep> path;
    long long expanded = 0;      ///< labels taken from the queue
};

struct LabelSearchOptions {
    SearchKind kind = SearchKind::AStar;
    double timeLimit_s = 0.0;
    /// Only paths burning less than this are sought (the caller keeps the
    /// path that set it); kInfinity for none.
    double incumbent_kg = kInfinity;
    /// Least time to go (always used) and the Lagrangian fuel bound.
    const LagrangianBound* bound = nullptr;
    /// Drop labels whose Lagrangian bound cannot beat the incumbent. The
    /// paper's A* runs without it, as the paper did.
    bool pruneWithBound = true;
    /// Labels that cannot beat the incumbent by more than this fraction are
    /// dropped: the answer is then proven within it of the optimum. 0 asks
    /// for the exact optimum.
    double relativeTolerance = 0.0;
    /// The search gives up (exhausted) after creating this many labels.
    long long maxLabels = 3'000'000;
    /// Called every few thousand expansions; return false to cancel.
    std::function<bool()> keepGoing;
};

/// Exact time-limited least-fuel path by best-first label setting.
///
/// A label is (node, time, fuel); labels at a node are kept Pareto-minimal
/// in (time, fuel), and a label is dropped when it cannot meet the time limit
/// (least time to go) or cannot beat the incumbent (Lagrangian bound). The
/// queue is ordered by fuel + h:
/// - Dijkstra: h = 0;
/// - A*: h = the larger of (least fuel per metre over every edge and
///   option) × the geodesic distance left, and the Lagrangian bound on the
///   fuel to go with the time left: neither overestimates, so the first
///   label to reach the arrival is optimal;
/// - paper A*: h = the fuel per metre of the edge just sailed × distance
///   left, the paper's heuristic; it can overestimate, so its route need
///   not be optimal.
///
/// With a sea that changes in time each edge is costed at the label's time;
/// dominance then assumes that arriving earlier on less fuel is never worse.
LabelSearchResult labelSearch(const ArcCosts& costs, const LabelSearchOptions& options);

} // namespace passage::core
