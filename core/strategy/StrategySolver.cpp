#include "strategy/StrategySolver.h"

#include "geo/Geodesy.h"
#include "search/ArcCosts.h"
#include "search/LabelSearch.h"
#include "search/LagrangianBound.h"
#include "util/Error.h"
#include "util/NumberFormat.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace passage::core {
namespace {

constexpr double kCo2PerFuel = 3.114;

enum class Held { Speed, Rpm };

struct LevelSolve {
    double level = 0.0;              // kn or rpm
    std::unique_ptr<ArcCosts> costs;
    LagrangianBound bound;
};

std::vector<double> boundSampleTimes(const StrategySettings& v, const Environment& env)
{
    if (!env.timeDependent())
        return {};
    std::vector<double> t;
    const double step_s = 3.0 * 3600.0;
    for (double s = 0.0; s <= v.timeLimit_h * 3600.0 + step_s; s += step_s)
        t.push_back(s);
    return t;
}

/// The rpm levels whose calm-water speed lies in the voyage's speed range.
std::vector<double> usableRpmLevels(const StrategySettings& v)
{
    std::vector<double> out;
    for (double rpm : v.rpm.levels()) {
        const double calm_kn = v.ship.calmSpeed_mps(rpm / 60.0) / kMpsPerKnot;
        if (calm_kn >= v.speed_kn.min - 1e-9 && calm_kn <= v.speed_kn.max + 1e-9)
            out.push_back(rpm);
    }
    return out;
}

class Solver {
public:
    Solver(Strategy strategy, const StrategyContext& ctx) : strategy_(strategy), ctx_(ctx), v_(ctx.settings)
    {
        T_s_ = v_.timeLimit_h * 3600.0;
        boundTimes_ = boundSampleTimes(v_, *ctx.legs->environment());
        timeDependent_ = ctx.legs->environment()->timeDependent();
    }

    StrategyResult fixedLevel(Held held, const RouteGraph& graph, bool exactSearch)
    {
        std::vector<double> levels = held == Held::Speed ? v_.speed_kn.levels() : usableRpmLevels(v_);
        std::vector<LevelSolve> solves;
        double shortest_m = graph.grid().greatCircleDistance_m();
        for (size_t i = 0; i < levels.size(); ++i) {
            report(0.6 * static_cast<double>(i) / static_cast<double>(levels.size()));
            const double level = levels[i];
            if (held == Held::Speed && level * kMpsPerKnot * T_s_ < shortest_m * (1.0 - 1e-12))
                continue; // even the great circle takes longer than the limit
            LevelSolve s;
            s.level = level;
            // As for variable-rpm: on a forecast the table is sampled only
            // over the times a ship can be on each edge.
            s.costs = std::make_unique<ArcCosts>(graph, 1, evaluatorFor(held, level), timeDependent_,
                                                 timeDependent_ ? std::vector<double>{0.0} : boundTimes_, ctx_.threads,
                                                 nullptr, keepGoing());
            throwIfCancelled(s.costs->cancelled());
            if (timeDependent_) {
                const std::vector<double> rpmLevels = usableRpmLevels(v_);
                tightenToWindows(*s.costs, (rpmLevels.empty() ? v_.rpm.max : rpmLevels.back()) / 60.0);
            }
            s.bound = computeLagrangianBound(*s.costs, T_s_, 50, keepGoing());
            throwIfCancelled(s.bound.cancelled);
            solves.push_back(std::move(s));
        }
        StrategyResult r = emptyResult();
        if (held == Held::Speed)
            r.speed_kn = kNaN;
        double lowerBound = kInfinity;
        double incumbent = kInfinity;
        const LevelSolve* best = nullptr;
        std::vector<PathStep> bestPath;
        for (auto& s : solves) {
            if (!s.bound.timeFeasible)
                continue;
            lowerBound = std::min(lowerBound, s.bound.lowerBound_kg);
            const double upper = timeDependent_ ? costedIfInTime(*s.costs, s.bound.upperBoundPath) : s.bound.upperBound_kg;
            if (upper < kInfinity && upper < incumbent) {
                incumbent = upper;
                best = &s;
                bestPath = s.bound.upperBoundPath;
            }
        }
        if (lowerBound == kInfinity) {
            r.infeasibleReason = infeasibleReason(held, levels, graph);
            return r;
        }
        if (exactSearch) {
            std::vector<LevelSolve*> order;
            for (auto& s : solves)
                if (s.bound.timeFeasible)
                    order.push_back(&s);
            std::sort(order.begin(), order.end(),
                      [](auto* a, auto* b) { return a->bound.lowerBound_kg < b->bound.lowerBound_kg; });
            for (size_t i = 0; i < order.size(); ++i) {
                LevelSolve* s = order[i];
                if (s->bound.lowerBound_kg >= incumbent * (1.0 - std::max(1e-9, v_.search.optimalityGap_pct / 100.0)))
                    break;
                report(0.6 + 0.4 * static_cast<double>(i) / static_cast<double>(order.size()));
                LabelSearchResult found = search(*s->costs, s->bound, incumbent);
                if (found.found && found.fuel_kg < incumbent) {
                    incumbent = found.fuel_kg;
                    best = s;
                    bestPath = found.path;
                }
            }
        } else {
            // Great circle: one path per level, so the level itself is the answer.
            for (auto& s : solves) {
                if (!s.bound.timeFeasible)
                    continue;
                ++expanded_;
                const LabelSearchResult only = search(*s.costs, s.bound, incumbent);
                if (only.found && only.fuel_kg < incumbent) {
                    incumbent = only.fuel_kg;
                    best = &s;
                    bestPath = only.path;
                }
            }
            lowerBound = incumbent;
        }
        if (!best) {
            r.infeasibleReason = "no path meets the time limit of " + fixedText(v_.timeLimit_h, 1) +
                                 " h with the sea met on the way";
            return r;
        }
        fill(r, *best->costs, bestPath, lowerBound);
        if (held == Held::Speed)
            r.speed_kn = best->level;
        else
            r.rpm = best->level;
        lastLevel_ = best->level;
        lastPath_ = bestPath;
        lastCosts_ = best->costs.get();
        for (auto& s : solves)
            if (s.costs.get() == lastCosts_)
                keptCosts_ = std::move(s.costs);
        return r;
    }

    StrategyResult variableRpm(const SolvedPath* seed, SolvedPath* solved)
    {
        StrategyResult r = emptyResult();
        const std::vector<double> levels = usableRpmLevels(v_);
        if (levels.empty()) {
            r.infeasibleReason = "no rpm level between " + fixedText(v_.rpm.min, 1) + " and " +
                                 fixedText(v_.rpm.max, 1) + " rpm gives a calm-water speed within the speed range";
            return r;
        }
        report(0.0);
        const RouteGraph& graph = *ctx_.routeGraph;
        std::vector<double> rps;
        for (double l : levels)
            rps.push_back(l / 60.0);
        const LegModel* legModel = ctx_.legs;
        // With a sea that changes in time the optimistic table is first
        // built at one departure only, then over the times each edge can
        // really be sailed (restrictToWindows): a tighter bound, and a table
        // sampled over ~1/4 of the times.
        auto costs = std::make_unique<ArcCosts>(
            graph, static_cast<int>(levels.size()),
            [legModel, rps](const LegGeometry& g, int o, double t) { return legModel->atRps(g, rps[static_cast<size_t>(o)], t); },
            timeDependent_, timeDependent_ ? std::vector<double>{0.0} : boundTimes_, ctx_.threads,
            [legModel, rps](const LegGeometry& g, double t, LegOutcome* out) {
                legModel->atRpsLevels(g, rps.data(), static_cast<int>(rps.size()), t, out);
            },
            keepGoing());
        throwIfCancelled(costs->cancelled());
        if (timeDependent_)
            tightenToWindows(*costs, rps.back());
        report(0.3);
        LagrangianBound bound = computeLagrangianBound(*costs, T_s_, 50, keepGoing());
        throwIfCancelled(bound.cancelled);
        if (!bound.timeFeasible) {
            r.infeasibleReason = infeasibleReason(Held::Rpm, levels, graph);
            return r;
        }
        double incumbent = timeDependent_ ? kInfinity : bound.upperBound_kg;
        std::vector<PathStep> bestPath = bound.upperBoundPath;
        if (timeDependent_) {
            // The relaxed path, sailed at the real times, often runs a little
            // late; the same path a few rpm steps faster is a feasible start.
            const int top = static_cast<int>(levels.size()) - 1;
            for (int up = 0; up <= top && incumbent == kInfinity; ++up) {
                std::vector<PathStep> faster = bound.upperBoundPath;
                for (auto& s : faster)
                    s.option = std::min(top, s.option + up);
                incumbent = costedIfInTime(*costs, faster);
                if (incumbent < kInfinity)
                    bestPath = faster;
            }
        }
        if (seed && seed->fuel_kg < incumbent) {
            std::vector<PathStep> p;
            for (size_t i = 0; i < seed->edges.size(); ++i) {
                const auto it = std::find_if(levels.begin(), levels.end(),
                                             [&](double l) { return std::fabs(l - seed->rpm[i]) < 1e-9; });
                if (it == levels.end())
                    break;
                p.push_back({seed->edges[i], static_cast<int>(it - levels.begin())});
            }
            if (p.size() == seed->edges.size()) {
                incumbent = seed->fuel_kg;
                bestPath = p;
            }
        }
        report(0.4);
        LabelSearchResult found = search(*costs, bound, incumbent);
        if (found.found && found.fuel_kg < incumbent) {
            incumbent = found.fuel_kg;
            bestPath = found.path;
        }
        if (incumbent == kInfinity) {
            r.infeasibleReason = exhausted_ ? "the search stopped at its label limit before finding a path that meets "
                                              "the time limit of " + fixedText(v_.timeLimit_h, 1) + " h"
                                            : "no path meets the time limit of " + fixedText(v_.timeLimit_h, 1) + " h";
            return r;
        }
        fill(r, *costs, bestPath, bound.lowerBound_kg);
        if (solved) {
            solved->edges.clear();
            solved->rpm.clear();
            for (const auto& s : bestPath) {
                solved->edges.push_back(s.edge);
                solved->rpm.push_back(levels[static_cast<size_t>(s.option)]);
            }
            solved->fuel_kg = incumbent;
        }
        return r;
    }

    void exportPath(SolvedPath* solved) const
    {
        if (!solved || lastPath_.empty())
            return;
        solved->edges.clear();
        solved->rpm.clear();
        double fuel = 0.0, t = 0.0;
        for (const auto& s : lastPath_) {
            solved->edges.push_back(s.edge);
            solved->rpm.push_back(lastLevel_);
            double dt = 0.0, df = 0.0;
            lastCosts_->evaluate(s.edge, s.option, t, dt, df);
            t += dt;
            fuel += df;
        }
        solved->fuel_kg = fuel;
    }

private:
    /// With a sea that changes in time the bound's relaxed path is costed on
    /// the optimistic table; sailed at the times the ship is really on each
    /// leg it is a true upper bound when it still meets the limit, and the
    /// exact search then prunes against it from the start.
    double costedIfInTime(const ArcCosts& costs, const std::vector<PathStep>& path) const
    {
        if (path.empty())
            return kInfinity;
        double t = 0.0, fuel = 0.0;
        for (const auto& s : path) {
            double dt = 0.0, df = 0.0;
            if (!costs.evaluate(s.edge, s.option, t, dt, df))
                return kInfinity;
            t += dt;
            fuel += df;
        }
        return t <= T_s_ * (1.0 + 1e-12) ? fuel : kInfinity;
    }

    /// The times a ship can be at each node: no earlier than the least time
    /// from the departure, no later than the limit less the least time to
    /// go. Both come from the top rpm alone (speed made good rises with rpm,
    /// LegModel::atSpeedOverGround), sampled at every bound time, which costs
    /// one option instead of all. The grid is a DAG by stage with node ids
    /// in stage order, so one pass each way gives both.
    void tightenToWindows(ArcCosts& costs, double topRps)
    {
        const RouteGraph& g = costs.graph();
        // The windows depend on the graph only: the fixed levels share them.
        if (windowsGraph_ == &g && windowsRps_ == topRps) {
            costs.restrictToWindows(earliest_, latest_, boundTimes_, ctx_.threads);
            return;
        }
        const ArcCosts fastest(g, 1, evaluatorFor(Held::Rpm, topRps * 60.0), true, boundTimes_, ctx_.threads);
        const size_t n = static_cast<size_t>(g.nodeCount());
        std::vector<double> earliest(n, kInfinity), toGo(n, kInfinity);
        earliest[static_cast<size_t>(g.source())] = 0.0;
        for (int v = 0; v < g.nodeCount(); ++v) {
            const double t0 = earliest[static_cast<size_t>(v)];
            if (t0 == kInfinity)
                continue;
            for (int e = g.outBegin(v); e < g.outEnd(v); ++e) {
                double& w = earliest[static_cast<size_t>(g.edge(e).to)];
                w = std::min(w, t0 + fastest.tableTime_s(e, 0));
            }
        }
        toGo[static_cast<size_t>(g.target())] = 0.0;
        for (int v = g.nodeCount() - 1; v >= 0; --v)
            for (int e = g.outBegin(v); e < g.outEnd(v); ++e)
                toGo[static_cast<size_t>(v)] =
                    std::min(toGo[static_cast<size_t>(v)], fastest.tableTime_s(e, 0) + toGo[static_cast<size_t>(g.edge(e).to)]);
        std::vector<double> latest(n);
        for (size_t v = 0; v < n; ++v)
            latest[v] = T_s_ - toGo[v];
        windowsGraph_ = &g;
        windowsRps_ = topRps;
        earliest_ = std::move(earliest);
        latest_ = std::move(latest);
        costs.restrictToWindows(earliest_, latest_, boundTimes_, ctx_.threads);
    }

    ArcCosts::Evaluator evaluatorFor(Held held, double level) const
    {
        const LegModel* legs = ctx_.legs;
        if (held == Held::Speed) {
            const double v_mps = level * kMpsPerKnot;
            return [legs, v_mps](const LegGeometry& g, int, double t) { return legs->atSpeedOverGround(g, v_mps, t); };
        }
        const double rps = level / 60.0;
        return [legs, rps](const LegGeometry& g, int, double t) { return legs->atRps(g, rps, t); };
    }

    LabelSearchResult search(const ArcCosts& costs, const LagrangianBound& bound, double incumbent)
    {
        LabelSearchOptions o;
        o.kind = v_.search.kind;
        o.timeLimit_s = T_s_;
        o.bound = &bound;
        o.pruneWithBound = v_.search.kind != SearchKind::PaperAStar;
        o.incumbent_kg = v_.search.kind == SearchKind::PaperAStar ? kInfinity : incumbent;
        o.relativeTolerance = v_.search.optimalityGap_pct / 100.0;
        o.keepGoing = keepGoing();
        LabelSearchResult r = labelSearch(costs, o);
        expanded_ += r.expanded;
        if (r.cancelled)
            throw SolveCancelled{};
        if (r.exhausted)
            exhausted_ = true;
        if (v_.search.kind == SearchKind::PaperAStar && r.found && r.fuel_kg >= incumbent)
            r.found = false; // the paper's search only replaces a worse answer
        return r;
    }

    /// Asked by long loops (tables, bounds, the search), from any thread.
    std::function<bool()> keepGoing() const
    {
        return [this] { return !ctx_.progress || ctx_.progress(lastFraction_); };
    }

    static void throwIfCancelled(bool cancelled)
    {
        if (cancelled)
            throw SolveCancelled{};
    }

    void report(double fraction)
    {
        lastFraction_ = fraction;
        if (ctx_.progress && !ctx_.progress(fraction))
            throw SolveCancelled{};
    }

    StrategyResult emptyResult() const
    {
        StrategyResult r;
        r.strategy = strategy_;
        return r;
    }

    std::string infeasibleReason(Held held, const std::vector<double>& levels, const RouteGraph& graph) const
    {
        if (levels.empty())
            return "no " + std::string(held == Held::Speed ? "speed" : "rpm") + " level in the allowed range";
        const double top = levels.back();
        ArcCosts c(graph, 1, evaluatorFor(held, top), timeDependent_, boundTimes_, ctx_.threads);
        const LagrangianBound b = computeLagrangianBound(c, T_s_, 0);
        const std::string unit = held == Held::Speed ? " kn" : " rpm";
        if (b.leastTime_s == kInfinity) {
            std::string limits;
            if (v_.limits.maxBeaufort)
                limits += "max_beaufort " + fixedText(*v_.limits.maxBeaufort, 1);
            if (v_.limits.maxWaveHeight_m)
                limits += (limits.empty() ? "" : ", ") + std::string("max_wave_height_m ") +
                          fixedText(*v_.limits.maxWaveHeight_m, 1);
            // Say so when the hard limits are set: they are the usual reason.
            return "no route can be sailed at " + fixedText(top, 1) + unit + " with the sea met on the way" +
                   (limits.empty() ? "" : " within the limits (" + limits + ")");
        }
        return "time limit " + fixedText(v_.timeLimit_h, 1) + " h cannot be met: the least time reachable at " +
               fixedText(top, 1) + unit + " is " + fixedText(b.leastTime_s / 3600.0, 1) + " h";
    }

    void fill(StrategyResult& r, const ArcCosts& costs, const std::vector<PathStep>& path, double lowerBound_kg)
    {
        const RouteGraph& g = costs.graph();
        double t = 0.0, fuel = 0.0, dist = 0.0;
        int outside = 0;
        for (const auto& s : path) {
            const LegOutcome o = costs.outcome(s.edge, s.option, t);
            const LegGeometry& geo = g.geometry(s.edge);
            Leg leg;
            leg.from = geo.from;
            leg.to = geo.to;
            leg.start_h = t / 3600.0;
            leg.duration_h = o.time_s / 3600.0;
            leg.distance_nm = geo.distance_m / kMetresPerNauticalMile;
            leg.course_deg = geo.course_deg;
            leg.rpm = o.rps * 60.0;
            leg.stw_kn = o.speedThroughWater_mps / kMpsPerKnot;
            leg.sog_kn = o.speedOverGround_mps / kMpsPerKnot;
            leg.power_kw = o.time_s > 0 ? o.energy_J / o.time_s / 1000.0 : 0.0;
            leg.fuel_t = o.fuel_kg / 1000.0;
            leg.beaufort = o.beaufort;
            leg.waveHeight_m = o.waveHeight_m;
            leg.wavePeriod_s = o.wavePeriod_s;
            leg.weatherAngle_deg = o.weatherAngle_deg;
            leg.current_mps = o.current_mps;
            leg.currentAlong_mps = o.currentAlong_mps;
            leg.outsideMethodRange = o.beaufort > kKwonValidMaxBeaufort;
            outside += leg.outsideMethodRange ? 1 : 0;
            t += o.time_s;
            fuel += o.fuel_kg;
            dist += geo.distance_m;
            r.legs.push_back(leg);
        }
        r.feasible = t <= T_s_ * (1.0 + 1e-9);
        if (exhausted_)
            r.notes.push_back("the search stopped at its label limit before proving this optimal; the answer is the best found");
        if (!r.feasible)
            r.infeasibleReason = "the best path found takes " + fixedText(t / 3600.0, 2) + " h";
        r.fuel_t = fuel / 1000.0;
        r.co2_t = kCo2PerFuel * r.fuel_t;
        r.eta_h = t / 3600.0;
        r.distance_nm = dist / kMetresPerNauticalMile;
        r.lowerBoundFuel_t = std::min(lowerBound_kg, fuel) / 1000.0;
        r.gap_pct = fuel > 0 ? 100.0 * (fuel / 1000.0 - r.lowerBoundFuel_t) / (fuel / 1000.0) : 0.0;
        r.expandedNodes = expanded_;
        if (outside > 0)
            r.notes.push_back("BN above 6 on " + std::to_string(outside) +
                              " legs: outside the range where Kwon's method is stated valid");
    }

    Strategy strategy_;
    const StrategyContext& ctx_;
    const StrategySettings& v_;
    double T_s_ = 0.0;
    bool timeDependent_ = false;
    std::vector<double> boundTimes_;
    long long expanded_ = 0;
    bool exhausted_ = false;
    double lastFraction_ = 0.0;
    double lastLevel_ = 0.0;
    std::vector<PathStep> lastPath_;
    const ArcCosts* lastCosts_ = nullptr;
    std::unique_ptr<ArcCosts> keptCosts_;
    const RouteGraph* windowsGraph_ = nullptr;
    double windowsRps_ = 0.0;
    std::vector<double> earliest_;
    std::vector<double> latest_;
};

} // namespace

StrategyResult solveStrategy(Strategy strategy, const StrategyContext& ctx, const SolvedPath* seed,
                             SolvedPath* solved)
{
    const auto start = std::chrono::steady_clock::now();
    Solver s(strategy, ctx);
    StrategyResult r;
    const bool onGreatCircle = isGreatCircle(strategy);
    const RouteGraph& graph = onGreatCircle ? *ctx.greatCircleGraph : *ctx.routeGraph;
    switch (heldLevel(strategy)) {
    case HeldLevel::Speed:
        r = s.fixedLevel(Held::Speed, graph, !onGreatCircle);
        break;
    case HeldLevel::Rpm:
        r = s.fixedLevel(Held::Rpm, graph, !onGreatCircle);
        break;
    case HeldLevel::VariesRpm:
        r = s.variableRpm(seed, solved);
        break;
    }
    if (heldLevel(strategy) != HeldLevel::VariesRpm)
        s.exportPath(solved);
    r.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return r;
}

} // namespace passage::core
