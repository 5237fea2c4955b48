#include "plan/Planner.h"

#include "environment/PaperEnvironment.h"
#include "search/RouteGraph.h"
#include "strategy/LegModel.h"
#include "strategy/StrategySolver.h"
#include "util/Error.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace passage::core {

const StrategyResult* Plan::find(const std::string& strategy) const
{
    for (const auto& r : results)
        if (r.strategy == strategy)
            return &r;
    return nullptr;
}

EnvironmentPtr makeEnvironment(const Voyage& v)
{
    if (v.environment.source == "calm")
        return std::make_shared<CalmEnvironment>();
    if (v.environment.source == "paper") {
        PaperEnvironment::Settings s;
        s.anglesInRadians = v.environment.bnAngleUnit == AngleUnit::Radians;
        s.currentSpeed_mps = v.environment.currentSpeed_mps;
        s.centreLat_deg = v.environment.gyreCentreLat_deg;
        s.centreLon_deg = v.environment.gyreCentreLon_deg;
        s.semiAxisLon_deg = v.environment.gyreSemiAxisLon_deg;
        s.semiAxisLat_deg = v.environment.gyreSemiAxisLat_deg;
        return std::make_shared<PaperEnvironment>(s);
    }
    throw InputError("environment.source: \"" + v.environment.source + "\" is not supported by this build");
}

Planner::Planner(Voyage voyage) : Planner(voyage, makeEnvironment(voyage)) {}

Planner::Planner(Voyage voyage, EnvironmentPtr environment)
    : voyage_(std::move(voyage)), environment_(std::move(environment))
{
    grid_ = std::make_shared<RouteGrid>(voyage_.departure.position, voyage_.arrival.position, voyage_.grid);
}

Plan Planner::run(const ProgressCallback& progress) const
{
    Plan plan;
    plan.voyage = voyage_;
    plan.greatCircle = grid_->greatCircle();
    plan.environmentDescription = environment_->describe();
    plan.sources = environment_->sources();
    plan.notes = environment_->notes();

    const LegModel legs(voyage_, environment_);
    const RouteGraph full(*grid_, voyage_.environment.samplesPerLeg);
    const RouteGraph centre(*grid_, voyage_.environment.samplesPerLeg, true);

    std::vector<std::string> requested = voyage_.strategies.empty() ? allStrategyNames() : voyage_.strategies;
    // The great circle at fixed rpm is always solved: it is the reference
    // of relative fuel. Each strategy is an independent exact solve, so
    // variable-rpm (the largest) runs on its own thread beside the others.
    std::vector<std::string> order;
    for (const char* name : {"great-circle-fixed-rpm", "great-circle-fixed-speed", "fixed-rpm", "fixed-speed", "variable-rpm"})
        if (name == std::string("great-circle-fixed-rpm") ||
            std::find(requested.begin(), requested.end(), name) != requested.end())
            order.emplace_back(name);

    const int hardware = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1U, 8U));
    const bool parallel = hardware > 1 && order.size() > 1 && order.back() == "variable-rpm";
    std::mutex progressMutex;
    std::vector<double> fractions(order.size(), 0.0);
    std::atomic<bool> cancelled{false};
    std::vector<StrategyResult> solved(order.size());
    std::vector<SolvedPath> paths(order.size());
    std::exception_ptr failure;
    auto solveOne = [&](size_t i, int threads) {
        StrategyContext ctx;
        ctx.voyage = &voyage_;
        ctx.legs = &legs;
        ctx.routeGraph = &full;
        ctx.greatCircleGraph = &centre;
        ctx.threads = threads;
        const std::string& name = order[i];
        ctx.progress = [&, i](double f) {
            if (cancelled.load())
                return false;
            if (!progress)
                return true;
            std::lock_guard<std::mutex> lock(progressMutex);
            fractions[i] = f;
            double total = 0.0;
            for (double x : fractions)
                total += x;
            const bool go = progress(total / static_cast<double>(order.size()), name);
            if (!go)
                cancelled.store(true);
            return go;
        };
        try {
            solved[i] = solveStrategy(name, ctx, nullptr, &paths[i]);
            std::lock_guard<std::mutex> lock(progressMutex);
            fractions[i] = 1.0;
        } catch (const SolveCancelled&) {
            cancelled.store(true);
        } catch (...) {
            std::lock_guard<std::mutex> lock(progressMutex);
            failure = std::current_exception();
            cancelled.store(true);
        }
    };
    if (parallel) {
        std::thread big(solveOne, order.size() - 1, 1);
        for (size_t i = 0; i + 1 < order.size() && !cancelled.load(); ++i)
            solveOne(i, 1);
        big.join();
    } else {
        for (size_t i = 0; i < order.size() && !cancelled.load(); ++i)
            solveOne(i, hardware);
    }
    if (failure)
        std::rethrow_exception(failure);
    if (cancelled.load()) {
        plan.cancelled = true;
        return plan;
    }
    // One rpm for every leg is one of variable-rpm's choices: with a
    // non-zero optimality gap it could still come out worse; never report that.
    auto at = [&](const std::string& name) -> StrategyResult* {
        for (auto& r : solved)
            if (r.strategy == name)
                return &r;
        return nullptr;
    };
    if (StrategyResult* vr = at("variable-rpm"); vr) {
        const StrategyResult* fr = at("fixed-rpm");
        if (fr && fr->feasible && (!vr->feasible || fr->fuel_t < vr->fuel_t)) {
            const double bound = vr->lowerBoundFuel_t;
            const long long expanded = vr->expandedNodes;
            const double ms = vr->solve_ms;
            *vr = *fr;
            vr->strategy = "variable-rpm";
            vr->rpm = kNaN;
            vr->expandedNodes = expanded;
            vr->solve_ms = ms;
            if (std::isfinite(bound))
                vr->lowerBoundFuel_t = std::min(bound, vr->fuel_t);
            vr->gap_pct = 100.0 * (vr->fuel_t - vr->lowerBoundFuel_t) / vr->fuel_t;
        }
    }
    const StrategyResult* reference = nullptr;
    for (const auto& r : solved)
        if (r.strategy == "great-circle-fixed-rpm" && r.feasible)
            reference = &r;
    for (const auto& name : requested) {
        for (auto& r : solved) {
            if (r.strategy != name)
                continue;
            if (reference && r.feasible)
                r.relativeFuel_pct = 100.0 * r.fuel_t / reference->fuel_t;
            plan.results.push_back(r);
        }
    }
    if (!reference)
        plan.notes.push_back("great-circle-fixed-rpm is infeasible, so relative fuel is not reported");
    if (progress)
        progress(1.0, "done");
    return plan;
}

} // namespace passage::core
