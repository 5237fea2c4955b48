#include "window/PlanningState.h"

#include "plan/DerivedResults.h"

#include <algorithm>
#include <cmath>

namespace passage::ui {

std::string PlanningState::environmentKey(const core::Voyage& v, bool withDeparture)
{
    return core::voyageToJson(v).value("environment", nlohmann::json()).dump() + "|" + v.baseDirectory +
           (withDeparture ? "|" + v.departureTimeText() : std::string());
}

PlanningState::EnvironmentChange PlanningState::environmentChange(const core::Voyage& v) const
{
    if (previewEnvironment_ && environmentKey(v, true) == previewEnvironmentKey_)
        return EnvironmentChange::None;
    if (previewEnvironment_ && environmentKey(v, false) == previewFilesKey_)
        return EnvironmentChange::DepartureOnly;
    return EnvironmentChange::Settings;
}

void PlanningState::setPreviewEnvironment(const core::Voyage& v, core::EnvironmentPtr environment)
{
    previewEnvironment_ = std::move(environment);
    previewEnvironmentKey_ = environmentKey(v, true);
    previewFilesKey_ = environmentKey(v, false);
}

void PlanningState::clearPreviewEnvironment()
{
    previewEnvironment_.reset();
    previewEnvironmentKey_.clear();
    previewFilesKey_.clear();
}

void PlanningState::setPlan(std::shared_ptr<const core::Plan> plan, std::shared_ptr<const core::Planner> planner)
{
    plan_ = std::move(plan);
    planner_ = std::move(planner);
    stale_ = false;
    composeShownPlan();
}

void PlanningState::addImported(std::shared_ptr<const core::StrategyResult> result)
{
    std::erase_if(imported_, [&](const auto& r) { return r->name() == result->name(); });
    imported_.push_back(std::move(result));
    composeShownPlan();
}

void PlanningState::composeShownPlan()
{
    if (!plan_ && imported_.empty()) {
        shownPlan_.reset();
        return;
    }
    auto shown = std::make_shared<core::Plan>(plan_ ? *plan_ : core::Plan{});
    if (!plan_ && importVoyage_)
        shown->voyage = *importVoyage_;
    for (const auto& r : imported_) {
        core::StrategyResult row = *r;
        row.relativeFuel_pct = core::relativeFuel_pct(row, *shown);
        shown->results.push_back(std::move(row));
    }
    shownPlan_ = std::move(shown);
}

double PlanningState::timeSpan_h() const
{
    double span_h = plan_ ? plan_->voyage.timeLimit_h : previewTimeLimit_h_;
    if (shownPlan_)
        for (const core::StrategyResult& r : shownPlan_->results)
            if (r.feasible && std::isfinite(r.eta_h))
                span_h = std::max(span_h, r.eta_h);
    return span_h;
}

} // namespace passage::ui
