#pragma once
// Refinement towards the continuous optimum: after the coarse solve, each
// strategy that chooses its route is solved again on a finer and narrower
// corridor along its own answer, round after round, until a round gains less
// than the voyage's refinement.tolerance_pct.
#include "environment/Environment.h"
#include "grid/RouteGrid.h"
#include "land/LandMask.h"
#include "plan/Plan.h"
#include "strategy/StrategySolver.h"
#include "voyage/Voyage.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace passage::core {

/// What refining needs besides the results.
struct RefinementContext {
    /// The voyage: its refinement settings, grid.max_lateral_step, distance
    /// off the coast and samples per leg.
    const Voyage* voyage = nullptr;
    LandMaskPtr land;                ///< null when the voyage plans without land
    EnvironmentPtr environment;      ///< a refined corridor it does not cover is not solved
    /// Points a refined grid keeps to its centre node, as the voyage's own
    /// grid does: departure, arrival, via-points, canal vertices.
    std::vector<LatLon> pinned;
    ResolvedGrid coarseShape;        ///< of the voyage's own grid
    StrategyContext solve;           ///< settings, legs and threads; the graphs are each round's
};

/// The strategies refinement solves again: those that choose their route
/// (fixed-speed, fixed-rpm, variable-rpm). The great-circle ones sail one line.
bool refinable(Strategy strategy);

/// The grid shape of the round after one of `previous` shape: stages half as
/// long (not below kMinStageLength_nm), lateral spacing a third, as many
/// lateral nodes (so the band narrows to a third), the same lateral step.
ResolvedGrid refinedShape(const ResolvedGrid& previous);

/// The corridor of one round along `route` (the previous answer's waypoints,
/// departure to arrival), with `shape`'s lateral nodes, spacing and step, and
/// its stage length or half the route's longest leg, whichever is longer (so
/// each leg is cut in two at most: the stages about double). Waypoints at `context.pinned` keep only their centre node; nodes
/// and legs are checked against the land exactly as the voyage's own grid
/// (nodeAtSea, legAtSea, with each segment's distance to land as its
/// clearance). The route's own legs are always in it. Null when keepGoing()
/// returned false.
std::shared_ptr<const RouteGrid> refinedGrid(const std::vector<LatLon>& route, const ResolvedGrid& shape,
                                             const RefinementContext& context, const std::function<bool()>& keepGoing);

/// `coarse` refined round by round while a round lowers the fuel by at least
/// the tolerance, at most max_rounds. Each round costs the previous answer's
/// route again on its own finer legs (with one sample of the sea per leg, a
/// coarse leg's cost is not that of the same water on finer legs), solves
/// the refined corridor, and keeps the cheaper of the two: a round never
/// makes the answer worse on the legs it is reported on. A round's gain,
/// held against the tolerance, is of the kept figure against the previous
/// round's, each on its own legs. The result
/// carries the last kept round's bound and gap (over its own grid), the
/// solve time and expanded nodes of all rounds, and a note ("refined 2
/// rounds: −4.508 %, −0.252 %; against the previous route on the same legs:
/// −8.226 %, −3.965 % ..."); `record` gets each round.
/// Nullopt when progress(fraction of this refinement) returned false.
std::optional<StrategyResult> refineResult(const StrategyResult& coarse, const RefinementContext& context,
                                           ResultRefinement& record, const std::function<bool(double)>& progress);

/// Refines every feasible refinable result of `solved` in place and appends
/// what each refinement did to `records`. The plan's progress runs from
/// `fromFraction` to 1 ("refining fixed-rpm"); false when it asked to stop.
bool refineResults(std::vector<StrategyResult>& solved, const RefinementContext& context,
                   const ProgressCallback& progress, double fromFraction, std::vector<ResultRefinement>& records);

/// A result's "refinement" in the plan's JSON: coarse fuel, each round's
/// grid, own fuel, kept fuel and change, and why it stopped early.
nlohmann::json refinementToJson(const ResultRefinement& refinement);

} // namespace passage::core
