#include "plan/StrategyRuns.h"

#include "plan/DerivedResults.h"
#include "search/RouteGraph.h"
#include "util/NumberFormat.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace passage::core {
namespace {

/// The solves of one plan: each strategy is an independent exact solve, so
/// variable-rpm (the largest) runs on its own thread beside the others, its
/// table spread over the cores too — on a forecast it is most of the time.
class StrategySolves {
public:
    StrategySolves(const std::vector<Strategy>& order, const std::vector<std::string>& unreachable,
                   const StrategyContext& context, const ProgressCallback& progress)
        : order_(order), unreachable_(unreachable), context_(context), progress_(progress),
          fractions_(order.size(), 0.0), solved_(order.size())
    {
        // A strategy's share of the bar is its share of the edges solved
        // over: a great-circle strategy sails one line of the grid and takes
        // a few seconds where variable-rpm on a forecast takes minutes, but
        // with equal shares it filled half the bar.
        for (Strategy s : order_) {
            const RouteGraph* g = isGreatCircle(s) ? context_.greatCircleGraph : context_.routeGraph;
            weights_.push_back(g ? std::max(1.0, static_cast<double>(g->edgeCount())) : 1.0);
        }
    }

    std::optional<std::vector<StrategyResult>> run()
    {
        const int hardware = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1U, 8U));
        const bool parallel = hardware > 1 && order_.size() > 1 && order_.back() == Strategy::VariableRpm;
        if (parallel) {
            std::thread big([this, hardware] { solveOne(order_.size() - 1, hardware); });
            for (size_t i = 0; i + 1 < order_.size() && !cancelled_.load(); ++i)
                solveOne(i, 1);
            big.join();
        } else {
            for (size_t i = 0; i < order_.size() && !cancelled_.load(); ++i)
                solveOne(i, hardware);
        }
        if (failure_)
            std::rethrow_exception(failure_);
        if (cancelled_.load())
            return std::nullopt;
        return std::move(solved_);
    }

private:
    void solveOne(size_t i, int threads)
    {
        const Strategy strategy = order_[i];
        if (!unreachable_[i].empty()) {
            solved_[i].strategy = strategy;
            solved_[i].infeasibleReason = unreachable_[i];
            return;
        }
        StrategyContext ctx = context_;
        ctx.threads = threads;
        ctx.progress = [this, i](double f, double gap_pct) { return report(i, f, gap_pct); };
        try {
            solved_[i] = solveStrategy(strategy, ctx);
            std::lock_guard<std::mutex> lock(mutex_);
            fractions_[i] = 1.0;
        } catch (const SolveCancelled&) {
            cancelled_.store(true);
        } catch (...) {
            std::lock_guard<std::mutex> lock(mutex_);
            failure_ = std::current_exception();
            cancelled_.store(true);
        }
    }

    /// Strategy i is `fraction` done: tell the caller the mean over all, and
    /// the strategy with its gap as it closes ("variable-rpm, gap 0.42 %").
    bool report(size_t i, double fraction, double gap_pct)
    {
        if (cancelled_.load())
            return false;
        if (!progress_)
            return true;
        std::lock_guard<std::mutex> lock(mutex_);
        fractions_[i] = fraction;
        double total = 0.0, weights = 0.0;
        for (size_t k = 0; k < fractions_.size(); ++k) {
            total += weights_[k] * fractions_[k];
            weights += weights_[k];
        }
        std::string what(strategyName(order_[i]));
        if (std::isfinite(gap_pct))
            what += ", gap " + fixedText(gap_pct, 2) + " %";
        const bool go = progress_(total / weights, what);
        if (!go)
            cancelled_.store(true);
        return go;
    }

    const std::vector<Strategy>& order_;
    const std::vector<std::string>& unreachable_;
    const StrategyContext& context_;
    const ProgressCallback& progress_;
    std::mutex mutex_;
    std::vector<double> fractions_;
    std::vector<double> weights_; // per strategy: the edges of its graph
    std::atomic<bool> cancelled_{false};
    std::vector<StrategyResult> solved_;
    std::exception_ptr failure_;
};

StrategyResult* findSolved(std::vector<StrategyResult>& solved, Strategy strategy)
{
    for (auto& r : solved)
        if (r.strategy == strategy)
            return &r;
    return nullptr;
}

} // namespace

std::vector<Strategy> solveOrder(const std::vector<Strategy>& requested)
{
    std::vector<Strategy> order;
    for (Strategy s : {Strategy::GreatCircleFixedRpm, Strategy::GreatCircleFixedSpeed, Strategy::FixedRpm,
                       Strategy::FixedSpeed, Strategy::VariableRpm})
        if (s == Strategy::GreatCircleFixedRpm || std::find(requested.begin(), requested.end(), s) != requested.end())
            order.push_back(s);
    return order;
}

std::optional<std::vector<StrategyResult>> solveStrategies(const std::vector<Strategy>& order,
                                                           const std::vector<std::string>& unreachable,
                                                           const StrategyContext& context,
                                                           const ProgressCallback& progress)
{
    return StrategySolves(order, unreachable, context, progress).run();
}

void keepVariableRpmNoWorseThanFixedRpm(std::vector<StrategyResult>& solved)
{
    StrategyResult* vr = findSolved(solved, Strategy::VariableRpm);
    const StrategyResult* fr = findSolved(solved, Strategy::FixedRpm);
    if (!vr || !fr || !fr->feasible || (vr->feasible && fr->fuel_t >= vr->fuel_t))
        return;
    const double bound = vr->lowerBoundFuel_t;
    const long long expanded = vr->expandedNodes;
    const double ms = vr->solve_ms;
    *vr = *fr;
    vr->strategy = Strategy::VariableRpm;
    vr->rpm = kNaN;
    vr->expandedNodes = expanded;
    vr->solve_ms = ms;
    if (std::isfinite(bound))
        vr->lowerBoundFuel_t = std::min(bound, vr->fuel_t);
    vr->gap_pct = 100.0 * (vr->fuel_t - vr->lowerBoundFuel_t) / vr->fuel_t;
}

void addRequestedResults(Plan& plan, std::vector<StrategyResult> solved, const std::vector<Strategy>& requested)
{
    const StrategyResult* reference = findSolved(solved, Strategy::GreatCircleFixedRpm);
    if (reference && !reference->feasible)
        reference = nullptr;
    if (reference)
        plan.referenceFuel_t = reference->fuel_t;
    for (Strategy strategy : requested) {
        for (auto& r : solved) {
            if (r.strategy != strategy)
                continue;
            r.relativeFuel_pct = relativeFuel_pct(r, plan);
            plan.results.push_back(r);
        }
    }
    if (!reference)
        plan.notes.push_back("great-circle-fixed-rpm is infeasible, so relative fuel is not reported");
}

} // namespace passage::core
