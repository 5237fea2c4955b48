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

struct PlanCanal {
    std::string id;
    std::string name;
    std::vector<LatLon> path;
    bool open = true;
    std::string whyClosed;   ///< empty when open
    bool used = false;       ///< the base route goes through it
};

struct PlanArea {
    std::string name;
    std::vector<std::vector<LatLon>> rings;   ///< outer ring, then holes
};

/// One round of refining a result (plan/Refinement.h): the grid it solved
/// on and what came of it.
struct RefinementRound {
    int stages = 0;
    int lateralNodes = 0;             ///< per side
    double lateralSpacing_nm = 0.0;
    /// The previous answer's route costed on this round's finer legs (the
    /// two fuels are of the same legs, the previous answer's own are not).
    double previousFuel_t = kNaN;
    double solvedFuel_t = kNaN;       ///< the round's own answer; NaN when it found none
    double fuel_t = kNaN;             ///< kept: the lesser of the two
    /// fuel_t against the previous round's (the coarse answer's), each on
    /// its own legs: what the answer's figure gained; refinement stops when
    /// it gains less than the tolerance. Positive when finer legs find the
    /// sea worse than the coarse legs sampled it.
    double change_pct = 0.0;
    double sameLegsChange_pct = 0.0;  ///< fuel_t against previousFuel_t, ≤ 0
};

/// What refinement did to one strategy's result.
struct ResultRefinement {
    Strategy strategy = Strategy::FixedSpeed;
    double coarseFuel_t = kNaN;       ///< the result of the voyage's own grid
    std::vector<RefinementRound> rounds;
    /// Why it stopped before max_rounds (a round gained less than the
    /// tolerance, the refined corridor left the forecast); empty when not.
    std::string stoppedBecause;
};

/// Everything a run produced. Writers and map layers read this, never
/// recompute it.
struct Plan {
    Voyage voyage;
    std::vector<StrategyResult> results;
    /// The corridor's spine, at its stage points: the great circle where it
    /// is at sea (the paper's baseline), else the shortest sea route round
    /// the land, through straits and open canals (plan/BaseRoute.h).
    std::vector<LatLon> baseRoute;
    bool baseRouteIsGreatCircle = true;
    /// Canals the voyage could use, to draw: open ones and those closed by
    /// the user or too small for the ship (with why).
    std::vector<PlanCanal> canals;
    /// Areas the route keeps out of (closed straits, the user's areas).
    std::vector<PlanArea> closedAreas;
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
    /// One per result that was refined (the voyage's "refinement").
    std::vector<ResultRefinement> refinements;

    /// The refinement of a planned strategy's result; null when not refined.
    const ResultRefinement* refinementOf(Strategy strategy) const
    {
        for (const ResultRefinement& r : refinements)
            if (r.strategy == strategy)
                return &r;
        return nullptr;
    }
    const StrategyResult* find(Strategy strategy) const;
    /// By the name written to files: "fixed-rpm", or an imported route's name.
    const StrategyResult* find(const std::string& name) const;
};

} // namespace passage::core
