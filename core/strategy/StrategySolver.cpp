#include "strategy/StrategySolver.h"

#include "geo/Geodesy.h"
#include "search/ArcCosts.h"
#include "search/BucketSearch.h"
#include "search/LabelSearch.h"
#include "search/LagrangianBound.h"
#include "util/Error.h"
#include "util/NumberFormat.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>

namespace passage::core {
namespace {

constexpr double kCo2PerFuel = 3.114;
// The first rounds' buckets: the time limit in this many, then each round
// four times finer, this many rounds before the exact label search.
constexpr double kFirstBuckets = 8000.0;
constexpr int kBucketRounds = 4;
// A sea that changes in time: the first round's buckets. The first round
// does little more than narrow the table to the times its lower search holds
// each node at (closeGap), so it is coarse: on the 10-day benchmark at 80
// stages × 20 a side, starting at 1 440 s took 74 s where 360 s took 82 s
// (the same route; gaps 0.065 % and 0.066 %).
constexpr double kTimeDependentBucket_s = 1440.0;
// A sea that changes in time: the narrowed table of a round after the first
// (closeGap) cuts each window into spans this long, each bounded as a whole
// (ArcCosts::SpanEvaluator); a shorter span is a tighter bound, the sea's
// range over it being narrower. (Before spans were bounded the table read
// the sea at the forecast's 3-hourly steps only, and the 10-day benchmark at
// 320 stages "proved" 796.28 t optimal, gap 0, where a route of 795.88 t
// exists: with the wind interpolated linearly in time a leg can cost less
// between two steps than at either.)
constexpr double kNarrowedSample_s = 1200.0;
// A sea that changes in time: the narrowed table's spans also fill a fuel to
// go by departure time (TimedToGo), in states of a span divided this many
// times. Its dynamic programme lets a path reach the next node anywhere from
// its state's start + the leg's least time to its end + the most time, so
// wide states let the relaxed route drift late for free, into better sea.
// On the 10-day benchmark at 80 stages × 10 a side the bound it gives at the
// departure is 770.4 t with 1 (the spans themselves), 782.4 t with 4,
// 787.4 t with 10, 791.4 t with 40 and 792.2 t with 100 (the route 796.1 t;
// the narrowed table's bound 767.5 t). At 40 a side the plan took 169 s with
// 10 and 149 s with 40 (its last round 63 k labels instead of 93 k); at 20 a
// side 43.8 s with 40 and 49.2 s with 100.
constexpr int kToGoSubdivisions = 40;
// A sea that changes in time: at most this many rounds, each keeping and
// reading about four times the last round's. A round runs when its searches
// would keep at most kTimeDependentLabelBudget labels, or, where labels are
// cheap (short legs of few pieces), up to kTimeDependentLabelCap labels while
// they read the sea for at most kTimeDependentPieceBudget leg pieces: the
// time a round takes follows the pieces it reads, its memory the labels.
constexpr int kTimeDependentRounds = 7;
constexpr double kTimeDependentLabelBudget = 2e6;
constexpr double kTimeDependentPieceBudget = 64e6;
constexpr double kTimeDependentLabelCap = 8e6;
// A sea that changes in time: the upper-bound buckets keep the label least in
// fuel + this × λ × time. On the 10-day benchmark at 640 stages × 5 a side,
// 0.6 found a route of 797.02 t after the second round where λ found
// 798.48 t (0.3: 797.05 t; 1.8: 800.38 t), and 796.03 t after the third
// where λ found 796.50 t; at 80 stages 796.12 t against 796.13 t.
constexpr double kTimeDependentKeepFactor = 0.6;
// The fuel–ETA curve's first sweep of the Lagrangian multiplier: this many
// steps over three decades.
constexpr int kCurveSweep = 48;

enum class Held { Speed, Rpm };

struct LevelSolve {
    double level = 0.0;              // kn or rpm
    std::unique_ptr<ArcCosts> costs;
    LagrangianBound bound;
};

/// The latest arrival any answer asks for: the time limit, or the end of
/// the fuel–ETA curve when that is later.
double horizon_s(const StrategySettings& v)
{
    const std::vector<double> curve = v.etaCurve.timeLimits_h();
    return 3600.0 * std::max(v.timeLimit_h, curve.empty() ? 0.0 : curve.back());
}

std::vector<double> boundSampleTimes(const StrategySettings& v, const Environment& env)
{
    if (!env.timeDependent())
        return {};
    std::vector<double> t;
    const double step_s = 3.0 * 3600.0;
    for (double s = 0.0; s <= horizon_s(v) + step_s; s += step_s)
        t.push_back(s);
    return t;
}

/// A gap in % for "proven within": rounded up, so the text stays true (a gap
/// of 4e-7 % is within 0.000001 %, not within 0 %).
std::string gapWithinText(double gap_pct)
{
    const int decimals = gap_pct >= 0.001 ? 3 : 6;
    const double scale = std::pow(10.0, decimals);
    return trimmedFixedText(std::ceil(gap_pct * scale * (1.0 - 1e-12)) / scale, decimals);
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

/// The fuel–ETA curve of one strategy, folded from the arrival fronts of
/// one or more sets of costs (the rpm levels together, or each fixed level):
/// at each time limit the least fuel of any front point arriving in time
/// (a real route) and the least of the lower-bound fronts (none burns less).
class CurveBuilder {
public:
    explicit CurveBuilder(const std::vector<double>& limits_h)
    {
        for (double h : limits_h)
            limits_s_.push_back(h * 3600.0);
        upper_.assign(limits_s_.size(), kInfinity);
        eta_s_.assign(limits_s_.size(), kNaN);
        lower_.assign(limits_s_.size(), kInfinity);
    }

    double horizon_s() const { return limits_s_.empty() ? 0.0 : limits_s_.back(); }

    const std::vector<double>& limits_s() const { return limits_s_; }
    double upper_kg(size_t i) const { return upper_[i]; }
    /// For one set of costs bounded point by point (variable-rpm): limit i's
    /// bound is `bound_kg`.
    void setLower(size_t i, double bound_kg) { lower_[i] = bound_kg; }
    const std::vector<double>& upper_kg() const { return upper_; }

    /// The routes of an upper-bound front, at every limit they meet.
    void addUpperFront(const BucketSearchResult& upper)
    {
        for (const auto& p : upper.front)
            addRoute(p.fuel_kg, p.time_s);
    }

    /// A lower-bound front of one set of costs searched with labels dropped
    /// that could not come under prune_kg[i] at limit i: where nothing
    /// arrives in time, that is the set's bound.
    /// Returns the set's bound at each limit.
    std::vector<double> addLowerFront(const BucketSearchResult& lower, const std::vector<double>& prune_kg)
    {
        std::vector<double> bounds(limits_s_.size());
        for (size_t i = 0; i < limits_s_.size(); ++i) {
            double bound = prune_kg[i];
            for (const auto& p : lower.front)
                if (p.time_s <= limits_s_[i] * (1.0 + 1e-12))
                    bound = std::min(bound, p.fuel_kg);
            lower_[i] = std::min(lower_[i], bound);
            bounds[i] = bound;
        }
        return bounds;
    }

    /// A route found elsewhere (the strategy's answer) holds at every limit it meets.
    void addRoute(double fuel_kg, double time_s)
    {
        for (size_t i = 0; i < limits_s_.size(); ++i)
            if (time_s <= limits_s_[i] * (1.0 + 1e-12) && fuel_kg < upper_[i]) {
                upper_[i] = fuel_kg;
                eta_s_[i] = time_s;
            }
    }

    /// Sets the bound of every limit to at most `bound_kg` (what the sets not
    /// searched could burn at least).
    void boundUnsearched(double bound_kg)
    {
        for (double& l : lower_)
            l = std::min(l, bound_kg);
    }

    /// The most any point at or after `reachable_s` still burns (kInfinity
    /// while one has no route).
    double worstUpper_kg(double reachable_s) const
    {
        double worst = 0.0;
        for (size_t i = 0; i < limits_s_.size(); ++i)
            if (limits_s_[i] * (1.0 + 1e-12) >= reachable_s)
                worst = std::max(worst, upper_[i]);
        return worst;
    }

    std::vector<EtaPoint> points() const
    {
        std::vector<EtaPoint> out;
        for (size_t i = 0; i < limits_s_.size(); ++i)
            if (upper_[i] < kInfinity)
                out.push_back({limits_s_[i] / 3600.0, upper_[i] / 1000.0, eta_s_[i] / 3600.0,
                               std::min(lower_[i], upper_[i]) / 1000.0});
        return out;
    }

private:
    std::vector<double> limits_s_;
    std::vector<double> upper_;
    std::vector<double> eta_s_;
    std::vector<double> lower_;
};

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
            if (held == Held::Speed && level * kMpsPerKnot * horizon_s(v_) < shortest_m * (1.0 - 1e-12))
                continue; // even the great circle takes longer than the limit (and the curve's end)
            LevelSolve s = solveLevelTable(held, graph, level);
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
            // The bound over all levels is the least of each level's own: its
            // Lagrangian bound when it is not searched (it cannot beat the
            // incumbent by more than the gap), else what closing its gap proved.
            double provenLower = kInfinity;
            for (size_t i = 0; i < order.size(); ++i) {
                LevelSolve* s = order[i];
                if (s->bound.lowerBound_kg >= incumbent * (1.0 - std::max(1e-9, v_.search.optimalityGap_pct / 100.0))) {
                    provenLower = std::min(provenLower, s->bound.lowerBound_kg);
                    break; // the levels are in order of their bounds
                }
                const double fraction = 0.6 + 0.4 * static_cast<double>(i) / static_cast<double>(order.size());
                report(fraction, gapOf(std::min(provenLower, s->bound.lowerBound_kg), incumbent));
                if (v_.search.kind == SearchKind::Buckets) {
                    const double before = incumbent;
                    provenLower = std::min(provenLower, closeGap(*s->costs, s->bound, incumbent, bestPath, fraction, fraction));
                    if (incumbent < before)
                        best = s;
                    continue;
                }
                LabelSearchResult found = search(*s->costs, s->bound, incumbent);
                if (found.found && found.fuel_kg < incumbent) {
                    incumbent = found.fuel_kg;
                    best = s;
                    bestPath = found.path;
                }
            }
            if (v_.search.kind == SearchKind::Buckets)
                lowerBound = std::min(provenLower, incumbent);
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
        finishFixed(r, held, best, bestPath, lowerBound);
        if (v_.etaCurve.enabled())
            r.etaCurve = fixedLevelCurve(r, graph, solves.size(), [&](size_t i) { return &solves[i]; });
        keptSolves_ = std::move(solves); // lastCosts_ points into them
        return r;
    }

    /// The variable-rpm curve from one sweep of the Lagrangian multiplier λ.
    /// Each λ's relaxed path is a real route, and its line reduced − λ·T
    /// bounds every limit T at once. λ is swept geometrically over the range
    /// whose paths arrive between the curve's ends, then bisected between the
    /// two paths that bracket each limit until that limit is within the gap;
    /// a limit still not within it is solved on its own (closeGap).
    std::vector<EtaPoint> variableRpmCurve(const ArcCosts& costs, const LagrangianBound& bound, double answer_kg,
                                           double answer_s)
    {
        CurveBuilder curve(v_.etaCurve.timeLimits_h());
        curve.addRoute(answer_kg, answer_s);
        const std::vector<double>& limits = curve.limits_s();
        std::vector<double> lower(limits.size(), -kInfinity);
        std::vector<std::pair<double, double>> swept; // (λ, time of its path)
        auto relaxed = [&](double lambda) {
            throwIfCancelled(!keepGoing()());
            const RelaxedPath p = relaxAt(costs, lambda);
            if (p.reduced_kg == kInfinity)
                return kInfinity;
            for (size_t i = 0; i < limits.size(); ++i)
                lower[i] = std::max(lower[i], p.reduced_kg - lambda * limits[i]);
            double time_s = p.time_s, fuel_kg = p.fuel_kg;
            if (!timeDependent_ || sailed(costs, p.path, time_s, fuel_kg))
                curve.addRoute(fuel_kg, time_s);
            swept.emplace_back(lambda, p.time_s);
            return p.time_s;
        };
        const double tol = v_.search.optimalityGap_pct / 100.0;
        auto within = [&](size_t i) { return curve.upper_kg(i) < kInfinity && lower[i] >= curve.upper_kg(i) * (1.0 - tol); };
        relaxed(0.0);
        double top = std::max(bound.lambda, 1e-9);
        for (int i = 0; i < 60 && relaxed(top) > limits.front(); ++i)
            top *= 2.0;
        for (int k = 0; k <= kCurveSweep; ++k)
            relaxed(top * std::pow(1e-3, static_cast<double>(k) / kCurveSweep));
        for (size_t i = 0; i < limits.size(); ++i) {
            // The smallest λ whose path meets the limit and the largest that does not.
            double meets = top, late = 0.0;
            for (const auto& [lambda, time_s] : swept) {
                if (time_s <= limits[i] * (1.0 + 1e-12))
                    meets = std::min(meets, lambda);
                else
                    late = std::max(late, lambda);
            }
            for (int k = 0; k < 12 && !within(i) && meets > late * (1.0 + 1e-9); ++k) {
                const double mid = 0.5 * (late + meets);
                if (relaxed(mid) <= limits[i] * (1.0 + 1e-12))
                    meets = mid;
                else
                    late = mid;
            }
        }
        for (size_t i = 0; i < limits.size(); ++i) {
            if (!within(i) && bound.leastTime_s <= limits[i])
                lower[i] = std::max(lower[i], solveAtLimit(curve, costs, i));
            curve.setLower(i, lower[i]);
        }
        return curve.points();
    }

    /// The path sailed at the times the ship is on each leg.
    bool sailed(const ArcCosts& costs, const std::vector<PathStep>& path, double& time_s, double& fuel_kg) const
    {
        time_s = 0.0;
        fuel_kg = 0.0;
        for (const auto& s : path) {
            double dt = 0.0, df = 0.0;
            if (!costs.evaluate(s.edge, s.option, time_s, dt, df))
                return false;
            time_s += dt;
            fuel_kg += df;
        }
        return true;
    }

    /// fixed-speed and fixed-rpm over the full grid with the bucket search.
    /// On every edge, at any departure time, a higher level burns no less
    /// fuel (LegModel: fuel per leg grows with rpm and with speed made good)
    /// and takes no longer. So the levels are solved upwards from the lowest
    /// that can meet the time limit (found by bisection), and no level need
    /// be solved once one's least fuel with no time limit cannot beat the
    /// incumbent by the gap: every level above burns at least that much.
    StrategyResult fixedLevelAscending(Held held, const RouteGraph& graph)
    {
        const std::vector<double> levels = held == Held::Speed ? v_.speed_kn.levels() : usableRpmLevels(v_);
        std::vector<LevelSolve> solves(levels.size());
        auto solved = [&](size_t i) -> LevelSolve& {
            if (!solves[i].costs)
                solves[i] = solveLevelTable(held, graph, levels[i]);
            return solves[i];
        };
        size_t lo = 0, hi = levels.size(); // the first level that meets the limit is in [lo, hi]
        const double shortest_m = graph.grid().greatCircleDistance_m();
        while (held == Held::Speed && lo < hi && levels[lo] * kMpsPerKnot * T_s_ < shortest_m * (1.0 - 1e-12))
            ++lo; // even the great circle takes longer than the limit
        while (lo < hi) {
            const size_t mid = lo + (hi - lo) / 2;
            report(0.1, kNaN);
            if (solved(mid).bound.timeFeasible)
                hi = mid;
            else
                lo = mid + 1;
        }
        StrategyResult r = emptyResult();
        if (lo == levels.size()) {
            r.infeasibleReason = infeasibleReason(held, levels, graph);
            return r;
        }
        const double tol = v_.search.optimalityGap_pct / 100.0;
        double incumbent = kInfinity, lowerBound = kInfinity;
        const LevelSolve* best = nullptr;
        std::vector<PathStep> bestPath;
        for (size_t i = lo; i < levels.size(); ++i) {
            LevelSolve& s = solved(i);
            const double unlimited = s.bound.leastFuelToGo_kg[static_cast<size_t>(graph.source())];
            if (incumbent < kInfinity && unlimited >= incumbent * (1.0 - tol)) {
                lowerBound = std::min(lowerBound, unlimited);
                break;
            }
            if (!s.bound.timeFeasible)
                continue;
            const double start = timeDependent_ ? costedIfInTime(*s.costs, s.bound.upperBoundPath) : s.bound.upperBound_kg;
            if (start < incumbent) {
                incumbent = start;
                best = &s;
                bestPath = s.bound.upperBoundPath;
            }
            const double before = incumbent;
            const double fraction = 0.2 + 0.8 * static_cast<double>(i - lo) / static_cast<double>(levels.size() - lo);
            lowerBound = std::min(lowerBound, closeGap(*s.costs, s.bound, incumbent, bestPath, fraction, fraction));
            if (incumbent < before)
                best = &s;
        }
        finishFixed(r, held, best, bestPath, std::min(lowerBound, incumbent));
        if (v_.etaCurve.enabled())
            r.etaCurve = fixedLevelCurve(r, graph, levels.size(), [&](size_t i) { return &solved(i); });
        keptSolves_ = std::move(solves); // lastCosts_ points into them
        return r;
    }

    /// The fixed-level curve: the least over the levels at each time limit.
    /// Levels are taken upwards from the lowest that arrives by the curve's
    /// end, until one's least fuel with no time limit is no less than what
    /// every reachable point already burns (no level above can then help).
    std::vector<EtaPoint> fixedLevelCurve(const StrategyResult& r, const RouteGraph& graph, size_t count,
                                          const std::function<LevelSolve*(size_t)>& levelAt)
    {
        CurveBuilder curve(v_.etaCurve.timeLimits_h());
        if (r.feasible)
            curve.addRoute(r.fuel_t * 1000.0, r.eta_h * 3600.0);
        auto leastTime = [&](size_t i) {
            const LevelSolve* s = levelAt(i);
            return s ? s->bound.leastTime_s : kInfinity;
        };
        if (count == 0)
            return {};
        const double reachable_s = leastTime(count - 1); // the top level is the fastest
        size_t lo = 0, hi = count;
        while (lo < hi) {
            const size_t mid = lo + (hi - lo) / 2;
            if (leastTime(mid) <= curve.horizon_s())
                hi = mid;
            else
                lo = mid + 1;
        }
        std::vector<std::pair<const LevelSolve*, std::vector<double>>> searched;
        double unsearched = kInfinity;
        for (size_t i = lo; i < count; ++i) {
            const LevelSolve* s = levelAt(i);
            if (!s || s->bound.leastTime_s == kInfinity)
                continue;
            const double unlimited = s->bound.leastFuelToGo_kg[static_cast<size_t>(graph.source())];
            const double worst = curve.worstUpper_kg(reachable_s);
            if (unlimited >= worst) {
                unsearched = unlimited;
                break;
            }
            std::vector<double> bounds = addCurveFronts(curve, *s->costs, s->bound, worst);
            if (!bounds.empty())
                searched.emplace_back(s, std::move(bounds));
        }
        closeCurveGaps(curve, searched, unsearched);
        return curve.points();
    }

    /// One point of the curve solved on its own with these costs (closeGap at
    /// its limit, against the route it has): a cheaper route found joins the
    /// curve; returns the costs' proven bound at that limit.
    double solveAtLimit(CurveBuilder& curve, const ArcCosts& costs, size_t i)
    {
        const double limit_s = curve.limits_s()[i];
        const LagrangianBound at = computeLagrangianBound(costs, limit_s, 50, keepGoing());
        throwIfCancelled(at.cancelled);
        double best = curve.upper_kg(i);
        std::vector<PathStep> path;
        const double proven = closeGap(costs, at, best, path, lastFraction_, lastFraction_, limit_s);
        double time_s = 0.0, fuel_kg = 0.0;
        if (!path.empty() && sailed(costs, path, time_s, fuel_kg))
            curve.addRoute(fuel_kg, time_s);
        return proven;
    }

    /// The fronts' lower mode is loose on one-option graphs (labels of
    /// paths a little longer merge with shorter ones): at each limit still
    /// outside the gap, every level whose bound there lets it beat the
    /// route by more than the gap is solved at that limit alone (closeGap),
    /// which raises its bound or finds the cheaper route. The limit's bound
    /// is then the least over the levels, `unsearched` for those above.
    void closeCurveGaps(CurveBuilder& curve, std::vector<std::pair<const LevelSolve*, std::vector<double>>>& searched,
                        double unsearched)
    {
        const double tol = v_.search.optimalityGap_pct / 100.0;
        const std::vector<double>& limits = curve.limits_s();
        for (size_t i = 0; i < limits.size(); ++i) {
            auto least = [&] {
                double l = unsearched;
                for (const auto& [level, bounds] : searched)
                    l = std::min(l, bounds[i]);
                return l;
            };
            for (auto& [level, bounds] : searched) {
                const double upper = curve.upper_kg(i);
                if (upper == kInfinity || least() >= upper * (1.0 - tol) || bounds[i] >= upper * (1.0 - tol) ||
                    level->bound.leastTime_s > limits[i])
                    continue;
                bounds[i] = std::max(bounds[i], solveAtLimit(curve, *level->costs, i));
            }
            curve.setLower(i, least());
        }
    }

    void finishFixed(StrategyResult& r, Held held, const LevelSolve* best, const std::vector<PathStep>& bestPath,
                     double lowerBound)
    {
        if (!best) {
            r.infeasibleReason = "no path meets the time limit of " + fixedText(v_.timeLimit_h, 1) +
                                 " h with the sea met on the way";
            return;
        }
        fill(r, *best->costs, bestPath, lowerBound);
        if (held == Held::Speed)
            r.speed_kn = best->level;
        else
            r.rpm = best->level;
        lastLevel_ = best->level;
        lastPath_ = bestPath;
        lastCosts_ = best->costs.get();
    }

    /// One level's table (a forecast's bounded only over the times a ship
    /// can be on each edge, as for variable-rpm) and its Lagrangian bound.
    LevelSolve solveLevelTable(Held held, const RouteGraph& graph, double level)
    {
        LevelSolve s;
        s.level = level;
        s.costs = std::make_unique<ArcCosts>(graph, 1, evaluatorFor(held, level), timeDependent_,
                                             timeDependent_ ? std::vector<double>{0.0} : boundTimes_, ctx_.threads,
                                             nullptr, keepGoing(), spansFor(held, level));
        throwIfCancelled(s.costs->cancelled());
        if (timeDependent_) {
            const std::vector<double> rpmLevels = usableRpmLevels(v_);
            tightenToWindows(*s.costs, (rpmLevels.empty() ? v_.rpm.max : rpmLevels.back()) / 60.0);
        }
        s.bound = computeLagrangianBound(*s.costs, T_s_, 50, keepGoing());
        throwIfCancelled(s.bound.cancelled);
        return s;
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
        // Where the rounds start on the bar: on a sea that changes in time
        // they are most of the work. On the 10-day benchmark the table and
        // bound took 14 s of 361 s at 21 nodes a side, 12 s of 38 s at 10
        // (the bar stood at 70 % after them when this was 0.4).
        const double roundsFrom = timeDependent_ ? 0.15 : 0.4;
        const RouteGraph& graph = *ctx_.routeGraph;
        std::vector<double> rps;
        for (double l : levels)
            rps.push_back(l / 60.0);
        const LegModel* legModel = ctx_.legs;
        // With a sea that changes in time the optimistic table is first
        // built at one departure only, then over the times each edge can
        // really be sailed (restrictToWindows): a tighter bound, and a table
        // bounded over ~1/4 of the times.
        auto costs = std::make_unique<ArcCosts>(
            graph, static_cast<int>(levels.size()),
            [legModel, rps](const LegGeometry& g, int o, double t) { return legModel->atRps(g, rps[static_cast<size_t>(o)], t); },
            timeDependent_, timeDependent_ ? std::vector<double>{0.0} : boundTimes_, ctx_.threads,
            [legModel, rps](const LegGeometry& g, double t, LegOutcome* out) {
                legModel->atRpsLevels(g, rps.data(), static_cast<int>(rps.size()), t, out);
            },
            keepGoing(),
            [legModel, rps](const LegGeometry& g, double from, double to, LegBounds* out) {
                legModel->boundsAtRpsLevels(g, rps.data(), static_cast<int>(rps.size()), from, to, out);
            });
        throwIfCancelled(costs->cancelled());
        if (timeDependent_)
            tightenToWindows(*costs, rps.back());
        report(0.75 * roundsFrom);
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
        report(roundsFrom);
        double lowerBound = bound.lowerBound_kg;
        if (v_.search.kind == SearchKind::Buckets) {
            lowerBound = closeGap(*costs, bound, incumbent, bestPath, roundsFrom, 1.0);
        } else {
            LabelSearchResult found = search(*costs, bound, incumbent);
            if (found.found && found.fuel_kg < incumbent) {
                incumbent = found.fuel_kg;
                bestPath = found.path;
            }
        }
        if (incumbent == kInfinity) {
            r.infeasibleReason = exhausted_ ? "the search stopped at its label limit before finding a path that meets "
                                              "the time limit of " + fixedText(v_.timeLimit_h, 1) + " h"
                                            : "no path meets the time limit of " + fixedText(v_.timeLimit_h, 1) + " h";
            return r;
        }
        fill(r, *costs, bestPath, lowerBound);
        if (v_.etaCurve.enabled()) {
            r.etaCurve = variableRpmCurve(*costs, bound, incumbent, r.eta_h * 3600.0);
        }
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
    /// Brackets the optimum over one set of costs (one level, or every rpm
    /// level) between a real path and a lower bound, refining the time
    /// buckets until the bound proves the incumbent within the optimality
    /// gap: each round finds the best path it can (upper-bound mode) and a
    /// bound no path can beat (lower-bound mode), both pruned against the
    /// incumbent. Raises `incumbent` and `bestPath` when it finds a cheaper
    /// path; returns a lower bound on these costs' optimum, or on the
    /// incumbent's less the gap when nothing here can beat it by more.
    /// Progress runs from `from` to `to`.
    double closeGap(const ArcCosts& costs, const LagrangianBound& bound, double& incumbent,
                    std::vector<PathStep>& bestPath, double from, double to)
    {
        return closeGap(costs, bound, incumbent, bestPath, from, to, T_s_);
    }

    /// closeGap() for another time limit (a point of the fuel–ETA curve).
    double closeGap(const ArcCosts& costs, const LagrangianBound& bound, double& incumbent,
                    std::vector<PathStep>& bestPath, double from, double to, double limit_s)
    {
        const double tol = v_.search.optimalityGap_pct / 100.0;
        double lower = bound.lowerBound_kg;
        auto closed = [&] { return incumbent < kInfinity && lower >= incumbent * (1.0 - tol) * (1.0 - 1e-12); };
        // With a sea that changes in time every label looks the weather up
        // again for each edge, so buckets start at 0.4 h and a finer round
        // runs only while its searches fit the budgets above: there the
        // lower-bound mode costs each leg over the span of times its paths
        // can be there, a bucket wide, and its cut pieces keep floors that
        // may belong to paths in the other piece, so the slack grows with
        // the stages as well as the bucket (on the 10-day benchmark the
        // gap is 0.35 % and 0.069 % at 360 and 90 s with 80 stages, 1.85 %,
        // 0.43 % and 0.057 % at 360, 90 and 22.5 s with 640); the gap
        // reported is what they did prove. The time a round
        // takes follows the pieces of legs it reads, not its labels: a leg
        // of 320 stages has 3 pieces, one of 80 has 12.
        double resolution_s = timeDependent_ ? kTimeDependentBucket_s : limit_s / kFirstBuckets;
        const int rounds = timeDependent_ ? kTimeDependentRounds : kBucketRounds;
        // Progress on a sea that changes in time counts the pieces of sea
        // read, not rounds: each round reads about four times the last one's,
        // so a round's share of the bar is its pieces' share of those done
        // and those the rounds still to come would read. The rounds to come
        // are those the gap still needs, narrowing as the last round did (by
        // 4 before there are two, or when the last did not halve it), within
        // the budgets: on the 10-day benchmark the gap went 1.2 %, 0.19 %,
        // 0.04 %, and counting every round the budgets allow left the bar at
        // a third when the last round began, which took two thirds of the
        // time.
        double piecesDone = 0.0, lastPieces = 0.0, lastLabels = 0.0, gapBefore = kNaN;
        // The budgets' rule: the next round reads and keeps about four times
        // as many.
        auto nextRoundFits = [](double pieces, double labels) {
            return 4.0 * labels <= kTimeDependentLabelBudget ||
                   (4.0 * labels <= kTimeDependentLabelCap && 4.0 * pieces <= kTimeDependentPieceBudget);
        };
        auto fractionAt = [&](int round) {
            if (!timeDependent_ || round == 0)
                return static_cast<double>(round) / rounds;
            const double gap = gapOf(lower, incumbent), goal = 100.0 * tol;
            int needed = rounds;
            if (std::isfinite(gap) && goal > 0.0 && gap > goal) {
                const double narrowing = std::isfinite(gapBefore) && gapBefore > 2.0 * gap ? gapBefore / gap : 4.0;
                needed = static_cast<int>(std::ceil(std::log(gap / goal) / std::log(narrowing)));
            }
            double toCome = 0.0;
            double pieces = lastPieces, labels = lastLabels;
            for (int r = round; r < rounds && needed > 0 && nextRoundFits(pieces, labels);
                 ++r, --needed, pieces *= 4.0, labels *= 4.0)
                toCome += 4.0 * pieces;
            return piecesDone + toCome > 0.0 ? piecesDone / (piecesDone + toCome) : static_cast<double>(round) / rounds;
        };
        // A round that narrows the gap less than the last adds rounds to
        // come; the bar then waits rather than going back.
        double shown = 0.0;
        // The costs and bound a round searches with: on a sea that changes
        // in time, after the first round, a copy of the table narrowed to
        // the times the last round's lower search held each node at.
        const ArcCosts* roundCosts = &costs;
        const LagrangianBound* roundBound = &bound;
        std::unique_ptr<ArcCosts> narrowed;
        LagrangianBound narrowedBound;
        std::vector<double> narrowedTimes;
        TimedToGo toGo;
        // One round always runs: the bound may prove the start within the gap,
        // but the buckets usually find a better path at little cost.
        for (int round = 0; round < rounds && (round == 0 || !closed()); ++round) {
            shown = std::max(shown, fractionAt(round));
            report(from + (to - from) * shown, gapOf(lower, incumbent));
            if (round > 0)
                gapBefore = gapOf(lower, incumbent);
            BucketSearchOptions o;
            o.timeLimit_s = limit_s;
            o.resolution_s = resolution_s;
            o.bound = roundBound;
            o.prune_kg = incumbent;
            o.keepGoing = keepGoing();
            o.toGo = toGo.empty() ? nullptr : &toGo;
            if (timeDependent_)
                o.keepSlope_kg_per_s = kTimeDependentKeepFactor * roundBound->lambda;
            BucketSearchResult upper, low;
            auto takeUpper = [&] {
                throwIfCancelled(upper.cancelled);
                expanded_ += upper.labels;
                if (upper.found && upper.fuel_kg < incumbent) {
                    incumbent = upper.fuel_kg;
                    bestPath = upper.path;
                }
            };
            if (timeDependent_ && ctx_.threads > 1 && incumbent < kInfinity) {
                // On a sea that changes in time each search takes minutes on
                // one core (every label costs its legs at its own times), so
                // the lower one runs beside the upper, pruned against the
                // route found before this round instead of this round's: it
                // keeps a few more labels, and is a bound all the same.
                BucketSearchOptions lowerOptions = o;
                lowerOptions.lowerBound = true;
                auto lowerRun = std::async(std::launch::async, [&] { return bucketSearch(*roundCosts, lowerOptions); });
                upper = bucketSearch(*roundCosts, o);
                low = lowerRun.get();
                takeUpper();
            } else {
                upper = bucketSearch(*roundCosts, o);
                takeUpper();
                if (closed())
                    break;
                o.lowerBound = true;
                o.prune_kg = incumbent;
                low = bucketSearch(*roundCosts, o);
            }
            throwIfCancelled(low.cancelled);
            expanded_ += low.labels;
            lastLabels = static_cast<double>(std::max(upper.labels, low.labels));
            lastPieces = static_cast<double>(std::max(upper.piecesCosted, low.piecesCosted));
            piecesDone += lastPieces;
            lower = std::max(lower, low.found ? std::min(low.fuel_kg, incumbent) : incumbent);
            resolution_s /= 4.0;
            // No label of the lower search arrives in time: no path does.
            if (incumbent == kInfinity && !low.found)
                break;
            if (timeDependent_ && !nextRoundFits(lastPieces, lastLabels))
                break;
            // Every path that can still beat the incumbent passes each node
            // within the hull of the spans this lower search held there
            // (BucketSearchResult::windowFrom_s), so the table narrowed to
            // those windows still bounds every such path, and its sea is
            // read over hours rather than the days a ship could be there.
            // The next round's bound prunes on it. On the 10-day benchmark
            // at 80 stages the bound rose from 763.5 t to 772.0 t after the
            // first round, and the second round read 3.1 M pieces instead of
            // 8.1 M at 20 a side (read at the forecast's steps; every 20 min,
            // kNarrowedSample_s, the bound is 767.6 t and the plan takes
            // 74 s where no narrowing took 103 s). Its windows are cut into
            // spans of kNarrowedSample_s, each bounded as a whole.
            if (timeDependent_ && low.found && round + 1 < rounds && !closed()) {
                if (!narrowed) {
                    narrowed = costs.clone();
                    for (double t = 0.0; t <= boundTimes_.back() + 1e-9; t += kNarrowedSample_s)
                        narrowedTimes.push_back(t);
                }
                // The same spans fill the fuel to go by departure time, which
                // the next round's searches prune on as well. Its multipliers
                // are this round's, and the narrowed bound keeps them: a
                // search's labels carry their values for its bound's λ.
                // On the 10-day benchmark at 80 stages × 20 a side it cut the
                // last round's lower search from 109 821 labels to 16 175,
                // and the plan from 88 s to 44 s (the same 796.12 t, gap
                // 0.06 %).
                const double lambda = roundBound->lambda;
                toGo.lambdas = timedToGoMultipliers(lambda);
                toGo.limit_s = limit_s;
                toGo.subdivisions = kToGoSubdivisions;
                narrowed->restrictToWindows(low.windowFrom_s, low.windowTo_s, narrowedTimes, ctx_.threads, keepGoing(),
                                            &toGo);
                throwIfCancelled(narrowed->cancelled());
                narrowedBound = computeLagrangianBound(*narrowed, limit_s, 50, keepGoing());
                throwIfCancelled(narrowedBound.cancelled);
                pinMultiplier(narrowedBound, *narrowed, lambda);
                lower = std::max(lower, std::min(incumbent, toGoAtDeparture(toGo, costs.graph().source(), limit_s)));
                roundCosts = narrowed.get();
                roundBound = &narrowedBound;
            }
        }
        if (closed() || incumbent == kInfinity || timeDependent_)
            return std::min(lower, incumbent);
        // The buckets did not close it: the exact label search, pruned
        // against the incumbent less the gap, does.
        LabelSearchResult found = search(costs, bound, incumbent, SearchKind::AStar, limit_s);
        if (found.found && found.fuel_kg < incumbent) {
            incumbent = found.fuel_kg;
            bestPath = found.path;
        }
        if (!found.exhausted)
            lower = std::max(lower, std::min(incumbent, incumbent * (1.0 - tol)));
        return std::min(lower, incumbent);
    }

    /// Adds one set of costs' fronts to the curve, up to the curve's last
    /// time limit. A coarse pass first finds a route at every limit it can;
    /// the fine passes then drop labels that cannot beat the route at any
    /// limit they can still meet (or `prune_kg`).
    /// Returns the set's bound at each limit (empty when it arrives by none).
    std::vector<double> addCurveFronts(CurveBuilder& curve, const ArcCosts& costs, const LagrangianBound& bound,
                                       double prune_kg)
    {
        if (bound.leastTime_s > curve.horizon_s())
            return {}; // also when no path at all: the bound then has no fuel to go
        BucketSearchOptions o;
        o.timeLimit_s = curve.horizon_s();
        o.bound = &bound;
        o.prune_kg = prune_kg;
        o.keepGoing = keepGoing();
        for (double buckets : {kFirstBuckets / 4.0, kFirstBuckets * 4.0}) {
            o.resolution_s = curve.horizon_s() / buckets;
            o.curveLimits_s = curve.limits_s();
            o.curveUpper_kg = curve.upper_kg();
            const BucketSearchResult upper = bucketSearch(costs, o);
            throwIfCancelled(upper.cancelled);
            expanded_ += upper.labels;
            curve.addUpperFront(upper);
        }
        o.lowerBound = true;
        o.curveUpper_kg = curve.upper_kg();
        const BucketSearchResult lower = bucketSearch(costs, o);
        throwIfCancelled(lower.cancelled);
        expanded_ += lower.labels;
        std::vector<double> pruned = o.curveUpper_kg;
        for (double& p : pruned)
            p = std::min(p, prune_kg);
        return curve.addLowerFront(lower, pruned);
    }

    /// The fuel to go by departure span's bound on every path that can still
    /// beat the route found (those that pass each node within its window).
    static double toGoAtDeparture(const TimedToGo& toGo, int source, double limit_s)
    {
        std::vector<double> rest(toGo.lambdas.size());
        toGo.leastOver(source, 0.0, 0.0, rest.data());
        double best = 0.0;
        for (size_t k = 0; k < rest.size(); ++k)
            best = std::max(best, rest[k] - toGo.lambdas[k] * limit_s * (1.0 + 1e-12));
        return best;
    }

    static double gapOf(double lower, double upper)
    {
        return upper < kInfinity && upper > 0 ? 100.0 * std::max(0.0, upper - lower) / upper : kNaN;
    }

    /// With a sea that changes in time the bound's relaxed path is costed on
    /// the optimistic table; sailed at the times the ship is really on each
    /// leg it is a true upper bound when it still meets the limit, and the
    /// exact search then prunes against it from the start.
    double costedIfInTime(const ArcCosts& costs, const std::vector<PathStep>& path) const
    {
        double t = 0.0, fuel = 0.0;
        if (path.empty() || !sailed(costs, path, t, fuel))
            return kInfinity;
        return t <= T_s_ * (1.0 + 1e-12) ? fuel : kInfinity;
    }

    /// The times a ship can be at each node: no earlier than the least time
    /// from the departure, no later than the limit less the least time to
    /// go. Both come from the top rpm alone (speed made good rises with rpm,
    /// LegModel::atSpeedOverGround), bounded over the 3-hour spans between
    /// the bound times, which costs one option instead of all. The grid is
    /// a DAG by stage with node ids in stage order, so one pass each way
    /// gives both.
    void tightenToWindows(ArcCosts& costs, double topRps)
    {
        const RouteGraph& g = costs.graph();
        // The windows depend on the graph only: the fixed levels share them.
        if (windowsGraph_ == &g && windowsRps_ == topRps) {
            costs.restrictToWindows(earliest_, latest_, boundTimes_, ctx_.threads);
            return;
        }
        // Stage by stage from the departure: a node's out-edges are bounded
        // over the departures from its least time on (no ship leaves it
        // earlier), which that stage's in-edges have just given; before,
        // over the whole voyage, the table took 7.0 s of a 44 s plan on the
        // 10-day benchmark at 20 a side.
        ArcCosts fastest(g, 1, evaluatorFor(Held::Rpm, topRps * 60.0), true, {0.0}, ctx_.threads, nullptr, nullptr,
                         spansFor(Held::Rpm, topRps * 60.0));
        const size_t n = static_cast<size_t>(g.nodeCount());
        std::vector<double> earliest(n, kInfinity), horizon(n, horizon_s(v_)), toGo(n, kInfinity);
        earliest[static_cast<size_t>(g.source())] = 0.0;
        for (int begin = 0; begin < g.nodeCount(); begin += g.nodesPerStage()) {
            const int end = std::min(g.nodeCount(), begin + g.nodesPerStage());
            fastest.restrictEdgesToWindows(g.outBegin(begin), g.outEnd(end - 1), earliest, horizon, boundTimes_,
                                           ctx_.threads);
            for (int v = begin; v < end; ++v)
                for (int e = g.outBegin(v); e < g.outEnd(v); ++e)
                    earliest[static_cast<size_t>(g.edge(e).to)] =
                        std::min(earliest[static_cast<size_t>(g.edge(e).to)],
                                 earliest[static_cast<size_t>(v)] + fastest.tableTime_s(e, 0));
        }
        toGo[static_cast<size_t>(g.target())] = 0.0;
        for (int v = g.nodeCount() - 1; v >= 0; --v)
            for (int e = g.outBegin(v); e < g.outEnd(v); ++e)
                toGo[static_cast<size_t>(v)] =
                    std::min(toGo[static_cast<size_t>(v)], fastest.tableTime_s(e, 0) + toGo[static_cast<size_t>(g.edge(e).to)]);
        std::vector<double> latest(n);
        for (size_t v = 0; v < n; ++v)
            latest[v] = horizon_s(v_) - toGo[v];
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

    /// evaluatorFor()'s bounds over a span of departure times.
    ArcCosts::SpanEvaluator spansFor(Held held, double level) const
    {
        const LegModel* legs = ctx_.legs;
        if (held == Held::Speed) {
            const double v_mps = level * kMpsPerKnot;
            return [legs, v_mps](const LegGeometry& g, double from, double to, LegBounds* out) {
                *out = legs->boundsAtSpeedOverGround(g, v_mps, from, to);
            };
        }
        const double rps = level / 60.0;
        return [legs, rps](const LegGeometry& g, double from, double to, LegBounds* out) {
            legs->boundsAtRpsLevels(g, &rps, 1, from, to, out);
        };
    }

    LabelSearchResult search(const ArcCosts& costs, const LagrangianBound& bound, double incumbent)
    {
        return search(costs, bound, incumbent, v_.search.kind, T_s_);
    }

    LabelSearchResult search(const ArcCosts& costs, const LagrangianBound& bound, double incumbent, SearchKind kind,
                             double limit_s)
    {
        LabelSearchOptions o;
        o.kind = kind;
        o.timeLimit_s = limit_s;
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
        return [this] { return !ctx_.progress || ctx_.progress(lastFraction_, lastGap_pct_); };
    }

    static void throwIfCancelled(bool cancelled)
    {
        if (cancelled)
            throw SolveCancelled{};
    }

    void report(double fraction, double gap_pct = kNaN)
    {
        lastFraction_ = fraction;
        lastGap_pct_ = gap_pct;
        if (ctx_.progress && !ctx_.progress(fraction, gap_pct))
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
        ArcCosts c(graph, 1, evaluatorFor(held, top), timeDependent_, boundTimes_, ctx_.threads, nullptr, nullptr,
                   spansFor(held, top));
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
        if (!exhausted_ && r.gap_pct > v_.search.optimalityGap_pct + 1e-9)
            r.notes.push_back("proven within " + gapWithinText(r.gap_pct) +
                              " % of the optimum over the grid, not the " +
                              trimmedFixedText(v_.search.optimalityGap_pct, 6) + " % of optimality_gap_pct: " +
                              (timeDependent_ ? "on a sea that changes in time the bucket search stops after " +
                                                    std::to_string(kTimeDependentRounds) +
                                                    " rounds, or before a round whose searches would keep over " +
                                                    std::to_string(static_cast<long long>(kTimeDependentLabelBudget)) +
                                                    " labels and either read the sea for over " +
                                                    std::to_string(static_cast<long long>(kTimeDependentPieceBudget)) +
                                                    " leg pieces or keep over " +
                                                    std::to_string(static_cast<long long>(kTimeDependentLabelCap)) + " labels"
                                              : std::string("the search could not close it")));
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
    double lastGap_pct_ = kNaN;
    double lastLevel_ = 0.0;
    std::vector<PathStep> lastPath_;
    const ArcCosts* lastCosts_ = nullptr;
    std::vector<LevelSolve> keptSolves_;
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
    case HeldLevel::Rpm: {
        const Held held = heldLevel(strategy) == HeldLevel::Speed ? Held::Speed : Held::Rpm;
        r = !onGreatCircle && ctx.settings.search.kind == SearchKind::Buckets ? s.fixedLevelAscending(held, graph)
                                                                            : s.fixedLevel(held, graph, !onGreatCircle);
        break;
    }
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
