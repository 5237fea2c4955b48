#pragma once
// A plan's work, estimated from the voyage before any of it is done, and the
// limit a plan is held to unless the voyage asks for more ("max_work").
// Every grid setting may be inside its own range while together they ask
// for years of work (2000 stages × 1001 nodes × 201 steps × 81 levels); the
// planner refuses such a voyage at once, with the figure and the limit.
#include "voyage/Voyage.h"

#include <string>

namespace passage::core {

/// The work of one strategy's search: legs of the grid (stages × nodes a
/// stage × steps from a node) times the speed or rpm levels tried on each.
struct WorkEstimate {
    double stages = 0.0;
    double nodesPerStage = 0.0;
    double stepsPerNode = 0.0;
    double levels = 0.0;
    double legLevels() const { return stages * nodesPerStage * stepsPerNode * levels; }
};

/// The estimate for `voyage` over a base route `baseRouteLength_nm` long
/// (grid keys the voyage leaves out sized as resolveGrid sizes them). The
/// levels are the larger of its rpm and speed ranges.
WorkEstimate estimateWork(const Voyage& voyage, double baseRouteLength_nm);

/// Throws InputError with the estimate, its factors and the limit when the
/// estimate exceeds voyage.maxWork (kDefaultMaxWork unless the voyage's
/// "max_work" says otherwise).
void requireWorkWithinLimit(const Voyage& voyage, double baseRouteLength_nm);

} // namespace passage::core
