// A passage prepared once and solved many times gives what fresh plans give:
// a sweep over departures, two time limits, a reused passage; and its
// preparation stops when the progress callback asks.
#include "support/SyntheticForecast.h"

#include "plan/Planner.h"
#include "plan/PreparedPassage.h"
#include "plan/Sweep.h"
#include "util/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace passage::core;

namespace {

/// 10 m wind on 20N..40N, 170W..140W every 1°, every 3 h for 72 h from
/// 2026-06-01T00Z: a breeze from the west with a gale band moving north
/// across 30N, so each departure meets other weather.
std::vector<std::string> movingGaleFiles()
{
    static const std::vector<std::string> files = [] {
        // Each test runs in its own process (gtest_discover_tests), maybe beside
        // another: each writes the files into a folder of its own.
        const std::string dir = passage::test::scratchDirectory(
            std::string("prepared_passage_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        // A gale band 4° wide drifting north at 0.5° an hour through a breeze.
        return passage::test::writeWesterly(dir, passage::test::SyntheticGrid{-170.0, 1.0, 31, 40.0, -1.0, 21}, 72.0,
                                            [](double lat, double t_h) {
                                                return std::fabs(lat - (22.0 + 0.5 * t_h)) < 2.0 ? 17.0 : 3.0 + 0.02 * t_h;
                                            });
    }();
    return files;
}

/// 30N 160W to 30N 150W (about 520 nm, 28 h), open sea.
Voyage galeVoyage(const std::string& departure = "2026-06-01T00:00:00Z")
{
    const nlohmann::json j = {
        {"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
        {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
        {"time_limit_h", 36.0},
        {"strategies", {"variable-rpm", "fixed-rpm"}},
        {"rpm", {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}}},  // within the paper ship's fitted range
        {"grid", {{"stages", 10}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}}},
        {"speed_loss", {{"cform_k", 22.0}}},
        {"limits", {{"max_beaufort", 8}}},  // closes nothing, but is reported within the time limit
        {"environment",
         {{"source", "files"}, {"files", movingGaleFiles()}, {"bn_from", "wind"}, {"beaufort_scale", "continuous"}}},
        {"departure_time", departure}};
    return voyageFromJson(j, "gale voyage");
}

void expectSamePlans(const Plan& a, const Plan& b)
{
    ASSERT_EQ(a.results.size(), b.results.size());
    for (size_t i = 0; i < a.results.size(); ++i) {
        SCOPED_TRACE(a.results[i].name());
        EXPECT_EQ(a.results[i].strategy, b.results[i].strategy);
        ASSERT_EQ(a.results[i].feasible, b.results[i].feasible);
        if (!a.results[i].feasible)
            continue;
        EXPECT_NEAR(a.results[i].fuel_t, b.results[i].fuel_t, 1e-9 * b.results[i].fuel_t);
        EXPECT_NEAR(a.results[i].eta_h, b.results[i].eta_h, 1e-9 * b.results[i].eta_h);
        EXPECT_EQ(a.results[i].legs.size(), b.results[i].legs.size());
    }
    EXPECT_EQ(a.notes, b.notes);
    EXPECT_EQ(a.limits.size(), b.limits.size());
    EXPECT_EQ(a.voyage.departureTimeText(), b.voyage.departureTimeText());
    EXPECT_EQ(a.voyage.timeLimit_h, b.voyage.timeLimit_h);
}

} // namespace

TEST(PreparedPassage, SweepOfNineDeparturesEqualsNineSeparatePlans)
{
    const UtcSeconds from = requireIsoUtc("2026-06-01T00:00:00Z", "test");
    const std::vector<UtcSeconds> departures = sweepDepartureTimes(from, 3.0, sweepDepartureCount(from, from + 24 * 3600, 3.0));
    ASSERT_EQ(departures.size(), 9u);
    const Sweep sweep = sweepDepartures(galeVoyage(), departures);
    ASSERT_EQ(sweep.rows.size(), 9u);
    std::vector<double> fuels;
    for (size_t i = 0; i < departures.size(); ++i) {
        SCOPED_TRACE(formatIsoUtc(departures[i]));
        const Plan separate = Planner(galeVoyage(formatIsoUtc(departures[i]))).run();
        EXPECT_EQ(sweep.rows[i].departure_utc, departures[i]);
        expectSamePlans(sweep.rows[i].plan, separate);
        ASSERT_TRUE(separate.find("variable-rpm") && separate.find("variable-rpm")->feasible);
        fuels.push_back(separate.find("variable-rpm")->fuel_t);
    }
    // The departures met different weather: a sweep that solved one of them
    // nine times would not pass.
    EXPECT_GT(*std::max_element(fuels.begin(), fuels.end()), *std::min_element(fuels.begin(), fuels.end()) * 1.001);
}

TEST(PreparedPassage, SolvedWithTwoTimeLimitsEqualsTwoFreshPlans)
{
    const PreparedPassagePtr passage = PreparedPassage::prepare(galeVoyage());
    ASSERT_TRUE(passage);
    for (const double limit_h : {30.0, 48.0}) {
        SCOPED_TRACE(limit_h);
        Voyage v = galeVoyage();
        v.timeLimit_h = limit_h;
        const Plan fresh = Planner(v).run();
        const Plan reused = passage->solve(v.strategies, limit_h);
        expectSamePlans(reused, fresh);
    }
    // The limits were checked within each time limit (the notes say so),
    // and the two plans differ: the time limit reached the solve.
    const Plan shortLimit = passage->solve({Strategy::VariableRpm}, 25.0);  // faster than 65 rpm sails
    const Plan longLimit = passage->solve({Strategy::VariableRpm}, 48.0);
    ASSERT_TRUE(shortLimit.results.front().feasible && longLimit.results.front().feasible);
    EXPECT_GT(shortLimit.results.front().fuel_t, longLimit.results.front().fuel_t);
    EXPECT_NE(shortLimit.notes, longLimit.notes);
}

TEST(PreparedPassage, ATimeLimitPastTheForecastIsRefusedWhenSolving)
{
    const PreparedPassagePtr passage = PreparedPassage::prepare(galeVoyage());
    ASSERT_TRUE(passage);
    try {
        passage->solve({Strategy::VariableRpm}, 96.0);
        FAIL() << "a 96 h time limit over 72 h of data was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("do not cover the voyage's time"), std::string::npos) << e.what();
    }
    EXPECT_THROW(passage->withDepartureTime(requireIsoUtc("2026-06-03T00:00:00Z", "test")), InputError);
}

TEST(PreparedPassage, ANewDepartureOrTimeLimitReusesTheGraphsAndANewGridDoesNot)
{
    const PreparedPassagePtr first = PreparedPassage::prepare(galeVoyage());
    ASSERT_TRUE(first);
    Voyage later = galeVoyage("2026-06-01T06:00:00Z");
    later.timeLimit_h = 40.0;
    later.strategies = {Strategy::FixedSpeed};
    const PreparedPassagePtr reused = PreparedPassage::reuseOrPrepare(later, first);
    ASSERT_TRUE(reused);
    EXPECT_EQ(&reused->routeGraph(), &first->routeGraph());
    EXPECT_EQ(reused->grid(), first->grid());
    EXPECT_EQ(reused->voyage().departureTimeText(), "2026-06-01T06:00:00Z");
    expectSamePlans(reused->solve(later.strategies, later.timeLimit_h), Planner(later).run());

    Voyage wider = galeVoyage();
    wider.grid.lateralNodes = 3;
    const PreparedPassagePtr rebuilt = PreparedPassage::reuseOrPrepare(wider, first);
    ASSERT_TRUE(rebuilt);
    EXPECT_NE(&rebuilt->routeGraph(), &first->routeGraph());
    EXPECT_EQ(rebuilt->grid()->lateralNodes(), 3);
}

TEST(PreparedPassage, CancelWhilePreparingStopsAndReportsCancelled)
{
    // The paper grid has 861 nodes and some 30 000 legs to check against
    // the coast: the callback is asked every 256 legs.
    const Voyage paper = voyageFromJson(voyagePresetJson("paper"), "paper");
    int calls = 0;
    int callsAfterStop = 0;
    bool stopped = false;
    const PreparedPassagePtr cancelled = PreparedPassage::prepare(paper, [&](double, const std::string& what) {
        if (stopped)
            ++callsAfterStop;
        ++calls;
        stopped = stopped || (what == "building the grid" && calls >= 3);
        return !stopped;
    });
    EXPECT_FALSE(cancelled);
    EXPECT_TRUE(stopped);
    EXPECT_EQ(callsAfterStop, 0);

    int reading = 0;
    EXPECT_FALSE(PreparedPassage::prepare(paper, [&](double, const std::string& what) {
        reading += what == "reading the environment" ? 1 : 0;
        return false;
    }));
    EXPECT_EQ(reading, 1);

    // Left alone, the same preparation completes and solves.
    const PreparedPassagePtr done = PreparedPassage::prepare(paper, [](double, const std::string&) { return true; });
    ASSERT_TRUE(done);
    EXPECT_FALSE(done->solve({Strategy::GreatCircleFixedRpm}, paper.timeLimit_h).cancelled);
}
