#include "plan/RouteEvaluation.h"

#include "grid/RouteGrid.h"
#include "plan/PreparedPassage.h"
#include "geo/Geodesy.h"
#include "grid/GridSizing.h"
#include "search/RouteGraph.h"
#include "sailing/TrackSampling.h"
#include "sailing/LegModel.h"
#include "strategy/StrategySolver.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace passage::core {
namespace {

/// The chain's legs with the sea read as the plan reads it: along the way,
/// or (the stage reading) once per stage of the great circle's grid between
/// the track's ends, with as many stages as the voyage's grid.
std::vector<LegGeometry> sampledLegs(const Voyage& voyage, const RouteGrid& chain)
{
    std::vector<LatLon> track;
    for (int k = 0; k <= chain.stages(); ++k)
        track.push_back(chain.node(k, 0));
    const SeaSampling sampling = voyage.environment.seaSampling();
    if (sampling.reading != SeaReading::Stage)
        return trackGeometry(track, sampling);
    // With refinement the plan's own legs are read once each (its stages are
    // not the voyage's), and so are these.
    if (voyage.refinement.maxRounds > 0) {
        std::vector<LegGeometry> legs;
        for (size_t i = 0; i + 1 < track.size(); ++i)
            legs.push_back(makeLegGeometry(track[i], track[i + 1], sampling));
        return legs;
    }
    const double gc_nm = geodesicInverse(track.front(), track.back()).distance_m / kMetresPerNauticalMile;
    const StageLines lines(track.front(), track.back(), resolveGrid(voyage.grid, gc_nm).stages);
    return trackGeometry(track, sampling, &lines);
}

} // namespace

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
    // As for a plan: the data must hold the track over the voyage's time
    // window, or the route would be costed in a sea the files do not give.
    // Here, not in one caller: the CLI's evaluate and the window's import
    // both cost routes through this function.
    const std::vector<std::string> coverageNotes =
        environment->requireCoverage(track, 0.0, voyageIn.timeLimit_h * 3600.0);

    Voyage voyage = voyageIn;
    voyage.departure.position = track.front();
    voyage.arrival.position = track.back();
    voyage.strategies = {strategy};
    if (heldLevel(strategy) != HeldLevel::VariesRpm)
        voyage.timeLimit_h = 1e6; // sailed as told, whatever the ETA

    const LegModel legs(voyage.legModelSettings(), environment);
    const RouteGrid grid(track);
    const RouteGraph chain(grid, sampledLegs(voyage, grid));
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
    r.notes.insert(r.notes.begin(), coverageNotes.begin(), coverageNotes.end());
    return r;
}

Plan evaluateTrack(Voyage voyage, const TrackToEvaluate& track, Strategy strategy)
{
    if (track.points.empty())
        throw InputError("evaluate route: " + track.source + ": the track has 0 point(s); expected at least two");
    voyage.departure = {track.firstName.empty() ? "start" : track.firstName, track.points.front()};
    voyage.arrival = {track.lastName.empty() ? "end" : track.lastName, track.points.back()};
    voyage.strategies = {strategy};
    const EnvironmentPtr env = makeEnvironment(voyage);
    const StrategyResult r = evaluateRoute(voyage, track.points, strategy, env);
    const double limit_h = voyage.timeLimit_h;

    Plan plan;
    plan.voyage = voyage;
    plan.environmentDescription = env->describe();
    plan.sources = env->sources();
    plan.notes = env->notes();
    plan.notes.push_back("evaluated route: " + track.source + " (" + std::to_string(track.points.size()) + " waypoints)");
    if (r.feasible && r.eta_h > limit_h)
        plan.notes.push_back("the ETA " + std::to_string(static_cast<int>(std::ceil(r.eta_h))) +
                             " h exceeds the voyage's time limit of " + std::to_string(static_cast<int>(limit_h)) + " h");
    plan.results.push_back(r);
    return plan;
}

} // namespace passage::core
