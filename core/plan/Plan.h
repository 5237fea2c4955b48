#pragma once

// A plan's pieces: Leg, LimitReport and StrategyResult live with the
// strategies that produce them (strategy/StrategyResult.h); the Plan gathers
// them with the voyage they answer.
#include "environment/Environment.h"
#include "geo/LatLon.h"
#include "strategy/StrategyResult.h"
#include "voyage/Voyage.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace passage::core {

class RouteGraph;

/// Progress of a preparation or a solve: fraction in [0, 1] and what is
/// being done. Return false to cancel; the work then stops at its next check
/// (well under 0.1 s).
using ProgressCallback = std::function<bool(double fraction, const std::string& what)>;

/// Everything a run produced. Writers and map layers read this, never
/// recompute it.
struct Plan {
    Voyage voyage;
    std::vector<StrategyResult> results;
    std::vector<LatLon> greatCircle;        ///< stage points of the great circle
    std::string environmentDescription;
    std::vector<DataSource> sources;
    std::vector<std::string> notes;
    std::vector<LimitReport> limits; ///< one per limit the voyage sets, in the order of SeaLimits
    /// The graph the strategies were solved on (sea legs only), for what is
    /// derived from the plan (plan/DerivedResults.h); it keeps its grid alive.
    std::shared_ptr<const RouteGraph> graph;
    /// Fuel of the great circle at fixed rpm, the reference of relative
    /// fuel (solved whether requested or not); NaN when infeasible.
    double referenceFuel_t = kNaN;
    bool cancelled = false;

    const StrategyResult* find(Strategy strategy) const;
    /// By the name written to files: "fixed-rpm", or an imported route's name.
    const StrategyResult* find(const std::string& name) const;
};

} // namespace passage::core
