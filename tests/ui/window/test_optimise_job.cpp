// The optimisation job prepares the passage on its worker, reuses it when
// only the departure, the time limit or the strategies change, and stops
// while preparing when cancelled.
#include "window/OptimiseJob.h"

#include <QSignalSpy>
#include <gtest/gtest.h>

using namespace passage;
using passage::ui::OptimiseJob;

namespace {

core::Voyage paper(const std::vector<std::string>& settings = {})
{
    nlohmann::json doc = core::voyagePresetJson("paper");
    for (const auto& s : settings)
        core::applySetting(doc, s);
    return core::voyageFromJson(doc, "paper");
}

/// Runs a voyage to the end and returns its outcome.
ui::OptimiseOutcome optimise(OptimiseJob& job, const core::Voyage& v)
{
    EXPECT_TRUE(job.start(v));
    job.waitForFinished();
    return job.lastOutcome();
}

} // namespace

TEST(OptimiseJob, ANewTimeLimitReusesThePassageAndAnswersAsAFreshPlan)
{
    OptimiseJob job;
    const auto first = optimise(job, paper({"grid.stages=20"}));
    ASSERT_TRUE(first.ok()) << first.error.toStdString();

    const core::Voyage longer = paper({"grid.stages=20", "time_limit_h=260", "strategies=[\"variable-rpm\"]"});
    const auto second = optimise(job, longer);
    ASSERT_TRUE(second.ok()) << second.error.toStdString();
    EXPECT_EQ(&second.planner->passage()->routeGraph(), &first.planner->passage()->routeGraph());
    const core::Plan fresh = core::Planner(longer).run();
    ASSERT_EQ(second.plan->results.size(), 1u);
    EXPECT_NEAR(second.plan->results[0].fuel_t, fresh.find("variable-rpm")->fuel_t, 1e-9 * fresh.find("variable-rpm")->fuel_t);
    EXPECT_EQ(second.plan->voyage.timeLimit_h, 260.0);

    const auto wider = optimise(job, paper({"grid.stages=20", "grid.lateral_nodes=12"}));
    ASSERT_TRUE(wider.ok()) << wider.error.toStdString();
    EXPECT_NE(&wider.planner->passage()->routeGraph(), &first.planner->passage()->routeGraph());
}

TEST(OptimiseJob, CancelWhilePreparingReportsCancelledAndTheWorkerStops)
{
    OptimiseJob job;
    QSignalSpy finished(&job, &OptimiseJob::finished);
    QSignalSpy stopped(&job, &OptimiseJob::workerStopped);
    // A large grid: some 900 000 legs to check against the coast.
    ASSERT_TRUE(job.start(paper({"grid.stages=200", "grid.lateral_nodes=60"})));
    job.cancel();
    ASSERT_EQ(finished.size(), 1);
    EXPECT_TRUE(job.lastOutcome().cancelled);
    if (stopped.isEmpty()) {
        ASSERT_TRUE(stopped.wait(10000)) << "the worker did not stop";
    }
    EXPECT_FALSE(job.workerBusy());
    EXPECT_LT(job.lastWorkerCancelLatency_s(), 3.0);
}
