// The label search against brute force on grids small enough to enumerate
// every route and every rpm choice.
#include "environment/PaperEnvironment.h"
#include "search/ArcCosts.h"
#include "search/BucketSearch.h"
#include "search/LabelSearch.h"
#include "search/LagrangianBound.h"
#include "sailing/LegModel.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <utility>
#include <vector>

using namespace passage::core;

namespace {

struct Case {
    Voyage voyage;
    EnvironmentPtr env;
    std::unique_ptr<RouteGrid> grid;
    std::unique_ptr<RouteGraph> graph;
    std::unique_ptr<LegModel> legs;
    std::vector<double> rpm;
    std::unique_ptr<ArcCosts> costs;
    std::vector<double> boundTimes;
};

/// A storm on the route: Beaufort 2 with a bump to 9 a degree or so wide
/// around a longitude that starts at 150° E and moves east at 0.25° an hour,
/// slower than a ship sailing east (about 0.4° an hour here), so a ship
/// that is at a place earlier can meet worse weather there.
class StormEnvironment : public Environment {
public:
    Conditions at(const LatLon& p, double time_s) const override
    {
        const double centre = 150.0 + 0.25 * time_s / 3600.0;
        const double d = (p.lon_deg - centre) / 1.0;
        Conditions c;
        c.beaufort = 2.0 + 7.0 * std::exp(-d * d);
        return c;
    }
    // d falls as the storm moves east: over [from, to] it runs from d(to)
    // to d(from), and BN is greatest at d = 0, least at the largest |d|.
    SeaRange rangeOver(const LatLon& p, double from_s, double to_s) const override
    {
        const double dHi = p.lon_deg - 150.0 - 0.25 * from_s / 3600.0, dLo = p.lon_deg - 150.0 - 0.25 * to_s / 3600.0;
        const double nearest = dLo <= 0.0 && dHi >= 0.0 ? 0.0 : std::min(std::fabs(dLo), std::fabs(dHi));
        const double farthest = std::max(std::fabs(dLo), std::fabs(dHi));
        SeaRange r = SeaRange::of(at(p, from_s));
        r.beaufortMost = 2.0 + 7.0 * std::exp(-nearest * nearest);
        r.beaufortLeast = 2.0 + 7.0 * std::exp(-farthest * farthest);
        r.wholeBeaufort = false;
        return r;
    }
    bool timeDependent() const override { return true; }
    std::string describe() const override { return "a storm moving east"; }
};

std::unique_ptr<Case> smallCase(double timeLimit_h, GridSettings grid = {5, 2, 40.0, 1}, EnvironmentPtr env = nullptr)
{
    auto c = std::make_unique<Case>();
    c->voyage.departure = {"A", {34.8, 140.2}};
    c->voyage.arrival = {"B", {40.0, 160.0}};
    c->voyage.grid = grid;
    c->voyage.timeLimit_h = timeLimit_h;
    c->env = env ? env : std::make_shared<PaperEnvironment>(PaperEnvironment::Settings{});
    c->grid = std::make_unique<RouteGrid>(c->voyage.departure.position, c->voyage.arrival.position, c->voyage.grid);
    c->graph = std::make_unique<RouteGraph>(*c->grid, 1);
    c->legs = std::make_unique<LegModel>(c->voyage.legModelSettings(), c->env);
    c->rpm = {66.0, 72.0, 78.0, 84.0};
    const auto* legs = c->legs.get();
    const auto levels = c->rpm;
    std::vector<double>& boundTimes = c->boundTimes;
    for (double t_h = 0.0; t_h <= timeLimit_h; t_h += 1.0)
        boundTimes.push_back(t_h * 3600.0);
    std::vector<double> rps;
    for (double l : levels)
        rps.push_back(l / 60.0);
    c->costs = std::make_unique<ArcCosts>(
        *c->graph, 4,
        [legs, levels](const LegGeometry& g, int o, double t) {
            return legs->atRps(g, levels[static_cast<size_t>(o)] / 60.0, t);
        },
        c->env->timeDependent(), boundTimes, 1, nullptr, nullptr,
        [legs, rps](const LegGeometry& g, double from, double to, LegBounds* out) {
            legs->boundsAtRpsLevels(g, rps.data(), static_cast<int>(rps.size()), from, to, out);
        });
    return c;
}

/// Every path in time and every rpm per leg, each leg costed at the time the
/// ship starts it, burning less than `below` (read at every step, so the
/// caller may lower it as paths arrive): `arrived` gets each at the arrival,
/// with the nodes of its way, the times it was at them and the fuel burnt by
/// then, and its fuel.
struct WayPoint {
    int node;
    double time_s;
    double fuel_kg;
};
void forEachPath(const ArcCosts& c, double T, const double& below,
                 const std::function<void(const std::vector<WayPoint>&, double)>& arrived)
{
    const RouteGraph& g = c.graph();
    std::vector<WayPoint> way;
    std::function<void(int, double, double)> go = [&](int v, double t, double f) {
        if (t > T || f >= below)
            return;
        way.push_back({v, t, f});
        if (v == g.target()) {
            arrived(way, f);
        } else {
            for (int e = g.outBegin(v); e < g.outEnd(v); ++e)
                for (int o = 0; o < c.options(); ++o) {
                    double dt = 0.0, df = 0.0;
                    if (c.evaluate(e, o, t, dt, df))
                        go(g.edge(e).to, t + dt, f + df);
                }
        }
        way.pop_back();
    };
    go(g.source(), 0.0, 0.0);
}

// Every path and every rpm per leg: 5 stages, 5 nodes a side, 4 levels.
double bruteForce(const ArcCosts& c, double T)
{
    double best = kInfinity;
    forEachPath(c, T, best, [&](const std::vector<WayPoint>&, double f) { best = f; });
    return best;
}

/// A swell whose Beaufort number runs 1-8 in waves about 19° of longitude
/// long that travel east at 0.5° an hour, slower than the ship: the sea a
/// leg meets depends smoothly on when it is sailed.
class SwellEnvironment : public Environment {
public:
    Conditions at(const LatLon& p, double time_s) const override
    {
        Conditions c;
        c.beaufort =
            4.5 + 3.5 * std::sin((p.lon_deg - 140.0) / 3.0 - time_s / (6.0 * 3600.0)) * std::cos((p.lat_deg - 37.0) / 2.0);
        return c;
    }
    // The sine's range over the phases of [from, to], which fall with time.
    SeaRange rangeOver(const LatLon& p, double from_s, double to_s) const override
    {
        const double hi = (p.lon_deg - 140.0) / 3.0 - from_s / (6.0 * 3600.0);
        const double lo = (p.lon_deg - 140.0) / 3.0 - to_s / (6.0 * 3600.0);
        double least = std::min(std::sin(lo), std::sin(hi)), most = std::max(std::sin(lo), std::sin(hi));
        const double twoPi = 2.0 * M_PI;
        if (!(hi - lo < twoPi)) {
            least = -1.0;
            most = 1.0;
        } else {
            if (std::floor((hi - M_PI / 2.0) / twoPi) * twoPi + M_PI / 2.0 >= lo)
                most = 1.0;
            if (std::floor((hi + M_PI / 2.0) / twoPi) * twoPi - M_PI / 2.0 >= lo)
                least = -1.0;
        }
        const double k = 3.5 * std::cos((p.lat_deg - 37.0) / 2.0);
        SeaRange r = SeaRange::of(at(p, from_s));
        r.beaufortLeast = 4.5 + std::min(k * least, k * most);
        r.beaufortMost = 4.5 + std::max(k * least, k * most);
        r.wholeBeaufort = false;
        return r;
    }
    bool timeDependent() const override { return true; }
    std::string describe() const override { return "a swell moving east"; }
};

/// On a sea that changes in time, at each limit (a multiple of the least
/// time) and bucket width: the lower mode bounds the brute-force optimum
/// (each leg costed when it is sailed), also pruned against the route as the
/// planner runs it, and the upper mode's route is a real one that meets the
/// limit.
void expectBucketsBracketBruteForce(const EnvironmentPtr& env, std::initializer_list<double> factors)
{
    auto c = smallCase(200.0, {5, 2, 40.0, 1}, env);
    ASSERT_TRUE(c->costs->timeDependent());
    const double least = computeLagrangianBound(*c->costs, 1e12).leastTime_s;
    for (double factor : factors) {
        const double T = factor * least;
        const double truth = bruteForce(*c->costs, T);
        ASSERT_LT(truth, kInfinity);
        const LagrangianBound b = computeLagrangianBound(*c->costs, T);
        EXPECT_LE(b.lowerBound_kg, truth * (1.0 + 1e-12));
        for (double resolution_s : {14400.0, 7200.0, 3600.0, 1800.0, 360.0, 60.0, 10.0}) {
            SCOPED_TRACE("limit " + std::to_string(factor) + " x the least time, buckets of " +
                         std::to_string(resolution_s) + " s");
            BucketSearchOptions o;
            o.timeLimit_s = T;
            o.resolution_s = resolution_s;
            o.bound = &b;
            const BucketSearchResult upper = bucketSearch(*c->costs, o);
            o.lowerBound = true;
            const BucketSearchResult lower = bucketSearch(*c->costs, o);
            ASSERT_TRUE(upper.found);
            ASSERT_TRUE(lower.found);
            EXPECT_LE(lower.fuel_kg, truth * (1.0 + 1e-12));
            EXPECT_GE(upper.fuel_kg, truth * (1.0 - 1e-12));
            // Pruned against the route, as the planner runs it: what it
            // proves (its least, or the route when nothing comes under it)
            // still bounds the optimum.
            o.prune_kg = upper.fuel_kg;
            const BucketSearchResult pruned = bucketSearch(*c->costs, o);
            EXPECT_LE(pruned.found ? std::min(pruned.fuel_kg, upper.fuel_kg) : upper.fuel_kg, truth * (1.0 + 1e-12));
            double t = 0.0, f = 0.0;
            for (const auto& s : upper.path) {
                double dt = 0.0, df = 0.0;
                ASSERT_TRUE(c->costs->evaluate(s.edge, s.option, t, dt, df));
                t += dt;
                f += df;
            }
            EXPECT_NEAR(f, upper.fuel_kg, 1e-6);
            EXPECT_LE(t, T * (1.0 + 1e-12));
        }
    }
}

} // namespace

class ExactSearch : public ::testing::TestWithParam<double> {};

TEST_P(ExactSearch, EveryKindMatchesBruteForceAndTheBoundHolds)
{
    auto c = smallCase(1000.0);
    const double leastTime = computeLagrangianBound(*c->costs, 1e12).leastTime_s;
    const double T = GetParam() * leastTime;
    const double truth = bruteForce(*c->costs, T);
    ASSERT_LT(truth, kInfinity);
    const LagrangianBound b = computeLagrangianBound(*c->costs, T);
    EXPECT_LE(b.lowerBound_kg, truth * (1.0 + 1e-12));
    EXPECT_GE(b.upperBound_kg, truth * (1.0 - 1e-12));
    for (SearchKind kind : {SearchKind::AStar, SearchKind::Dijkstra}) {
        for (bool pruning : {true, false}) {
            LabelSearchOptions o;
            o.kind = kind;
            o.timeLimit_s = T;
            o.bound = &b;
            o.pruneWithBound = pruning;
            const LabelSearchResult r = labelSearch(*c->costs, o);
            ASSERT_TRUE(r.found);
            EXPECT_NEAR(r.fuel_kg, truth, truth * 1e-12);
            EXPECT_LE(r.time_s, T);
            // The bound at every node holds for the path found.
            double f = 0.0, t = 0.0;
            for (const auto& s : r.path) {
                const int v = c->graph->edge(s.edge).from;
                EXPECT_LE(b.fuelToGoBound(v, T - t), r.fuel_kg - f + 1e-6);
                f += c->costs->tableFuel_kg(s.edge, s.option);
                t += c->costs->tableTime_s(s.edge, s.option);
            }
            EXPECT_NEAR(f, r.fuel_kg, 1e-6);
        }
    }
    LabelSearchOptions paper;
    paper.kind = SearchKind::PaperAStar;
    paper.timeLimit_s = T;
    paper.bound = &b;
    paper.pruneWithBound = false;
    const LabelSearchResult p = labelSearch(*c->costs, paper);
    ASSERT_TRUE(p.found);
    EXPECT_GE(p.fuel_kg, truth * (1.0 - 1e-12));
}

// The bucket search's two modes bracket the brute-force optimum at any bucket
// width, and meet it when buckets are narrower than labels are apart.
TEST_P(ExactSearch, BucketModesBracketBruteForceAndMeetItWhenFine)
{
    auto c = smallCase(1000.0);
    const double T = GetParam() * computeLagrangianBound(*c->costs, 1e12).leastTime_s;
    const double truth = bruteForce(*c->costs, T);
    const LagrangianBound b = computeLagrangianBound(*c->costs, T);
    for (double resolution_s : {3600.0, 360.0, 36.0, 1.0}) {
        for (double prune : {kInfinity, truth * 1.01}) {
            SCOPED_TRACE("buckets of " + std::to_string(resolution_s) + " s, prune at " + std::to_string(prune));
            BucketSearchOptions o;
            o.timeLimit_s = T;
            o.resolution_s = resolution_s;
            o.bound = &b;
            o.prune_kg = prune;
            const BucketSearchResult upper = bucketSearch(*c->costs, o);
            o.lowerBound = true;
            const BucketSearchResult lower = bucketSearch(*c->costs, o);
            ASSERT_TRUE(upper.found);
            ASSERT_TRUE(lower.found);
            EXPECT_GE(upper.fuel_kg, truth * (1.0 - 1e-12));
            EXPECT_LE(lower.fuel_kg, truth * (1.0 + 1e-12));
            // The upper mode's path is real: sailed, it burns and takes what it says.
            double f = 0.0, t = 0.0;
            for (const auto& s : upper.path) {
                f += c->costs->tableFuel_kg(s.edge, s.option);
                t += c->costs->tableTime_s(s.edge, s.option);
            }
            EXPECT_NEAR(f, upper.fuel_kg, 1e-6);
            EXPECT_NEAR(t, upper.time_s, 1e-6);
            EXPECT_LE(t, T * (1.0 + 1e-12));
            if (resolution_s == 1.0) {
                EXPECT_NEAR(upper.fuel_kg, truth, truth * 1e-9);
                EXPECT_NEAR(lower.fuel_kg, truth, truth * 1e-9);
            }
        }
    }
}

// Without fuel pruning the arrival's front is the fuel against arrival-time
// curve: at each time limit within it, its least fuel arriving in time is the
// brute-force optimum for that limit.
TEST(ExactSearch, TheArrivalFrontIsTheOptimumAtEveryTimeLimit)
{
    auto c = smallCase(1000.0);
    const double least = computeLagrangianBound(*c->costs, 1e12).leastTime_s;
    const double T = 1.6 * least;
    const LagrangianBound b = computeLagrangianBound(*c->costs, T);
    BucketSearchOptions o;
    o.timeLimit_s = T;
    o.resolution_s = 1.0;
    o.bound = &b;
    const BucketSearchResult r = bucketSearch(*c->costs, o);
    ASSERT_GT(r.front.size(), 5U);
    for (size_t i = 1; i < r.front.size(); ++i) {
        EXPECT_GT(r.front[i].time_s, r.front[i - 1].time_s);
        EXPECT_LT(r.front[i].fuel_kg, r.front[i - 1].fuel_kg);
    }
    for (double factor : {1.0, 1.05, 1.12, 1.3, 1.6}) {
        const double limit = factor * least;
        double fromFront = kInfinity;
        for (const auto& p : r.front)
            if (p.time_s <= limit * (1.0 + 1e-12))
                fromFront = std::min(fromFront, p.fuel_kg);
        const double truth = bruteForce(*c->costs, limit);
        EXPECT_NEAR(fromFront, truth, truth * 1e-9) << "at " << factor << " x the least time";
    }
}

// Time limits as multiples of the least time: from tight (near the top rpm
// everywhere) to loose (the least-fuel route at the lowest rpm meets it).
INSTANTIATE_TEST_SUITE_P(TimeLimits, ExactSearch, ::testing::Values(1.0, 1.02, 1.07, 1.15, 1.3, 2.0));

// A merged lower-bound label keeps the least time of its bucket, so it can
// gain up to a bucket at every node: over 60 stages at 0.25 h that is 15 h,
// worth λ × 15 h of fuel (half the voyage's here; without the value the
// bound was 16 % below the optimum). The value it carries, the
// least fuel + λ·time merged, loses only to the front's curvature, so the
// bound stays within 0.1 % of the exact optimum even at these buckets.
TEST(ExactSearch, CoarseBucketsStillBoundTightlyOnALongVoyage)
{
    auto c = smallCase(1000.0, {60, 3, 20.0, 1});
    const double T = 1.15 * computeLagrangianBound(*c->costs, 1e12).leastTime_s;
    const LagrangianBound b = computeLagrangianBound(*c->costs, T);
    LabelSearchOptions exact;
    exact.kind = SearchKind::AStar;
    exact.timeLimit_s = T;
    exact.bound = &b;
    const LabelSearchResult truth = labelSearch(*c->costs, exact);
    ASSERT_TRUE(truth.found);
    ASSERT_FALSE(truth.exhausted);
    BucketSearchOptions o;
    o.timeLimit_s = T;
    o.resolution_s = 900.0;
    o.bound = &b;
    o.lowerBound = true;
    const BucketSearchResult lower = bucketSearch(*c->costs, o);
    ASSERT_TRUE(lower.found);
    EXPECT_LE(lower.fuel_kg, truth.fuel_kg * (1.0 + 1e-12));
    EXPECT_GE(lower.fuel_kg, truth.fuel_kg * (1.0 - 1e-3));
    // The drift the value corrects is real: λ × 60 stages × 0.25 h is more
    // than a tenth of the fuel.
    EXPECT_GT(b.lambda * 60 * 900.0, 0.1 * truth.fuel_kg);
}

// On a sea that changes in time the lower mode costs a merged label's legs
// over the span of times its paths are at the node, cut at the buckets'
// edges; it still bounds the brute-force optimum (each leg costed when it is
// sailed) at every bucket width, and the upper mode's route is a real one
// that meets the limit.
// Costing a merged label at its earliest time only, as before, gave a
// "bound" 1.8 % above this optimum (180.1 t against 176.9 t) at coarse buckets.
TEST(ExactSearch, OnASeaThatChangesInTimeTheBucketsStillBracketBruteForce)
{
    expectBucketsBracketBruteForce(std::make_shared<StormEnvironment>(), {1.05, 1.2, 1.5});
}

TEST(ExactSearch, OnASwellThatChangesInTimeTheBucketsStillBracketBruteForce)
{
    // The least time on the optimistic table is well under what the swell
    // allows, so the limits start higher than the storm's.
    expectBucketsBracketBruteForce(std::make_shared<SwellEnvironment>(), {1.15, 1.3, 1.6});
}

/// The small grid on a sea that changes in time, with a limit of `factor` ×
/// its least time, the brute-force optimum there and the whole table's
/// Lagrangian bound.
struct TimedCase {
    std::unique_ptr<Case> c;
    double T = 0.0;
    double truth = kInfinity;
    LagrangianBound whole;
};
TimedCase timedCase(const EnvironmentPtr& env, double factor)
{
    TimedCase tc;
    tc.c = smallCase(200.0, {5, 2, 40.0, 1}, env);
    tc.T = factor * computeLagrangianBound(*tc.c->costs, 1e12).leastTime_s;
    tc.truth = bruteForce(*tc.c->costs, tc.T);
    tc.whole = computeLagrangianBound(*tc.c->costs, tc.T);
    return tc;
}

/// On a sea that changes in time the planner narrows the table, before each
/// round after the first, to the hull of the spans its last lower search
/// held at each node (BucketSearchResult::windowFrom_s), and the next round
/// searches on that. Checked on every path, round after round as the planner
/// runs them (each on the table the last narrowed, the buckets four times
/// finer): each path that arrives in time under the prune fuel passes every
/// node of its way inside the windows; the narrowed table (a copy) still
/// bounds the brute-force optimum, and the rounds' lower searches too. With
/// the prune fuel a hair over the optimum only the optimum is left to hold.
/// The first narrowing bounds no less tightly than the whole table, by
/// `tighterBy` of the optimum at least.
void expectWindowsHoldEveryPathUnderThePrune(const EnvironmentPtr& env, double factor, double tighterBy)
{
    const TimedCase tc = timedCase(env, factor);
    const auto& [c, T, truth, whole] = tc;
    ASSERT_LT(truth, kInfinity);
    const RouteGraph& g = c->costs->graph();
    for (double margin : {0.03, 1e-9}) {
        const double prune = (1.0 + margin) * truth;
        const ArcCosts* costs = c->costs.get();
        const LagrangianBound* bound = &whole;
        std::unique_ptr<ArcCosts> narrowed;
        LagrangianBound tight;
        double resolution_s = 3600.0;
        for (int round = 0; round < 4; ++round, resolution_s /= 4.0) {
            SCOPED_TRACE("prune " + std::to_string(margin) + " over the optimum, round " + std::to_string(round));
            BucketSearchOptions o;
            o.timeLimit_s = T;
            o.resolution_s = resolution_s;
            o.bound = bound;
            o.lowerBound = true;
            o.prune_kg = prune;
            const BucketSearchResult lower = bucketSearch(*costs, o);
            EXPECT_LE(lower.found ? std::min(lower.fuel_kg, prune) : prune, truth * (1.0 + 1e-12));
            ASSERT_EQ(lower.windowFrom_s.size(), static_cast<size_t>(g.nodeCount()));
            // Every path in time under the prune fuel, node by node.
            int paths = 0;
            forEachPath(*c->costs, T, prune, [&](const std::vector<WayPoint>& way, double) {
                ++paths;
                for (const auto& [node, at, burnt] : way) {
                    EXPECT_GE(at, lower.windowFrom_s[static_cast<size_t>(node)] - 1e-6) << "node " << node;
                    EXPECT_LE(at, lower.windowTo_s[static_cast<size_t>(node)] + 1e-6) << "node " << node;
                }
            });
            // Many ways to check, or at the hair only the optimum.
            EXPECT_GT(paths, margin > 0.01 ? 20 : 0);
            if (!lower.found)
                break; // nothing can come under the prune fuel: proven
            if (!narrowed)
                narrowed = c->costs->clone();
            narrowed->restrictToWindows(lower.windowFrom_s, lower.windowTo_s, c->boundTimes);
            tight = computeLagrangianBound(*narrowed, T);
            EXPECT_LE(tight.lowerBound_kg, truth * (1.0 + 1e-12));
            if (round == 0) {
                EXPECT_GE(tight.lowerBound_kg, whole.lowerBound_kg + tighterBy * truth);
                // The window of a node a ship can be at over hours, not the
                // whole voyage.
                double widest = 0.0;
                for (int v = 0; v < g.nodeCount(); ++v)
                    if (lower.windowFrom_s[static_cast<size_t>(v)] < kInfinity)
                        widest = std::max(widest, lower.windowTo_s[static_cast<size_t>(v)] -
                                                      lower.windowFrom_s[static_cast<size_t>(v)]);
                EXPECT_LT(widest, 0.25 * T);
            }
            costs = narrowed.get();
            bound = &tight;
        }
        // The copy was narrowed, not the table it came from.
        EXPECT_EQ(computeLagrangianBound(*c->costs, T).lowerBound_kg, whole.lowerBound_kg);
    }
}

TEST(ExactSearch, InAStormEveryPathThatCanBeatThePruneFuelPassesWithinTheLowerSearchsWindows)
{
    // The storm's bound is 1.4 % under the optimum with the whole table and
    // with the windows alike: a ship meets it on one day or the next.
    expectWindowsHoldEveryPathUnderThePrune(std::make_shared<StormEnvironment>(), 1.2, 0.0);
}

TEST(ExactSearch, OnASwellEveryPathThatCanBeatThePruneFuelPassesWithinTheLowerSearchsWindows)
{
    expectWindowsHoldEveryPathUnderThePrune(std::make_shared<SwellEnvironment>(), 1.3, 1e-3);
}

/// The fuel to go by departure time (TimedToGo), filled from a lower
/// search's windows as the planner does: for every path in time under the
/// prune fuel and every node of its way, the fuel burnt so far + λ_k × the
/// time so far, + its value at that node and time, − λ_k × the limit, is at
/// most the path's fuel, for every multiplier. At the departure, with ten
/// states a span or more, it bounds the optimum more tightly than the
/// Lagrangian bound of the table narrowed to the same windows, by
/// `tighterBy` of the optimum at least. A search pruned on it still brackets
/// the optimum.
void expectFuelToGoByTimeBoundsEveryPathUnderThePrune(const EnvironmentPtr& env, double factor, double tighterBy)
{
    const TimedCase tc = timedCase(env, factor);
    const auto& [c, T, truth, whole] = tc;
    ASSERT_LT(truth, kInfinity);
    const RouteGraph& g = c->costs->graph();
    const double prune = 1.03 * truth;
    BucketSearchOptions o;
    o.timeLimit_s = T;
    o.resolution_s = 3600.0;
    o.bound = &whole;
    o.lowerBound = true;
    o.prune_kg = prune;
    const BucketSearchResult lower = bucketSearch(*c->costs, o);
    ASSERT_TRUE(lower.found);
    for (int subdivisions : {1, 10, 30}) {
        SCOPED_TRACE(std::to_string(subdivisions) + " states a span");
        auto narrowed = c->costs->clone();
        TimedToGo toGo;
        toGo.lambdas = timedToGoMultipliers(whole.lambda);
        toGo.limit_s = T;
        toGo.subdivisions = subdivisions;
        narrowed->restrictToWindows(lower.windowFrom_s, lower.windowTo_s, c->boundTimes, 1, nullptr, &toGo);
        ASSERT_FALSE(toGo.empty());
        // The table is the one restrictToWindows fills without it.
        auto plain = c->costs->clone();
        plain->restrictToWindows(lower.windowFrom_s, lower.windowTo_s, c->boundTimes);
        for (int e = 0; e < g.edgeCount(); ++e)
            for (int k = 0; k < narrowed->options(); ++k) {
                EXPECT_EQ(narrowed->tableTime_s(e, k), plain->tableTime_s(e, k));
                EXPECT_EQ(narrowed->tableFuel_kg(e, k), plain->tableFuel_kg(e, k));
            }
        std::vector<double> rest(toGo.lambdas.size());
        int checked = 0;
        forEachPath(*c->costs, T, prune, [&](const std::vector<WayPoint>& way, double fuel) {
            for (const auto& [node, at, burnt] : way) {
                toGo.leastOver(node, at, at, rest.data());
                for (size_t k = 0; k < rest.size(); ++k) {
                    ++checked;
                    EXPECT_LE(burnt + toGo.lambdas[k] * at + rest[k] - toGo.lambdas[k] * T, fuel * (1.0 + 1e-12))
                        << "node " << node << " at " << at << " s, multiplier " << k;
                }
            }
        });
        EXPECT_GT(checked, 1000);
        toGo.leastOver(g.source(), 0.0, 0.0, rest.data());
        double atDeparture = 0.0;
        for (size_t k = 0; k < rest.size(); ++k)
            atDeparture = std::max(atDeparture, rest[k] - toGo.lambdas[k] * T);
        EXPECT_LE(atDeparture, truth * (1.0 + 1e-12));
        // One state a span (an hour here) lets a path drift late for free
        // at every node; the planner uses forty.
        if (subdivisions >= 10) {
            EXPECT_GE(atDeparture, computeLagrangianBound(*narrowed, T).lowerBound_kg + tighterBy * truth);
        }
        // Searches pruned on it, with the table's bound at its multiplier.
        LagrangianBound tight = computeLagrangianBound(*narrowed, T);
        pinMultiplier(tight, *narrowed, whole.lambda);
        BucketSearchOptions p = o;
        p.bound = &tight;
        p.toGo = &toGo;
        p.resolution_s = 60.0;
        const BucketSearchResult low = bucketSearch(*narrowed, p);
        EXPECT_LE(low.found ? std::min(low.fuel_kg, prune) : prune, truth * (1.0 + 1e-12));
        p.lowerBound = false;
        p.resolution_s = 10.0;
        const BucketSearchResult route = bucketSearch(*narrowed, p);
        ASSERT_TRUE(route.found);
        EXPECT_GE(route.fuel_kg, truth * (1.0 - 1e-12));
        EXPECT_LE(route.fuel_kg, truth * 1.001);
    }
}

TEST(ExactSearch, InAStormTheFuelToGoByDepartureTimeBoundsEveryPathUnderThePrune)
{
    // 195.9 t against the narrowed table's 193.9 t (the optimum 196.6 t).
    expectFuelToGoByTimeBoundsEveryPathUnderThePrune(std::make_shared<StormEnvironment>(), 1.2, 0.008);
}

TEST(ExactSearch, OnASwellTheFuelToGoByDepartureTimeBoundsEveryPathUnderThePrune)
{
    // 251.9 t against 246.4 t (the optimum 257.2 t).
    expectFuelToGoByTimeBoundsEveryPathUnderThePrune(std::make_shared<SwellEnvironment>(), 1.3, 0.02);
}

// Over many stages a cut piece of a lower-bound label keeps floors that its
// paths' place in time does not earn, and the loss adds up stage after
// stage. With floors of fifteen slopes and one that follows the paths' own
// front it stays small: at 120 stages and 225 s buckets the bound is 0.26 %
// below a route found at 5 s buckets (0.18 % when each leg was costed at
// its span's two ends rather than bounded over the span); with the slopes
// λ, 2λ and 4λ alone it was 2.05 % below (0.90 % at 60 stages).
TEST(ExactSearch, OnASwellOverManyStagesTheBoundStaysNearARoute)
{
    auto c = smallCase(1000.0, {120, 3, 20.0, 1}, std::make_shared<SwellEnvironment>());
    const double T = 1.15 * computeLagrangianBound(*c->costs, 1e12).leastTime_s;
    const LagrangianBound b = computeLagrangianBound(*c->costs, T);
    BucketSearchOptions o;
    o.timeLimit_s = T;
    o.bound = &b;
    o.resolution_s = 5.0;
    const BucketSearchResult route = bucketSearch(*c->costs, o);
    ASSERT_TRUE(route.found);
    o.resolution_s = 225.0;
    o.lowerBound = true;
    const BucketSearchResult lower = bucketSearch(*c->costs, o);
    ASSERT_TRUE(lower.found);
    EXPECT_LE(lower.fuel_kg, route.fuel_kg);
    EXPECT_GE(lower.fuel_kg, route.fuel_kg * (1.0 - 0.003));
}

TEST(ExactSearch, ALimitBelowTheLeastTimeIsInfeasible)
{
    auto c = smallCase(10.0);
    const LagrangianBound b = computeLagrangianBound(*c->costs, 10.0 * 3600.0);
    EXPECT_FALSE(b.timeFeasible);
    EXPECT_GT(b.leastTime_s, 10.0 * 3600.0);
}
