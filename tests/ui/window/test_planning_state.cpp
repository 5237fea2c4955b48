// The window's planning state, without Qt: built from its source and core only.
#include "window/PlanningState.h"

#include "environment/PaperEnvironment.h"
#include "voyage/Voyage.h"

#include <gtest/gtest.h>

#include <cmath>

using passage::core::CalmEnvironment;
using passage::core::Plan;
using passage::core::StrategyResult;
using passage::core::Voyage;
using passage::ui::PlanningState;

namespace {

Voyage paperVoyage()
{
    return passage::core::voyageFromJson(passage::core::voyagePresetJson("paper"), "paper");
}

std::shared_ptr<const StrategyResult> imported(const std::string& name, double fuel_t, double eta_h)
{
    auto r = std::make_shared<StrategyResult>();
    r->importedName = name;
    r->feasible = true;
    r->fuel_t = fuel_t;
    r->eta_h = eta_h;
    return r;
}

std::shared_ptr<const Plan> planWithReference(double referenceFuel_t, double timeLimit_h)
{
    auto plan = std::make_shared<Plan>();
    plan->voyage = paperVoyage();
    plan->voyage.timeLimit_h = timeLimit_h;
    plan->referenceFuel_t = referenceFuel_t;
    StrategyResult gc;
    gc.strategy = passage::core::Strategy::GreatCircleFixedRpm;
    gc.feasible = true;
    gc.fuel_t = referenceFuel_t;
    gc.eta_h = timeLimit_h - 10.0;
    plan->results.push_back(gc);
    return plan;
}

} // namespace

TEST(PlanningState, EnvironmentIsMadeAgainOnlyWhenItsSettingsChange)
{
    PlanningState state;
    Voyage v = paperVoyage();
    EXPECT_EQ(state.environmentChange(v), PlanningState::EnvironmentChange::Settings) << "nothing made yet";

    state.setPreviewEnvironment(v, std::make_shared<CalmEnvironment>());
    EXPECT_EQ(state.environmentChange(v), PlanningState::EnvironmentChange::None);
    v.timeLimit_h += 12.0;   // not an environment setting
    EXPECT_EQ(state.environmentChange(v), PlanningState::EnvironmentChange::None);

    v.departureTime = passage::core::parseUtcTime("2026-06-01T00:00:00Z");
    EXPECT_EQ(state.environmentChange(v), PlanningState::EnvironmentChange::DepartureOnly);

    std::get<passage::core::PaperFieldSettings>(v.environment.field).currentSpeed_mps += 0.1;
    EXPECT_EQ(state.environmentChange(v), PlanningState::EnvironmentChange::Settings);

    state.setPreviewEnvironment(v, std::make_shared<CalmEnvironment>());
    state.clearPreviewEnvironment();
    EXPECT_EQ(state.previewEnvironment(), nullptr);
    EXPECT_EQ(state.environmentChange(v), PlanningState::EnvironmentChange::Settings);
}

TEST(PlanningState, ResultsAreStaleOnlyWithAPlanAndNotAfterARun)
{
    PlanningState state;
    state.setStale(true);
    EXPECT_FALSE(state.stale()) << "no plan to be stale";
    state.setPlan(planWithReference(300.0, 240.0), nullptr);
    state.setStale(true);
    EXPECT_TRUE(state.stale());
    state.setPlan(planWithReference(300.0, 240.0), nullptr);
    EXPECT_FALSE(state.stale()) << "a new run is current";
}

TEST(PlanningState, ShownPlanIsThePlanThenTheImportsWithRelativeFuel)
{
    PlanningState state;
    EXPECT_EQ(state.shownPlan(), nullptr);
    state.setPlan(planWithReference(400.0, 240.0), nullptr);
    state.addImported(imported("imported: a.rtz", 380.0, 230.0));
    state.addImported(imported("imported: b.gpx", 420.0, 250.0));
    state.addImported(imported("imported: a.rtz", 360.0, 230.0));   // the same file again replaces it

    const auto& shown = state.shownPlan();
    ASSERT_NE(shown, nullptr);
    ASSERT_EQ(shown->results.size(), 3u);
    EXPECT_EQ(shown->results[0].name(), "great-circle-fixed-rpm");
    EXPECT_EQ(shown->results[1].name(), "imported: b.gpx");
    EXPECT_DOUBLE_EQ(shown->results[1].relativeFuel_pct, 105.0);
    EXPECT_EQ(shown->results[2].name(), "imported: a.rtz");
    EXPECT_DOUBLE_EQ(shown->results[2].relativeFuel_pct, 90.0);
    EXPECT_EQ(state.imported().size(), 2u);
}

TEST(PlanningState, ImportsWithoutAPlanShowTheImportVoyageAndNoRelativeFuel)
{
    PlanningState state;
    Voyage v = paperVoyage();
    v.timeLimit_h = 300.0;
    state.setImportVoyage(v);
    state.addImported(imported("imported: a.rtz", 380.0, 230.0));
    ASSERT_NE(state.shownPlan(), nullptr);
    EXPECT_DOUBLE_EQ(state.shownPlan()->voyage.timeLimit_h, 300.0);
    EXPECT_TRUE(std::isnan(state.shownPlan()->results.at(0).relativeFuel_pct));
}

TEST(PlanningState, TimeSpanIsTheTimeLimitStretchedToTheLatestEta)
{
    PlanningState state;
    state.setPreviewTimeLimit_h(100.0);
    EXPECT_DOUBLE_EQ(state.timeSpan_h(), 100.0) << "before a run: the previewed voyage's limit";
    state.setPlan(planWithReference(400.0, 240.0), nullptr);
    EXPECT_DOUBLE_EQ(state.timeSpan_h(), 240.0);
    state.addImported(imported("imported: slow.csv", 500.0, 262.5));
    EXPECT_DOUBLE_EQ(state.timeSpan_h(), 262.5);
}

namespace {

StrategyResult row(passage::core::Strategy strategy, bool feasible, double fuel_t)
{
    StrategyResult r;
    r.strategy = strategy;
    r.feasible = feasible;
    r.fuel_t = feasible ? fuel_t : std::nan("");
    r.eta_h = 230.0;
    return r;
}

} // namespace

TEST(PlanningState, RelativeFuelFallsBackToTheBaseRouteAtFixedSpeedThenTheLeastFuel)
{
    using passage::core::Strategy;
    // The great circle at fixed rpm could not be sailed: the planner gave no
    // reference and said so in a note.
    auto plan = std::make_shared<Plan>();
    plan->voyage = paperVoyage();
    plan->results = {row(Strategy::GreatCircleFixedRpm, false, 0.0), row(Strategy::GreatCircleFixedSpeed, true, 500.0),
                     row(Strategy::VariableRpm, true, 450.0), row(Strategy::FixedRpm, true, 475.0)};
    plan->notes = {"great-circle-fixed-rpm is infeasible, so relative fuel is not reported"};
    PlanningState state;
    state.setPlan(plan, nullptr);
    EXPECT_EQ(state.relativeFuelBaseline(), "great-circle-fixed-speed");
    const auto& shown = state.shownPlan()->results;
    EXPECT_TRUE(std::isnan(shown[0].relativeFuel_pct));
    EXPECT_DOUBLE_EQ(shown[1].relativeFuel_pct, 100.0);
    EXPECT_DOUBLE_EQ(shown[2].relativeFuel_pct, 90.0);   // 450 / 500
    EXPECT_DOUBLE_EQ(shown[3].relativeFuel_pct, 95.0);
    EXPECT_EQ(state.shownPlan()->notes.front(),
              "great-circle-fixed-rpm is infeasible, so relative fuel is against great-circle-fixed-speed");

    // Neither baseline: the planned row of least fuel, never an import.
    auto noBaseline = std::make_shared<Plan>(*plan);
    noBaseline->results[1] = row(Strategy::GreatCircleFixedSpeed, false, 0.0);
    state.setPlan(noBaseline, nullptr);
    state.addImported(imported("imported: cheap.rtz", 300.0, 235.0));
    EXPECT_EQ(state.relativeFuelBaseline(), "variable-rpm");
    EXPECT_DOUBLE_EQ(state.shownPlan()->results[3].relativeFuel_pct, 475.0 / 450.0 * 100.0);
    EXPECT_DOUBLE_EQ(state.shownPlan()->results[4].relativeFuel_pct, 300.0 / 450.0 * 100.0);

    // With the reference sailed, it stays the baseline.
    state.setPlan(planWithReference(400.0, 240.0), nullptr);
    EXPECT_EQ(state.relativeFuelBaseline(), "great-circle-fixed-rpm");
}

TEST(PlanningState, ImportsFollowTheVoyageTheyWereEvaluatedWith)
{
    PlanningState state;
    const Voyage v = paperVoyage();
    Voyage longer = v;
    longer.timeLimit_h = 300.0;
    Voyage elsewhere = v;
    elsewhere.arrival.position.lat_deg += 1.0;

    state.setImportVoyage(v);
    state.addImported(imported("imported: a.rtz", 380.0, 230.0), "/routes/a.rtz");
    // A plan of another voyage: the import stays, but is not compared with it.
    state.setPlan(planWithReference(400.0, 300.0), nullptr, longer);
    EXPECT_TRUE(std::isnan(state.shownPlan()->results.at(1).relativeFuel_pct));
    // The same voyage: compared.
    state.setPlan(planWithReference(400.0, 240.0), nullptr, v);
    EXPECT_DOUBLE_EQ(state.shownPlan()->results.at(1).relativeFuel_pct, 95.0);

    EXPECT_TRUE(state.takeImportsNotFor(longer, true).empty()) << "the same ports";
    const auto taken = state.takeImportsNotFor(longer, false);
    ASSERT_EQ(taken.size(), 1u);
    EXPECT_EQ(taken.front().path, "/routes/a.rtz");
    EXPECT_TRUE(PlanningState::sameVoyage(*taken.front().voyage, v));
    EXPECT_TRUE(state.imported().empty());
    EXPECT_EQ(state.shownPlan()->results.size(), 1u);

    state.addImported(imported("imported: b.rtz", 380.0, 230.0));
    EXPECT_EQ(state.takeImportsNotFor(elsewhere, true).size(), 1u) << "other ports";
    state.clearPlan();
    EXPECT_EQ(state.plan(), nullptr);
    EXPECT_EQ(state.shownPlan(), nullptr);
}
