#include "plan/RouteEvaluation.h"

#include "grid/RouteGrid.h"
#include "search/RouteGraph.h"
#include "sailing/LegModel.h"
#include "strategy/StrategySolver.h"
#include "util/Error.h"

#include <algorithm>
#include <thread>

namespace passage::core {

StrategyResult evaluateRoute(const Voyage& voyageIn, const std::vector<LatLon>& track, Strategy strategy,
                             EnvironmentPtr environment)
{
    if (track.size() < 2)
        throw InputError("evaluate route: the track has " + std::to_string(track.size()) +
                         " point(s); expected at least two");
    if (isGreatCircle(strategy))
        throw InputError("evaluate route: strategy '" + std::string(strategyName(strategy)) +
                         "': expected fixed-rpm, fixed-speed or variable-rpm");
    if (!environment)
        throw InputError("evaluate route: no environment");

    Voyage voyage = voyageIn;
    voyage.departure.position = track.front();
    voyage.arrival.position = track.back();
    voyage.strategies = {strategy};
    if (heldLevel(strategy) != HeldLevel::VariesRpm)
        voyage.timeLimit_h = 1e6; // sailed as told, whatever the ETA

    const LegModel legs(voyage.legModelSettings(), environment);
    const RouteGrid grid(track);
    const RouteGraph chain(grid, voyage.environment.samplesPerLeg);
    StrategyContext ctx;
    ctx.settings = voyage.strategySettings();
    ctx.legs = &legs;
    ctx.routeGraph = &chain;
    ctx.greatCircleGraph = &chain;
    ctx.threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    // On the chain the great-circle strategies are the fixed ones along the track.
    const Strategy solved = strategy == Strategy::FixedRpm     ? Strategy::GreatCircleFixedRpm
                            : strategy == Strategy::FixedSpeed ? Strategy::GreatCircleFixedSpeed
                                                               : Strategy::VariableRpm;
    StrategyResult r = solveStrategy(solved, ctx);
    r.strategy = strategy;
    return r;
}

} // namespace passage::core
