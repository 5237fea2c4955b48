#include "search/ArcCosts.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <thread>

namespace passage::core {
namespace {

/// Runs work(first + i, threads) for i in [0, threads), on threads of their
/// own when there is more than one: each worker takes every threads-th item
/// from its own first.
template <typename Work>
void interleaved(int threads, int first, const Work& work)
{
    if (threads <= 1) {
        work(first, 1);
        return;
    }
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i)
        pool.emplace_back(work, first + i, threads);
    for (auto& t : pool)
        t.join();
}

/// Range minima over the states of one stage's nodes (TimedToGo), for the
/// dynamic programme of the stage before: each leg's arrival window takes
/// the least over a few dozen states, for every option and multiplier, so
/// the minima over 2, 4, 8 and 16 states are kept and a window reads two.
class StateMinima {
public:
    static constexpr int kLevels = 4;

    void build(const TimedToGo& g, int begin, int end)
    {
        g_ = &g;
        begin_ = begin;
        K_ = g.lambdas.size();
        offset_.assign(static_cast<size_t>(std::max(0, end - begin)), 0);
        size_t total = 0;
        for (int v = begin; v < end; ++v) {
            offset_[static_cast<size_t>(v - begin)] = total;
            total += static_cast<size_t>(g.spanCount[static_cast<size_t>(v)]) * K_ * kLevels;
        }
        data_.resize(total);
        for (int v = begin; v < end; ++v) {
            const int count = g.spanCount[static_cast<size_t>(v)];
            for (int L = 1; L <= kLevels; ++L) {
                const int half = 1 << (L - 1);
                for (int j = 0; j + 2 * half <= count; ++j) {
                    const float* x = at(v, L - 1, j);
                    const float* y = at(v, L - 1, j + half);
                    float* out = data_.data() + offset_[static_cast<size_t>(v - begin_)] +
                                  (static_cast<size_t>(L - 1) * static_cast<size_t>(count) + static_cast<size_t>(j)) * K_;
                    for (size_t k = 0; k < K_; ++k)
                        out[k] = std::min(x[k], y[k]);
                }
            }
        }
    }

    /// TimedToGo::leastOver(), for a node of the stage built.
    void leastOver(int w, double from_s, double to_s, double* out) const
    {
        const TimedToGo& g = *g_;
        int lo = 0, hi = -1;
        if (!g.statesOver(w, from_s, to_s, out, lo, hi))
            return;
        for (int j = lo; j <= hi;) {
            const int n = hi - j + 1;
            int L = 0;
            while (L < kLevels && (2 << L) <= n)
                ++L;
            // Two overlapping blocks of 2^L when they cover the rest, or one.
            const int width = 1 << L;
            const float* x = at(w, L, j);
            for (size_t k = 0; k < K_; ++k)
                out[k] = std::min(out[k], static_cast<double>(x[k]));
            if (n <= 2 * width - 1 && n > width) {
                const float* y = at(w, L, hi - width + 1);
                for (size_t k = 0; k < K_; ++k)
                    out[k] = std::min(out[k], static_cast<double>(y[k]));
                break;
            }
            j += width;
        }
        for (size_t k = 0; k < K_; ++k)
            out[k] += g.base[static_cast<size_t>(w) * K_ + k];
    }

private:
    const float* at(int v, int L, int j) const
    {
        const TimedToGo& g = *g_;
        if (L == 0)
            return g.reduced.data() + g.offset[static_cast<size_t>(v)] + static_cast<size_t>(j) * K_;
        const size_t count = static_cast<size_t>(g.spanCount[static_cast<size_t>(v)]);
        return data_.data() + offset_[static_cast<size_t>(v - begin_)] +
               (static_cast<size_t>(L - 1) * count + static_cast<size_t>(j)) * K_;
    }

    const TimedToGo* g_ = nullptr;
    int begin_ = 0;
    size_t K_ = 0;
    std::vector<size_t> offset_;
    std::vector<float> data_;
};

} // namespace

ArcCosts::ArcCosts(const RouteGraph& graph, int options, Evaluator evaluator, bool timeDependent,
                   const std::vector<double>& boundTimes_s, int threads, BatchEvaluator batch,
                   const std::function<bool()>& keepGoing, SpanEvaluator spans)
    : graph_(&graph), options_(options), evaluator_(std::move(evaluator)), batch_(std::move(batch)),
      spans_(std::move(spans)), timeDependent_(timeDependent)
{
    if (timeDependent_ && !spans_)
        throw std::invalid_argument("ArcCosts: a sea that changes in time needs bounds over spans of departure times");
    // Left unset here and filled edge by edge by the workers, which ask to
    // go on as they do: on the largest grids setting the whole table first
    // took longer than a cancel may (a cancelled table is never read).
    const size_t n = static_cast<size_t>(graph.edgeCount()) * static_cast<size_t>(options);
    time_.reset(new double[n]);
    fuel_.reset(new double[n]);
    std::vector<double> times = timeDependent && !boundTimes_s.empty() ? boundTimes_s : std::vector<double>{0.0};
    auto stop = [&](int e, int first, int step) { return stopAt(e, first, step, keepGoing); };
    auto work = [&](int first, int step) {
        if (timeDependent_ && times.size() > 1) {
            // Every departure from the first time to the last, span by span.
            std::vector<LegBounds> scratch(static_cast<size_t>(options_));
            for (int e = first; e < graph.edgeCount() && !stop(e, first, step); e += step) {
                double* bestT = time_.get() + slot(e, 0);
                double* bestF = fuel_.get() + slot(e, 0);
                std::fill(bestT, bestT + options_, kInfinity);
                std::fill(bestF, bestF + options_, kInfinity);
                leastOverSpans(e, times.front(), times.back(), times, bestT, bestF, scratch);
            }
            return;
        }
        if (batch_) {
            std::vector<LegOutcome> out(static_cast<size_t>(options_));
            for (int e = first; e < graph.edgeCount() && !stop(e, first, step); e += step) {
                double* bestT = time_.get() + slot(e, 0);
                double* bestF = fuel_.get() + slot(e, 0);
                std::fill(bestT, bestT + options_, kInfinity);
                std::fill(bestF, bestF + options_, kInfinity);
                for (double t : times) {
                    batch_(graph.geometry(e), t, out.data());
                    for (int o = 0; o < options_; ++o) {
                        if (!out[static_cast<size_t>(o)].feasible)
                            continue;
                        bestT[o] = std::min(bestT[o], out[static_cast<size_t>(o)].time_s);
                        bestF[o] = std::min(bestF[o], out[static_cast<size_t>(o)].fuel_kg);
                    }
                }
            }
            return;
        }
        for (int e = first; e < graph.edgeCount() && !stop(e, first, step); e += step) {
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
    interleaved(std::min(threads, graph.edgeCount() / 64 + 1), 0, work);
}

ArcCosts::ArcCosts(const ArcCosts& other)
    : graph_(other.graph_), options_(other.options_), evaluator_(other.evaluator_), batch_(other.batch_),
      spans_(other.spans_), timeDependent_(other.timeDependent_)
{
    const size_t n = static_cast<size_t>(graph_->edgeCount()) * static_cast<size_t>(options_);
    time_.reset(new double[n]);
    fuel_.reset(new double[n]);
    std::copy(other.time_.get(), other.time_.get() + n, time_.get());
    std::copy(other.fuel_.get(), other.fuel_.get() + n, fuel_.get());
}

std::unique_ptr<ArcCosts> ArcCosts::clone() const
{
    return std::unique_ptr<ArcCosts>(new ArcCosts(*this));
}

bool ArcCosts::stopAt(int edge, int first, int step, const std::function<bool()>& keepGoing)
{
    // Every 32nd edge of a thread asks whether to go on.
    if (((edge - first) / step) % 32 != 31 || !keepGoing)
        return cancelled_.load();
    if (!cancelled_.load() && !keepGoing())
        cancelled_.store(true);
    return cancelled_.load();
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

void ArcCosts::restrictToWindows(const std::vector<double>& earliest_s, const std::vector<double>& latest_s,
                                 const std::vector<double>& boundTimes_s, int threads,
                                 const std::function<bool()>& keepGoing, TimedToGo* toGo)
{
    if (!timeDependent_ || boundTimes_s.empty())
        return;
    if (toGo)
        return restrictWithToGo(earliest_s, latest_s, boundTimes_s, threads, keepGoing, *toGo);
    restrictRange(0, graph_->edgeCount(), earliest_s, latest_s, boundTimes_s, threads, keepGoing);
}

void ArcCosts::restrictEdgesToWindows(int firstEdge, int endEdge, const std::vector<double>& earliest_s,
                                      const std::vector<double>& latest_s, const std::vector<double>& boundTimes_s,
                                      int threads)
{
    if (!timeDependent_ || boundTimes_s.empty())
        return;
    restrictRange(std::max(0, firstEdge), std::min(endEdge, graph_->edgeCount()), earliest_s, latest_s, boundTimes_s,
                  threads, nullptr);
}

void ArcCosts::restrictRange(int firstEdge, int endEdge, const std::vector<double>& earliest_s,
                             const std::vector<double>& latest_s, const std::vector<double>& boundTimes_s, int threads,
                             const std::function<bool()>& keepGoing)
{
    auto work = [&](int first, int step) {
        std::vector<LegBounds> scratch(static_cast<size_t>(options_));
        for (int e = first; e < endEdge && !stopAt(e, first, step, keepGoing); e += step) {
            const int from = graph_->edge(e).from;
            const double lo = earliest_s[static_cast<size_t>(from)];
            const double hi = latest_s[static_cast<size_t>(from)];
            double* bestT = time_.get() + slot(e, 0);
            double* bestF = fuel_.get() + slot(e, 0);
            std::fill(bestT, bestT + options_, kInfinity);
            std::fill(bestF, bestF + options_, kInfinity);
            if (lo <= hi)
                leastOverSpans(e, lo, hi, boundTimes_s, bestT, bestF, scratch);
        }
    };
    interleaved(std::min(threads, (endEdge - firstEdge) / 64 + 1), firstEdge, work);
}

void ArcCosts::restrictWithToGo(const std::vector<double>& earliest_s, const std::vector<double>& latest_s,
                                const std::vector<double>& cuts_s, int threads,
                                const std::function<bool()>& keepGoing, TimedToGo& toGo)
{
    const RouteGraph& g = *graph_;
    const int n = g.nodeCount();
    const size_t K = toGo.lambdas.size();
    // The states: each span of the sea's cuts divided into `subdivisions`.
    const int m = std::max(1, toGo.subdivisions);
    std::vector<double> states;
    for (size_t c = 0; c < cuts_s.size(); ++c) {
        states.push_back(cuts_s[c]);
        if (c + 1 < cuts_s.size())
            for (int i = 1; i < m; ++i)
                states.push_back(cuts_s[c] + (cuts_s[c + 1] - cuts_s[c]) * i / m);
    }
    toGo.setCuts(std::move(states));
    toGo.target = g.target();
    toGo.firstSpan.assign(static_cast<size_t>(n), 0);
    toGo.spanCount.assign(static_cast<size_t>(n), 0);
    toGo.offset.assign(static_cast<size_t>(n), 0);
    // A node's states: from the one holding its earliest time to the last
    // that starts before its latest (one when the window is an instant).
    const std::vector<double>& fine = toGo.cuts_s;
    auto lastBefore = [](const std::vector<double>& cuts, double t, int first) {
        return std::max(first, static_cast<int>(std::lower_bound(cuts.begin(), cuts.end(), t) - cuts.begin()) - 1);
    };
    size_t total = 0;
    for (int v = 0; v < n; ++v) {
        const size_t i = static_cast<size_t>(v);
        const double lo = earliest_s[i], hi = latest_s[i];
        if (v == g.target() || !(lo <= hi) || g.outBegin(v) == g.outEnd(v))
            continue;
        const int first = toGo.spanAt(lo);
        toGo.firstSpan[i] = first;
        toGo.spanCount[i] = lastBefore(fine, hi, first) - first + 1;
        toGo.offset[i] = total;
        total += static_cast<size_t>(toGo.spanCount[i]) * K;
    }
    toGo.reduced.assign(total, std::numeric_limits<float>::infinity());
    toGo.base.assign(static_cast<size_t>(n) * K, 0.0);
    for (int e = 0; e < g.edgeCount(); ++e) {
        if (g.stageOf(g.edge(e).to) <= g.stageOf(g.edge(e).from))
            throw std::logic_error("ArcCosts: a fuel to go by departure span needs every edge to lead to a later stage");
        std::fill(time_.get() + slot(e, 0), time_.get() + slot(e, options_), kInfinity);
        std::fill(fuel_.get() + slot(e, 0), fuel_.get() + slot(e, options_), kInfinity);
    }
    StateMinima next; // the states of the stage after the one being filled
    // One node: the sea's spans of its window, as leastOverSpans() cuts
    // them, each bounded once for every out-edge; each state in a span takes
    // those bounds, arriving within [its start + least time, its end + most
    // time].
    auto node = [&](int v, std::vector<LegBounds>& bounds, std::vector<double>& rest, std::vector<double>& best) {
        const size_t i = static_cast<size_t>(v);
        const double lo = earliest_s[i], hi = latest_s[i];
        const int degree = g.outEnd(v) - g.outBegin(v);
        bounds.resize(static_cast<size_t>(degree * options_));
        const int firstCoarse = std::max(0, static_cast<int>(std::upper_bound(cuts_s.begin(), cuts_s.end(), lo) - cuts_s.begin()) - 1);
        const int lastCoarse = lastBefore(cuts_s, hi, firstCoarse);
        const int first = toGo.firstSpan[i];
        best.resize(static_cast<size_t>(toGo.spanCount[i]) * K);
        int j = first;
        for (int c = firstCoarse; c <= lastCoarse; ++c) {
            const double A = c == firstCoarse ? lo : cuts_s[static_cast<size_t>(c)];
            const double B = c + 1 < static_cast<int>(cuts_s.size()) ? std::min(hi, cuts_s[static_cast<size_t>(c) + 1]) : hi;
            for (int d = 0; d < degree; ++d) {
                const int e = g.outBegin(v) + d;
                LegBounds* row = bounds.data() + static_cast<size_t>(d * options_);
                spans_(g.geometry(e), A, B, row);
                double* bestT = time_.get() + slot(e, 0);
                double* bestF = fuel_.get() + slot(e, 0);
                for (int o = 0; o < options_; ++o)
                    if (row[o].feasible) {
                        bestT[o] = std::min(bestT[o], row[o].leastTime_s);
                        bestF[o] = std::min(bestF[o], row[o].leastFuel_kg);
                    }
            }
            // The states within [A, B].
            for (; j < first + toGo.spanCount[i]; ++j) {
                const double a = j == first ? lo : fine[static_cast<size_t>(j)];
                if (a > B || (a == B && B < hi))
                    break;
                const double b = static_cast<size_t>(j) + 1 < fine.size() ? std::min(hi, fine[static_cast<size_t>(j) + 1]) : hi;
                double* h = best.data() + static_cast<size_t>(j - first) * K;
                std::fill(h, h + K, kInfinity);
                for (int d = 0; d < degree; ++d) {
                    const int w = g.edge(g.outBegin(v) + d).to;
                    const LegBounds* row = bounds.data() + static_cast<size_t>(d * options_);
                    for (int o = 0; o < options_; ++o) {
                        const LegBounds& r = row[o];
                        if (!r.feasible)
                            continue;
                        next.leastOver(w, a + r.leastTime_s, b + r.mostTime_s, rest.data());
                        for (size_t k = 0; k < K; ++k)
                            h[k] = std::min(h[k], r.leastFuel_kg + toGo.lambdas[k] * r.leastTime_s + rest[k]);
                    }
                }
            }
        }
        // Stored over the node's least of each multiplier.
        const size_t count = static_cast<size_t>(toGo.spanCount[i]);
        double* base = toGo.base.data() + i * K;
        for (size_t k = 0; k < K; ++k) {
            double least = kInfinity;
            for (size_t q = 0; q < count; ++q)
                least = std::min(least, best[q * K + k]);
            base[k] = least < kInfinity ? least : 0.0;
        }
        float* stored = toGo.reduced.data() + toGo.offset[i];
        for (size_t q = 0; q < count; ++q)
            for (size_t k = 0; k < K; ++k)
                stored[q * K + k] = TimedToGo::floorFloat(best[q * K + k] - base[k]);
    };
    const int perStage = g.nodesPerStage();
    for (int stage = g.stageOf(n - 1); stage >= 0 && !cancelled_.load(); --stage) {
        const int begin = stage * perStage, end = std::min(n, begin + perStage);
        next.build(toGo, end, std::min(n, end + perStage));
        auto work = [&](int firstNode, int step) {
            std::vector<LegBounds> bounds;
            std::vector<double> rest(K), best(K);
            for (int v = firstNode; v < end && !cancelled_.load(); v += step) {
                if (toGo.spanCount[static_cast<size_t>(v)] == 0)
                    continue;
                node(v, bounds, rest, best);
                if (keepGoing && !keepGoing())
                    cancelled_.store(true);
            }
        };
        interleaved(end - begin < 8 ? 1 : threads, begin, work);
    }
}

void ArcCosts::leastOverSpans(int edge, double from_s, double to_s, const std::vector<double>& cuts, double* bestT,
                              double* bestF, std::vector<LegBounds>& scratch) const
{
    auto take = [&](double a, double b) {
        spans_(graph_->geometry(edge), a, b, scratch.data());
        for (int o = 0; o < options_; ++o) {
            const LegBounds& r = scratch[static_cast<size_t>(o)];
            if (!r.feasible)
                continue;
            bestT[o] = std::min(bestT[o], r.leastTime_s);
            bestF[o] = std::min(bestF[o], r.leastFuel_kg);
        }
    };
    double a = from_s;
    for (auto it = std::upper_bound(cuts.begin(), cuts.end(), from_s); it != cuts.end() && *it < to_s; ++it) {
        take(a, *it);
        a = *it;
    }
    take(a, to_s);
}

void ArcCosts::boundAll(int edge, double from_s, double to_s, double* leastTime_s, double* mostTime_s,
                        double* leastFuel_kg) const
{
    thread_local std::vector<LegBounds> out;
    out.resize(static_cast<size_t>(options_));
    spans_(graph_->geometry(edge), from_s, to_s, out.data());
    for (int o = 0; o < options_; ++o) {
        const LegBounds& r = out[static_cast<size_t>(o)];
        leastTime_s[o] = r.feasible ? r.leastTime_s : kInfinity;
        mostTime_s[o] = r.feasible ? r.mostTime_s : kInfinity;
        leastFuel_kg[o] = r.feasible ? r.leastFuel_kg : kInfinity;
    }
}

void ArcCosts::evaluateAll(int edge, double departure_s, double* time_s, double* fuel_kg) const
{
    if (!timeDependent_) {
        std::copy(timeRow(edge), timeRow(edge) + options_, time_s);
        std::copy(fuelRow(edge), fuelRow(edge) + options_, fuel_kg);
        return;
    }
    if (batch_) {
        thread_local std::vector<LegOutcome> out;
        out.resize(static_cast<size_t>(options_));
        batch_(graph_->geometry(edge), departure_s, out.data());
        for (int o = 0; o < options_; ++o) {
            const LegOutcome& r = out[static_cast<size_t>(o)];
            time_s[o] = r.feasible ? r.time_s : kInfinity;
            fuel_kg[o] = r.feasible ? r.fuel_kg : kInfinity;
        }
        return;
    }
    for (int o = 0; o < options_; ++o)
        if (!evaluate(edge, o, departure_s, time_s[o], fuel_kg[o]))
            time_s[o] = fuel_kg[o] = kInfinity;
}

LegOutcome ArcCosts::outcome(int edge, int option, double departure_s) const
{
    return evaluator_(graph_->geometry(edge), option, timeDependent_ ? departure_s : 0.0);
}

} // namespace passage::core
