// The time-bucket search against the exact label searches on whole plans,
// the fuel–ETA curve against separate solves, and progress as it closes.
#include "plan/Planner.h"
#include "support/SyntheticForecast.h"

#include <gtest/gtest.h>

#include <map>
#include <mutex>

using namespace passage::core;

namespace {

Voyage preset(const std::string& name, const std::vector<std::string>& settings = {})
{
    nlohmann::json doc = voyagePresetJson(name);
    for (const auto& s : settings)
        applySetting(doc, s);
    return voyageFromJson(doc, "test");
}

std::map<std::string, StrategyResult> byName(const Plan& p)
{
    std::map<std::string, StrategyResult> m;
    for (const auto& r : p.results)
        m[r.name()] = r;
    return m;
}

// Two answers of the same problem, each proven within `gap` of the optimum:
// each burns no less than the other's lower bound, and so they differ by at
// most the gap.
void expectAgreeWithin(const StrategyResult& a, const StrategyResult& b, double gap_pct, const std::string& what)
{
    ASSERT_TRUE(a.feasible) << what;
    ASSERT_TRUE(b.feasible) << what;
    EXPECT_GE(a.fuel_t, b.lowerBoundFuel_t * (1.0 - 1e-9)) << what;
    EXPECT_GE(b.fuel_t, a.lowerBoundFuel_t * (1.0 - 1e-9)) << what;
    EXPECT_NEAR(a.fuel_t, b.fuel_t, b.fuel_t * gap_pct / 100.0) << what;
}

} // namespace

// On the paper cases the exact searches and the bucket search agree within
// the tolerance, for all five strategies, and the bucket search's own gap
// is within it.
TEST(BucketPlans, PaperCaseAgreesWithTheExactSearches)
{
    for (const char* name : {"paper", "paper-smooth"}) {
        const auto buckets = byName(Planner(preset(name, {"search=buckets", "optimality_gap_pct=0.1"})).run());
        const auto astar = byName(Planner(preset(name, {"search=astar", "optimality_gap_pct=0"})).run());
        ASSERT_EQ(buckets.size(), 5U);
        for (const auto& [strategy, r] : buckets) {
            const std::string what = std::string(name) + " " + strategy;
            EXPECT_LE(r.gap_pct, 0.1 + 1e-9) << what;
            EXPECT_LE(r.lowerBoundFuel_t, r.fuel_t) << what;
            // The exact answers are the optimum: the bound may not pass them.
            EXPECT_LE(r.lowerBoundFuel_t, astar.at(strategy).fuel_t * (1.0 + 1e-9)) << what;
            EXPECT_NEAR(r.fuel_t, astar.at(strategy).fuel_t, astar.at(strategy).fuel_t * 0.001) << what;
        }
    }
    // Dijkstra on the paper case (on paper-smooth its unguided search runs
    // into the label limit: the reason for the bucket search).
    const auto astar = byName(Planner(preset("paper", {"search=astar", "optimality_gap_pct=0"})).run());
    const auto dijkstra = byName(Planner(preset("paper", {"search=dijkstra", "optimality_gap_pct=0"})).run());
    for (const auto& [strategy, r] : astar)
        EXPECT_NEAR(r.fuel_t, dijkstra.at(strategy).fuel_t, 1e-6) << strategy;
}

// The paper's five results (model.md §10, README) come out of the default
// solver as they do from the exact one.
TEST(BucketPlans, PaperCaseKeepsItsPrintedResults)
{
    const auto r = byName(Planner(preset("paper")).run());
    EXPECT_NEAR(r.at("fixed-speed").fuel_t, 1010.9, 0.05);
    EXPECT_NEAR(r.at("fixed-rpm").fuel_t, 1014.8, 0.05);
    EXPECT_NEAR(r.at("variable-rpm").fuel_t, 1002.9, 0.05);
    EXPECT_NEAR(r.at("great-circle-fixed-speed").fuel_t, 1165.3, 0.05);
    EXPECT_NEAR(r.at("great-circle-fixed-rpm").fuel_t, 1171.9, 0.05);
}

// A finer grid than the default is still proven within the gap, by the
// bucket search rather than the label limit (which once stopped 160 stages).
TEST(BucketPlans, FinerGridsAreProvenWithinTheGap)
{
    const Plan p = Planner(preset("paper", {"grid.stages=160"})).run();
    for (const auto& r : p.results) {
        EXPECT_TRUE(r.feasible) << r.name();
        EXPECT_LE(r.gap_pct, 0.1 + 1e-9) << r.name();
        for (const auto& note : r.notes)
            EXPECT_EQ(note.find("label limit"), std::string::npos) << r.name() << ": " << note;
    }
}

// The curve: a point per time limit, non-increasing in the limit, each
// proven within the gap, and agreeing with a separate solve at that limit.
TEST(BucketPlans, EtaCurveIsNonIncreasingAndMatchesSeparateSolves)
{
    const Plan curved = Planner(preset("paper", {"eta_curve.from_h=210", "eta_curve.to_h=270", "eta_curve.step_h=5"})).run();
    const auto byStrategy = byName(curved);
    for (const auto& [name, r] : byStrategy) {
        ASSERT_EQ(r.etaCurve.size(), 13U) << name;
        for (size_t i = 0; i < r.etaCurve.size(); ++i) {
            const EtaPoint& p = r.etaCurve[i];
            EXPECT_NEAR(p.timeLimit_h, 210.0 + 5.0 * static_cast<double>(i), 1e-9) << name;
            EXPECT_LE(p.eta_h, p.timeLimit_h + 1e-9) << name;
            EXPECT_LE(p.lowerBound_t, p.fuel_t) << name;
            // Each point is proven within the default gap of 0.1 %.
            EXPECT_GE(p.lowerBound_t, p.fuel_t * (1.0 - 0.001) - 1e-9) << name << " at " << p.timeLimit_h << " h";
            if (i > 0)
                EXPECT_LE(p.fuel_t, r.etaCurve[i - 1].fuel_t + 1e-9) << name << " at " << p.timeLimit_h << " h";
        }
        // At the voyage's own limit the curve holds the answer itself.
        EXPECT_NEAR(r.etaCurve[6].timeLimit_h, 240.0, 1e-9);
        EXPECT_LE(r.etaCurve[6].fuel_t, r.fuel_t + 1e-9) << name;
    }
    for (double limit : {220.0, 255.0}) {
        const auto separate = byName(Planner(preset("paper", {"time_limit_h=" + std::to_string(limit)})).run());
        const size_t i = static_cast<size_t>((limit - 210.0) / 5.0);
        for (const auto& [name, r] : byStrategy) {
            const EtaPoint& p = r.etaCurve[i];
            const StrategyResult& s = separate.at(name);
            const std::string what = name + " at " + std::to_string(limit) + " h";
            ASSERT_TRUE(s.feasible) << what;
            // Each is a real route the other's bound may not undercut.
            EXPECT_GE(p.fuel_t, s.lowerBoundFuel_t * (1.0 - 1e-9)) << what;
            EXPECT_GE(s.fuel_t, p.lowerBound_t * (1.0 - 1e-9)) << what;
            EXPECT_NEAR(p.fuel_t, s.fuel_t, s.fuel_t * 0.005) << what;
        }
    }
}

// Progress says each strategy's gap as it closes ("variable-rpm, gap 0.42 %",
// the text the window's progress bar shows): never rising, and never below
// the gap the result ends with.
TEST(BucketPlans, ProgressReportsTheGapAsItCloses)
{
    std::map<std::string, std::vector<double>> gaps;
    std::mutex mutex;
    const Plan p = Planner(preset("paper-smooth", {"grid.stages=80"})).run([&](double, const std::string& what) {
        const auto at = what.find(", gap ");
        if (at != std::string::npos) {
            std::lock_guard<std::mutex> lock(mutex);
            gaps[what.substr(0, at)].push_back(std::stod(what.substr(at + 6)));
        }
        return true;
    });
    ASSERT_TRUE(gaps.count("variable-rpm")) << "no gap reported for variable-rpm";
    for (const auto& [name, seen] : gaps) {
        const StrategyResult* r = p.find(name);
        ASSERT_NE(r, nullptr) << name;
        for (size_t i = 1; i < seen.size(); ++i)
            EXPECT_LE(seen[i], seen[i - 1] + 0.005) << name; // printed to 0.01 %
        EXPECT_GE(seen.front() + 0.005, r->gap_pct) << name;
    }
}

// On a sea that changes in time the bar never goes back, and it moves
// through the bucket rounds rather than jumping: a gale band moving north
// across the track (the forecast tests' moving gale) keeps the rounds going. The
// great circle at fixed rpm sails one line of the grid, so it takes its
// share of the edges, not half the bar.
TEST(BucketPlans, ProgressOnASeaThatChangesInTimeNeverGoesBack)
{
    const std::string dir = passage::test::scratchDirectory("bucket_plans_progress");
    const std::vector<std::string> files = passage::test::writeMovingGale(dir);
    nlohmann::json doc = {{"departure", {{"lat", 30.0}, {"lon", -160.0}}},
                          {"arrival", {{"lat", 30.0}, {"lon", -150.0}}},
                          {"time_limit_h", 26.0},
                          {"strategies", {"variable-rpm"}},
                          {"rpm", {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}}},
                          {"grid", {{"stages", 10}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}}},
                          {"refinement", {{"max_rounds", 0}}},
                          {"environment", {{"source", "files"}, {"files", files}, {"bn_from", "wind"}}},
                          {"departure_time", "2026-06-01T06:00:00Z"}};
    const Planner planner(voyageFromJson(doc, "test"));
    ASSERT_TRUE(planner.environment()->timeDependent());
    std::vector<std::pair<double, std::string>> seen;
    std::mutex mutex;
    const Plan p = planner.run([&](double fraction, const std::string& what) {
        std::lock_guard<std::mutex> lock(mutex);
        seen.emplace_back(fraction, what);
        return true;
    });
    const StrategyResult* r = p.find("variable-rpm");
    ASSERT_NE(r, nullptr);
    ASSERT_TRUE(r->feasible) << r->infeasibleReason;
    int rounds = 0;
    double greatCircleDone = 0.0;
    for (size_t i = 0; i < seen.size(); ++i) {
        if (i > 0)
            EXPECT_GE(seen[i].first, seen[i - 1].first) << seen[i].second << " after " << seen[i - 1].second;
        if (seen[i].second.rfind("variable-rpm, gap ", 0) == 0)
            ++rounds;
        if (seen[i].second.rfind("great-circle-fixed-rpm", 0) == 0)
            greatCircleDone = std::max(greatCircleDone, seen[i].first);
    }
    EXPECT_GE(rounds, 2) << "the gale should take more than one bucket round";
    // Its share is its edges' share of the two graphs' (10 of 120); the
    // variable-rpm solve beside it is still on its table then, under 0.15 ×
    // its own share. Equal shares gave the great circle's reports 0.3 of the bar.
    const double gcEdges = planner.passage()->greatCircleGraph().edgeCount();
    const double gridEdges = planner.passage()->routeGraph().edgeCount();
    EXPECT_LT(greatCircleDone, gcEdges / (gcEdges + gridEdges) + 0.15 * gridEdges / (gcEdges + gridEdges))
        << gcEdges << " and " << gridEdges << " edges";
    // Before the end no report says the plan is done.
    ASSERT_GE(seen.size(), 2u);
    EXPECT_LT(seen[seen.size() - 2].first, 1.0);
}
