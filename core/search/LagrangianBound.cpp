#include "search/LagrangianBound.h"

#include <algorithm>
#include <cmath>

namespace passage::core {
namespace {

struct Relaxed {
    std::vector<double> toGo;      // min of fuel + λ time to go
    std::vector<int> bestEdge;
    std::vector<int> bestOption;
};

// Backward DP over the stage DAG: edges always lead to a higher node index.
void relax(const ArcCosts& c, double lambda, double fuelWeight, Relaxed& r)
{
    const RouteGraph& g = c.graph();
    const int n = g.nodeCount();
    r.toGo.assign(static_cast<size_t>(n), kInfinity);
    r.bestEdge.assign(static_cast<size_t>(n), -1);
    r.bestOption.assign(static_cast<size_t>(n), -1);
    r.toGo[static_cast<size_t>(g.target())] = 0.0;
    for (int v = n - 1; v >= 0; --v) {
        double best = kInfinity;
        int be = -1, bo = -1;
        for (int e = g.outBegin(v); e < g.outEnd(v); ++e) {
            const double rest = r.toGo[static_cast<size_t>(g.edge(e).to)];
            if (rest == kInfinity)
                continue;
            for (int o = 0; o < c.options(); ++o) {
                const double t = c.tableTime_s(e, o);
                if (t == kInfinity)
                    continue;
                const double w = fuelWeight * c.tableFuel_kg(e, o) + lambda * t + rest;
                if (w < best) {
                    best = w;
                    be = e;
                    bo = o;
                }
            }
        }
        if (be >= 0) {
            r.toGo[static_cast<size_t>(v)] = best;
            r.bestEdge[static_cast<size_t>(v)] = be;
            r.bestOption[static_cast<size_t>(v)] = bo;
        }
    }
}

struct Walk {
    double time_s = 0.0;
    double fuel_kg = 0.0;
    std::vector<PathStep> path;
};

Walk walk(const ArcCosts& c, const Relaxed& r)
{
    Walk w;
    const RouteGraph& g = c.graph();
    int v = g.source();
    while (v != g.target()) {
        const int e = r.bestEdge[static_cast<size_t>(v)];
        const int o = r.bestOption[static_cast<size_t>(v)];
        w.time_s += c.tableTime_s(e, o);
        w.fuel_kg += c.tableFuel_kg(e, o);
        w.path.push_back({e, o});
        v = g.edge(e).to;
    }
    return w;
}

// Per node, the upper envelope over timeLeft in [0, T] of the lines
// c_k − λ_k·timeLeft, walked from timeLeft = 0 (where the largest value
// wins) towards T, switching to the line that overtakes first.
void buildEnvelope(LagrangianBound& b, const std::vector<std::pair<double, std::vector<double>>>& history, int nodes,
                   double T)
{
    b.envelope.clear();
    b.envelopeBegin.assign(static_cast<size_t>(nodes) + 1, 0);
    for (int v = 0; v < nodes; ++v) {
        b.envelopeBegin[static_cast<size_t>(v)] = static_cast<int>(b.envelope.size());
        std::vector<std::pair<double, double>> lines; // (λ, c)
        for (const auto& h : history) {
            const double c = h.second[static_cast<size_t>(v)];
            if (c < kInfinity)
                lines.emplace_back(h.first, c);
        }
        if (lines.empty())
            continue;
        auto value = [](const std::pair<double, double>& l, double x) { return l.second - l.first * x; };
        size_t cur = 0;
        for (size_t k = 1; k < lines.size(); ++k) {
            const double a = value(lines[k], 0.0), c = value(lines[cur], 0.0);
            if (a > c || (a == c && lines[k].first < lines[cur].first))
                cur = k;
        }
        double x = 0.0;
        while (true) {
            b.envelope.push_back({x, lines[cur].second, lines[cur].first});
            double nextX = kInfinity;
            size_t next = cur;
            for (size_t k = 0; k < lines.size(); ++k) {
                if (lines[k].first >= lines[cur].first)
                    continue; // only a smaller λ (flatter line) can overtake later
                const double xi = (lines[cur].second - lines[k].second) / (lines[cur].first - lines[k].first);
                if (xi > x && xi < nextX) {
                    nextX = xi;
                    next = k;
                }
            }
            if (next == cur || nextX > T)
                break;
            x = nextX;
            cur = next;
        }
    }
    b.envelopeBegin[static_cast<size_t>(nodes)] = static_cast<int>(b.envelope.size());
}

} // namespace

RelaxedPath relaxAt(const ArcCosts& c, double lambda)
{
    Relaxed r;
    relax(c, lambda, 1.0, r);
    RelaxedPath out;
    out.lambda = lambda;
    out.reduced_kg = r.toGo[static_cast<size_t>(c.graph().source())];
    if (out.reduced_kg == kInfinity)
        return out;
    Walk w = walk(c, r);
    out.time_s = w.time_s;
    out.fuel_kg = w.fuel_kg;
    out.path = std::move(w.path);
    return out;
}

void pinMultiplier(LagrangianBound& bound, const ArcCosts& costs, double lambda)
{
    Relaxed r;
    relax(costs, lambda, 1.0, r);
    bound.lambda = lambda;
    bound.reducedToGo = std::move(r.toGo);
}

LagrangianBound computeLagrangianBound(const ArcCosts& c, double T, int iterations,
                                       const std::function<bool()>& keepGoing)
{
    LagrangianBound b;
    auto stop = [&] {
        if (keepGoing && !b.cancelled && !keepGoing())
            b.cancelled = true;
        return b.cancelled;
    };
    const RouteGraph& g = c.graph();
    b.envelopeBegin.assign(static_cast<size_t>(g.nodeCount()) + 1, 0);
    Relaxed r;
    relax(c, 1.0, 0.0, r);
    b.leastTimeToGo_s = r.toGo;
    b.leastTime_s = r.toGo[static_cast<size_t>(g.source())];
    if (b.leastTime_s == kInfinity)
        return b;
    b.timeFeasible = b.leastTime_s <= T;

    relax(c, 0.0, 1.0, r);
    b.leastFuelToGo_kg = r.toGo;
    if (!b.timeFeasible) {
        b.reducedToGo = r.toGo;
        return b;
    }
    std::vector<std::pair<double, std::vector<double>>> history;
    auto consider = [&](double lambda, const Relaxed& rel) {
        history.emplace_back(lambda, rel.toGo);
        const Walk w = walk(c, rel);
        const double bound = rel.toGo[static_cast<size_t>(g.source())] - lambda * T;
        if (bound > b.lowerBound_kg || b.lowerBound_kg == kInfinity) {
            b.lowerBound_kg = bound;
            b.lambda = lambda;
            b.reducedToGo = rel.toGo;
        }
        if (w.time_s <= T && w.fuel_kg < b.upperBound_kg) {
            b.upperBound_kg = w.fuel_kg;
            b.upperBoundTime_s = w.time_s;
            b.upperBoundPath = w.path;
        }
        return w.time_s;
    };
    // λ = 0: the least-fuel path; if it meets the limit it is optimal.
    auto keepCuts = [&] { buildEnvelope(b, history, g.nodeCount(), T); };
    if (consider(0.0, r) <= T) {
        b.lowerBound_kg = b.upperBound_kg;
        keepCuts();
        return b;
    }
    // Find λ large enough that the relaxed path meets the limit.
    double lo = 0.0;
    double hi = std::max(1e-9, b.leastFuelToGo_kg[static_cast<size_t>(g.source())] / T);
    for (int i = 0; i < 80 && !stop(); ++i) {
        relax(c, hi, 1.0, r);
        if (consider(hi, r) <= T)
            break;
        lo = hi;
        hi *= 2.0;
    }
    for (int i = 0; i < iterations && (hi - lo) > 1e-6 * hi && !stop(); ++i) {
        const double mid = 0.5 * (lo + hi);
        relax(c, mid, 1.0, r);
        if (consider(mid, r) <= T)
            hi = mid;
        else
            lo = mid;
        if (b.upperBound_kg - b.lowerBound_kg <= 1e-9 * b.upperBound_kg)
            break;
    }
    // Multipliers well above the best one bound labels that are short of time.
    for (double factor : {1.5, 2.0, 3.0, 5.0, 10.0}) {
        if (stop())
            return b;
        relax(c, b.lambda * factor, 1.0, r);
        history.emplace_back(b.lambda * factor, r.toGo);
    }
    keepCuts();
    return b;
}

} // namespace passage::core
