#include "search/ArcCosts.h"

#include <algorithm>
#include <thread>

namespace passage::core {

ArcCosts::ArcCosts(const RouteGraph& graph, int options, Evaluator evaluator, bool timeDependent,
                   const std::vector<double>& boundTimes_s, int threads)
    : graph_(&graph), options_(options), evaluator_(std::move(evaluator)), timeDependent_(timeDependent)
{
    const size_t n = static_cast<size_t>(graph.edgeCount()) * static_cast<size_t>(options);
    time_.assign(n, kInfinity);
    fuel_.assign(n, kInfinity);
    std::vector<double> times = timeDependent && !boundTimes_s.empty() ? boundTimes_s : std::vector<double>{0.0};
    auto work = [&](int first, int step) {
        for (int e = first; e < graph.edgeCount(); e += step) {
            for (int o = 0; o < options_; ++o) {
                double bestT = kInfinity, bestF = kInfinity;
                for (double t : times) {
                    const LegOutcome r = evaluator_(graph.geometry(e), o, t);
                    if (!r.feasible)
                        continue;
                    bestT = std::min(bestT, r.time_s);
                    bestF = std::min(bestF, r.fuel_kg);
                }
                time_[slot(e, o)] = bestT;
                fuel_[slot(e, o)] = bestF;
            }
        }
    };
    threads = std::max(1, std::min(threads, graph.edgeCount() / 64 + 1));
    if (threads == 1) {
        work(0, 1);
    } else {
        std::vector<std::thread> pool;
        for (int i = 0; i < threads; ++i)
            pool.emplace_back(work, i, threads);
        for (auto& t : pool)
            t.join();
    }
}

bool ArcCosts::evaluate(int edge, int option, double departure_s, double& time_s, double& fuel_kg) const
{
    if (!timeDependent_) {
        time_s = time_[slot(edge, option)];
        fuel_kg = fuel_[slot(edge, option)];
        return time_s < kInfinity;
    }
    const LegOutcome r = evaluator_(graph_->geometry(edge), option, departure_s);
    time_s = r.time_s;
    fuel_kg = r.fuel_kg;
    return r.feasible;
}

LegOutcome ArcCosts::outcome(int edge, int option, double departure_s) const
{
    return evaluator_(graph_->geometry(edge), option, timeDependent_ ? departure_s : 0.0);
}

} // namespace passage::core
