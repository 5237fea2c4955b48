#pragma once

#include "strategy/StrategyResult.h"
#include "search/RouteGraph.h"
#include "sailing/LegModel.h"
#include "strategy/StrategySettings.h"

#include <functional>
#include <string>
#include <vector>

namespace passage::core {

/// Thrown inside a solve when the progress callback asks to stop.
struct SolveCancelled {};

/// What every strategy solve needs. The graphs and the leg model are built
/// once per voyage and shared.
struct StrategyContext {
    StrategySettings settings;
    const LegModel* legs = nullptr;
    const RouteGraph* routeGraph = nullptr;        ///< the full grid
    const RouteGraph* greatCircleGraph = nullptr;  ///< lateral 0 only
    int threads = 1;
    /// fraction in [0,1] of this strategy, and the gap between the best path
    /// so far and the lower bound (percent of the path's fuel; NaN before
    /// there is one); return false to cancel.
    std::function<bool(double fraction, double gap_pct)> progress;
};

/// A solved path with the level it was sailed at, kept so that a later
/// strategy can start from it (variable-rpm starts from fixed-rpm).
struct SolvedPath {
    std::vector<int> edges;
    std::vector<double> rpm;   ///< per edge
    double fuel_kg = 0.0;
};

/// Solves one strategy exactly over its discretisation.
/// `seed`, when given, is a feasible variable-rpm path (the fixed-rpm
/// answer), so variable-rpm can never come out worse than fixed-rpm.
StrategyResult solveStrategy(Strategy strategy, const StrategyContext& context,
                             const SolvedPath* seed = nullptr, SolvedPath* solved = nullptr);

} // namespace passage::core
