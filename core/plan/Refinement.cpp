#include "plan/Refinement.h"

#include "geo/Geodesy.h"
#include "plan/BaseRoute.h"
#include "plan/DerivedResults.h"
#include "search/RouteGraph.h"
#include "util/NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace passage::core {
namespace {

/// As the grid's clearances (RouteGrid): a segment's distance to land is
/// sought a little beyond the band, so that the margin the grid takes off it
/// still covers the whole band.
constexpr double kClearanceSearchMargin = 1.0 / 0.95;

/// Checks between two questions whether to go on: a refined corridor's land
/// checks take a while, and cancel must answer within 0.2 s.
constexpr long kChecksPerProgressCall = 256;

bool samePoint(const LatLon& a, const LatLon& b)
{
    return std::fabs(a.lat_deg - b.lat_deg) < 1e-7 && std::fabs(longitudeDifference(a.lon_deg, b.lon_deg)) < 1e-7;
}

/// The waypoints of a result: the departure, then each leg's end; a point on
/// top of the previous (under 1 m) is dropped, as a base line may not have one.
std::vector<LatLon> routeOf(const StrategyResult& r)
{
    std::vector<LatLon> points{r.legs.front().from};
    for (const Leg& l : r.legs)
        if (geodesicInverse(points.back(), l.to).distance_m >= 1.0)
            points.push_back(l.to);
    return points;
}

double lengthOf_nm(const std::vector<LatLon>& route)
{
    double length_m = 0.0;
    for (size_t i = 0; i + 1 < route.size(); ++i)
        length_m += geodesicInverse(route[i], route[i + 1]).distance_m;
    return length_m / kMetresPerNauticalMile;
}

/// The route as a base line: pinned where the voyage's own base line is,
/// each segment's distance to land as its clearance.
BaseLine baseLineOf(const std::vector<LatLon>& route, const ResolvedGrid& shape, const RefinementContext& context)
{
    BaseLine line;
    line.points = route;
    line.safetyDistance_nm = context.voyage->landSafetyDistance_nm;
    for (const LatLon& p : route)
        line.pinned.push_back(std::any_of(context.pinned.begin(), context.pinned.end(),
                                          [&](const LatLon& q) { return samePoint(p, q); })
                                  ? 1
                                  : 0);
    if (context.land) {
        const double band_nm = shape.lateralNodes * shape.lateralSpacing_nm;
        const double limit_nm = band_nm * kClearanceSearchMargin + line.safetyDistance_nm + 1.0;
        for (size_t i = 0; i + 1 < route.size(); ++i)
            line.segmentClearance_nm.push_back(context.land->segmentDistanceToLand_nm(route[i], route[i + 1], limit_nm));
    }
    return line;
}

/// One round's corridor and its graph (which points into the grid).
struct RoundGraph {
    std::shared_ptr<const RouteGrid> grid;
    std::shared_ptr<const RouteGraph> graph;
};

/// The round's graph, its legs checked as the voyage's; null graph when
/// keepGoing() returned false.
RoundGraph roundGraph(const std::vector<LatLon>& route, const ResolvedGrid& shape, const RefinementContext& context,
                      const std::function<bool()>& keepGoing)
{
    RoundGraph round;
    round.grid = refinedGrid(route, shape, context, keepGoing);
    if (!round.grid)
        return round;
    bool stopped = false;
    long checks = 0;
    const Voyage& voyage = *context.voyage;
    const LandMask* land = context.land.get();
    const std::function<bool(const LatLon&, const LatLon&)> atSea = [&](const LatLon& a, const LatLon& b) {
        if (!stopped && keepGoing && ++checks % kChecksPerProgressCall == 0 && !keepGoing())
            stopped = true;
        return !stopped && (!land || legAtSea(*land, voyage, a, b));
    };
    round.graph = std::make_shared<const RouteGraph>(*round.grid, voyage.environment.seaSampling(), false, atSea);
    if (stopped)
        round.graph = nullptr;
    return round;
}

std::string changeText(double change_pct)
{
    const std::string text = fixedText(std::fabs(change_pct), 3) + " %";
    if (std::fabs(change_pct) < 0.0005)
        return text; // no sign on a change that rounds to nothing
    return change_pct < 0.0 ? "\u2212" + text : "+" + text;
}

std::string refinementNote(const ResultRefinement& record)
{
    const size_t n = record.rounds.size();
    std::string note = "refined " + std::to_string(n) + (n == 1 ? " round: " : " rounds: ");
    for (size_t i = 0; i < n; ++i)
        note += (i ? ", " : "") + changeText(record.rounds[i].change_pct);
    if (n > 0) {
        note += "; against the previous route on the same legs: ";
        for (size_t i = 0; i < n; ++i)
            note += (i ? ", " : "") + changeText(record.rounds[i].sameLegsChange_pct);
        const RefinementRound& last = record.rounds.back();
        note += " (last grid " + std::to_string(last.stages) + " stages, " + std::to_string(last.lateralNodes) +
                " nodes a side " + fixedText(last.lateralSpacing_nm, 2) + " nm apart)";
    }
    if (!record.stoppedBecause.empty())
        note += "; " + record.stoppedBecause;
    return note;
}

/// The reason a round's corridor cannot be solved in the voyage's sea (the
/// forecast does not hold it); empty when it can.
std::string uncoveredReason(const RouteGrid& grid, const RefinementContext& context)
{
    const Coverage c = context.environment->coverage(seaCorridor(grid, context.land.get()), 0.0,
                                                     context.solve.settings.timeLimit_h * 3600.0);
    return c.ok ? std::string() : c.reason;
}

/// A round's two answers on the same legs: the previous answer's route (the
/// refined grid's centre line) sailed as the strategy would, and the
/// strategy solved over the whole refined corridor.
struct RoundAnswers {
    StrategyResult previous;
    StrategyResult solved;
};

/// The strategy that sails one fixed line as `strategy` would choose its level.
Strategy alongOneLine(Strategy strategy)
{
    switch (strategy) {
    case Strategy::FixedRpm: return Strategy::GreatCircleFixedRpm;
    case Strategy::FixedSpeed: return Strategy::GreatCircleFixedSpeed;
    default: return strategy;
    }
}

std::optional<RoundAnswers> solveRound(Strategy strategy, const RoundGraph& g, const RefinementContext& context,
                                       const std::function<bool(double)>& progress)
{
    // The previous route's cost on the coarse legs is not comparable: one
    // sample of the sea per leg, at other places. So it is costed again on
    // the refined legs, which the refined corridor holds as its centre line.
    const RouteGrid chainGrid(g.grid->centreLine());
    const RouteGraph chain(chainGrid, context.voyage->environment.seaSampling());
    RoundAnswers answers;
    StrategyContext ctx = context.solve;
    try {
        ctx.routeGraph = &chain;
        ctx.greatCircleGraph = &chain;
        ctx.progress = [&](double f, double) { return progress(0.2 * f); };
        answers.previous = solveStrategy(alongOneLine(strategy), ctx);
        answers.previous.strategy = strategy;
        ctx.routeGraph = g.graph.get();
        ctx.greatCircleGraph = g.graph.get();
        ctx.progress = [&](double f, double) { return progress(0.2 + 0.8 * f); };
        answers.solved = solveStrategy(strategy, ctx);
    } catch (const SolveCancelled&) {
        return std::nullopt;
    }
    return answers;
}

} // namespace

bool refinable(Strategy strategy) { return !isGreatCircle(strategy); }

ResolvedGrid refinedShape(const ResolvedGrid& previous)
{
    ResolvedGrid next = previous;
    next.stageLength_nm = std::max(kMinStageLength_nm, previous.stageLength_nm / 2.0);
    next.lateralSpacing_nm = previous.lateralSpacing_nm / 3.0;
    return next;
}

std::shared_ptr<const RouteGrid> refinedGrid(const std::vector<LatLon>& route, const ResolvedGrid& shape,
                                             const RefinementContext& context, const std::function<bool()>& keepGoing)
{
    const BaseLine line = baseLineOf(route, shape, context);
    GridSettings settings;
    // Stages as long as asked, or half the route's longest leg when that is
    // longer: each leg is then cut in two at most, and the stages double
    // (a leg that steps across is longer than a stage).
    double longestLeg_nm = 0.0;
    for (size_t i = 0; i + 1 < route.size(); ++i)
        longestLeg_nm = std::max(longestLeg_nm, geodesicInverse(route[i], route[i + 1]).distance_m / kMetresPerNauticalMile);
    const double stage_nm = std::max(shape.stageLength_nm, longestLeg_nm / 2.0);
    settings.stages = std::max(1, static_cast<int>(std::floor(lengthOf_nm(route) / stage_nm + 1e-9)));
    settings.lateralNodes = shape.lateralNodes;
    settings.lateralSpacing_nm = shape.lateralSpacing_nm;
    settings.maxLateralStep = shape.maxLateralStep;
    bool stopped = false;
    long checks = 0;
    auto goOn = [&] {
        if (!stopped && keepGoing && ++checks % kChecksPerProgressCall == 0 && !keepGoing())
            stopped = true;
        return !stopped;
    };
    const Voyage& voyage = *context.voyage;
    const LandMask* land = context.land.get();
    RouteGrid::NodeCheck usable = nullptr;
    RouteGrid::SegmentCheck atSea = nullptr;
    if (land) {
        usable = [&](const LatLon& p) { return goOn() && nodeAtSea(*land, voyage, p); };
        atSea = [&](const LatLon& a, const LatLon& b) { return goOn() && legAtSea(*land, voyage, a, b); };
    }
    auto grid = std::make_shared<const RouteGrid>(line, settings, usable, atSea);
    if (stopped || (keepGoing && !keepGoing()))
        return nullptr;
    return grid;
}

std::optional<StrategyResult> refineResult(const StrategyResult& coarse, const RefinementContext& context,
                                           ResultRefinement& record, const std::function<bool(double)>& progress)
{
    const RefinementSettings& settings = context.voyage->refinement;
    record.strategy = coarse.strategy;
    record.coarseFuel_t = coarse.fuel_t;
    StrategyResult best = coarse;
    double solve_ms = coarse.solve_ms;
    long long expanded = coarse.expandedNodes;
    ResolvedGrid shape = context.coarseShape;
    const double rounds = settings.maxRounds;
    for (int round = 1; round <= settings.maxRounds; ++round) {
        shape = refinedShape(shape);
        const double start = (round - 1) / rounds;
        const RoundGraph g = roundGraph(routeOf(best), shape, context, [&] { return !progress || progress(start); });
        if (!g.graph)
            return std::nullopt;
        shape.stageLength_nm = g.grid->shape().stageLength_nm;
        if (const std::string why = uncoveredReason(*g.grid, context); !why.empty()) {
            record.stoppedBecause = "round " + std::to_string(round) + " not solved: " + why;
            break;
        }
        std::optional<RoundAnswers> answers =
            solveRound(coarse.strategy, g, context, [&](double f) { return !progress || progress(start + (0.1 + 0.9 * f) / rounds); });
        if (!answers)
            return std::nullopt;
        StrategyResult& previous = answers->previous;
        StrategyResult& solved = answers->solved;
        solve_ms += previous.solve_ms + solved.solve_ms;
        expanded += previous.expandedNodes + solved.expandedNodes;
        if (!previous.feasible) {
            // The previous route, on finer legs, no longer meets the time
            // limit: the two answers are not comparable, and the coarser stays.
            record.stoppedBecause = "round " + std::to_string(round) +
                                    " not kept: the previous route on its finer legs cannot be sailed so (" + previous.infeasibleReason + ")";
            break;
        }
        RefinementRound r{g.grid->stages(), shape.lateralNodes, shape.lateralSpacing_nm, previous.fuel_t,
                          solved.feasible ? solved.fuel_t : kNaN, previous.fuel_t};
        const double before_t = best.fuel_t;
        if (solved.feasible && solved.fuel_t < previous.fuel_t) {
            r.fuel_t = solved.fuel_t;
            best = std::move(solved);
        } else {
            best = std::move(previous);
        }
        r.change_pct = 100.0 * (r.fuel_t - before_t) / before_t;
        r.sameLegsChange_pct = 100.0 * (r.fuel_t - r.previousFuel_t) / r.previousFuel_t;
        record.rounds.push_back(r);
        if (-r.change_pct < settings.tolerance_pct) {
            if (round < settings.maxRounds)
                record.stoppedBecause = "round " + std::to_string(round) + " gained less than the tolerance of " +
                                        fixedText(settings.tolerance_pct, 3) + " %";
            break;
        }
    }
    best.solve_ms = solve_ms;
    best.expandedNodes = expanded;
    best.notes.push_back(refinementNote(record));
    return best;
}

bool refineResults(std::vector<StrategyResult>& solved, const RefinementContext& context,
                   const ProgressCallback& progress, double fromFraction, std::vector<ResultRefinement>& records)
{
    std::vector<StrategyResult*> todo;
    for (StrategyResult& r : solved)
        if (r.feasible && refinable(r.strategy) && !r.legs.empty())
            todo.push_back(&r);
    for (size_t j = 0; j < todo.size(); ++j) {
        const std::string what = "refining " + std::string(strategyName(todo[j]->strategy));
        const auto share = [&](double f) {
            return !progress ||
                   progress(fromFraction + (1.0 - fromFraction) * (static_cast<double>(j) + f) /
                                               static_cast<double>(todo.size()),
                            what);
        };
        ResultRefinement record;
        std::optional<StrategyResult> refined = refineResult(*todo[j], context, record, share);
        if (!refined)
            return false;
        *todo[j] = std::move(*refined);
        records.push_back(std::move(record));
    }
    return true;
}

nlohmann::json refinementToJson(const ResultRefinement& refinement)
{
    nlohmann::json rounds = nlohmann::json::array();
    for (const RefinementRound& r : refinement.rounds)
        rounds.push_back({{"stages", r.stages},
                          {"lateral_nodes", r.lateralNodes},
                          {"lateral_spacing_nm", r.lateralSpacing_nm},
                          {"previous_fuel_t", r.previousFuel_t},
                          {"solved_fuel_t", std::isfinite(r.solvedFuel_t) ? nlohmann::json(r.solvedFuel_t) : nlohmann::json()},
                          {"fuel_t", r.fuel_t},
                          {"change_pct", r.change_pct},
                          {"same_legs_change_pct", r.sameLegsChange_pct}});
    nlohmann::json j = {{"coarse_fuel_t", refinement.coarseFuel_t}, {"rounds", rounds}};
    if (!refinement.stoppedBecause.empty())
        j["stopped_because"] = refinement.stoppedBecause;
    return j;
}

} // namespace passage::core
