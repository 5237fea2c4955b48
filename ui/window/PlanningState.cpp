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

void PlanningState::setPlan(std::shared_ptr<const core::Plan> plan, std::shared_ptr<const core::Planner> planner,
                            std::optional<core::Voyage> voyage)
{
    plan_ = std::move(plan);
    planner_ = std::move(planner);
    planVoyage_ = std::move(voyage);
    stale_ = false;
    composeShownPlan();
}

void PlanningState::clearPlan()
{
    plan_.reset();
    planner_.reset();
    planVoyage_.reset();
    stale_ = false;
    composeShownPlan();
}

void PlanningState::addImported(std::shared_ptr<const core::StrategyResult> result, std::string path)
{
    std::erase_if(importedRoutes_, [&](const ImportedRoute& r) { return r.result->name() == result->name(); });
    importedRoutes_.push_back({std::move(result), importVoyage_, std::move(path)});
    composeShownPlan();
}

bool PlanningState::sameVoyage(const core::Voyage& a, const core::Voyage& b)
{
    return a.baseDirectory == b.baseDirectory && core::voyageToJson(a) == core::voyageToJson(b);
}

bool PlanningState::sameEnds(const core::Voyage& a, const core::Voyage& b)
{
    const auto same = [](const core::LatLon& p, const core::LatLon& q) {
        return p.lat_deg == q.lat_deg && p.lon_deg == q.lon_deg;
    };
    return same(a.departure.position, b.departure.position) && same(a.arrival.position, b.arrival.position);
}

std::vector<PlanningState::ImportedRoute> PlanningState::takeImportsNotFor(const core::Voyage& voyage, bool endsOnly)
{
    std::vector<ImportedRoute> taken;
    std::erase_if(importedRoutes_, [&](ImportedRoute& r) {
        if (!r.voyage || (endsOnly ? sameEnds(*r.voyage, voyage) : sameVoyage(*r.voyage, voyage)))
            return false;
        taken.push_back(std::move(r));
        return true;
    });
    if (!taken.empty())
        composeShownPlan();
    return taken;
}

const core::StrategyResult* PlanningState::relativeFuelBaselineOf(const core::Plan& plan)
{
    const auto planned = [](const core::StrategyResult& r) { return r.feasible && r.importedName.empty(); };
    const auto find = [&](core::Strategy s) -> const core::StrategyResult* {
        for (const core::StrategyResult& r : plan.results)
            if (planned(r) && r.strategy == s)
                return &r;
        return nullptr;
    };
    if (const core::StrategyResult* gc = find(core::Strategy::GreatCircleFixedRpm))
        return gc;
    if (const core::StrategyResult* base = find(core::Strategy::GreatCircleFixedSpeed))
        return base;
    const core::StrategyResult* best = nullptr;
    for (const core::StrategyResult& r : plan.results)
        if (planned(r) && (!best || r.fuel_t < best->fuel_t))
            best = &r;
    return best;
}

void PlanningState::composeShownPlan()
{
    imported_.clear();
    for (const ImportedRoute& r : importedRoutes_)
        imported_.push_back(r.result);
    baseline_.clear();
    if (!plan_ && imported_.empty()) {
        shownPlan_.reset();
        return;
    }
    auto shown = std::make_shared<core::Plan>(plan_ ? *plan_ : core::Plan{});
    if (!plan_ && importVoyage_)
        shown->voyage = *importVoyage_;
    for (const ImportedRoute& r : importedRoutes_)
        shown->results.push_back(*r.result);
    // The planner reports relative fuel against the great circle at fixed
    // rpm only; when that could not be sailed the rows are measured
    // against the next baseline instead of showing nothing.
    if (plan_ && std::isfinite(shown->referenceFuel_t) && shown->referenceFuel_t > 0.0) {
        baseline_ = std::string(core::strategyName(core::Strategy::GreatCircleFixedRpm));
    } else if (const core::StrategyResult* baseline = plan_ ? relativeFuelBaselineOf(*shown) : nullptr) {
        baseline_ = baseline->name();
        shown->referenceFuel_t = baseline->fuel_t;
        for (std::string& note : shown->notes)
            if (note.find("relative fuel is not reported") != std::string::npos)
                note = "great-circle-fixed-rpm is infeasible, so relative fuel is against " + baseline_;
    }
    const std::size_t planned = plan_ ? plan_->results.size() : 0;
    for (std::size_t i = 0; i < shown->results.size(); ++i) {
        core::StrategyResult& row = shown->results[i];
        const ImportedRoute* import = i >= planned ? &importedRoutes_[i - planned] : nullptr;
        const bool comparable = !import || !planVoyage_ || !import->voyage || sameVoyage(*import->voyage, *planVoyage_);
        row.relativeFuel_pct = comparable ? core::relativeFuel_pct(row, *shown) : core::kNaN;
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
