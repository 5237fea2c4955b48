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
