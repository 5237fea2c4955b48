#include "search/LabelSearch.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace passage::core {
namespace {

struct Label {
    double time_s;
    double fuel_kg;
    int node;
    int parent;
    int edge;
    int option;
    bool alive;
};

struct QueueItem {
    double key;
    int label;
    bool operator>(const QueueItem& o) const { return key > o.key; }
};

// The Pareto staircase of one node: time keys ascending, fuels descending.
struct FrontEntry {
    double timeKey_s;
    double fuel_kg;
    int label;
};
struct Front {
    std::vector<FrontEntry> entries;
};

// With a sea that changes in time every arrival time is a state of its own,
// and a node's front grew to thousands of labels that differ by seconds (the
// 10-day forecast benchmark hit the label limit). The state is then (node,
// arrival time to this resolution): a label dominates another at the same
// node when it burns no more and arrives in the same 0.1 h or an earlier
// one. The time limit is still checked on the labels' own times. This is an
// approximation where the limit binds: a dropped label up to 0.1 h earlier
// may have been the one that met it (0.034 % more fuel in the test against
// the static search; 0.01 h would be 0.003 % but exhausts the benchmark).
constexpr double kTimeResolution_s = 360.0;

} // namespace

LabelSearchResult labelSearch(const ArcCosts& c, const LabelSearchOptions& opt)
{
    LabelSearchResult res;
    const RouteGraph& g = c.graph();
    const double T = opt.timeLimit_s;
    const LagrangianBound* bound = opt.pruneWithBound ? opt.bound : nullptr;
    const double tolerance = std::max(1e-9, opt.relativeTolerance);

    // A*'s admissible rate: the least fuel per metre of any edge and option.
    double leastRate = kInfinity;
    if (opt.kind == SearchKind::AStar) {
        for (int e = 0; e < g.edgeCount(); ++e)
            for (int o = 0; o < c.options(); ++o)
                if (c.tableTime_s(e, o) < kInfinity)
                    leastRate = std::min(leastRate, c.tableFuel_kg(e, o) / g.geometry(e).distance_m);
        if (leastRate == kInfinity)
            leastRate = 0.0;
    }

    std::vector<Label> labels;
    labels.reserve(1 << 14);
    std::vector<Front> fronts(static_cast<size_t>(g.nodeCount()));
    std::priority_queue<QueueItem, std::vector<QueueItem>, std::greater<>> queue;
    double incumbent = opt.incumbent_kg;

    auto timeToGo = [&](int v) { return opt.bound ? opt.bound->leastTimeToGo_s[static_cast<size_t>(v)] : 0.0; };

    // Inserts into the node's front unless dominated; returns the new id or -1.
    const bool bucketed = c.timeDependent();
    auto insert = [&](const Label& l) -> int {
        std::vector<FrontEntry>& f = fronts[static_cast<size_t>(l.node)].entries;
        const double key = bucketed ? std::floor(l.time_s / kTimeResolution_s) : l.time_s;
        auto pos = std::lower_bound(f.begin(), f.end(), key,
                                    [](const FrontEntry& e, double k) { return e.timeKey_s < k; });
        // The entry just before (key ≤) dominates when it burns no more;
        // one with an equal key at pos may too.
        if (pos != f.begin() && (pos - 1)->fuel_kg <= l.fuel_kg)
            return -1;
        if (pos != f.end() && pos->timeKey_s == key && pos->fuel_kg <= l.fuel_kg)
            return -1;
        auto end = pos;
        while (end != f.end() && end->fuel_kg >= l.fuel_kg) {
            labels[static_cast<size_t>(end->label)].alive = false;
            ++end;
        }
        const int id = static_cast<int>(labels.size());
        labels.push_back(l);
        if (end != pos) {
            *pos = {key, l.fuel_kg, id};
            f.erase(pos + 1, end);
        } else {
            f.insert(pos, {key, l.fuel_kg, id});
        }
        return id;
    };

    const int start = insert({0.0, 0.0, g.source(), -1, -1, -1, true});
    queue.push({0.0, start});

    // Costs of one edge's options at the label's time (time-dependent sea).
    std::vector<double> dynamicTime(static_cast<size_t>(c.options())), dynamicFuel(static_cast<size_t>(c.options()));

    int bestTarget = -1;
    while (!queue.empty()) {
        const QueueItem item = queue.top();
        queue.pop();
        const Label cur = labels[static_cast<size_t>(item.label)];
        if (!cur.alive)
            continue;
        ++res.expanded;
        if ((res.expanded & 255) == 0 && opt.keepGoing && !opt.keepGoing()) {
            res.cancelled = true;
            return res;
        }
        if (static_cast<long long>(labels.size()) > opt.maxLabels) {
            res.exhausted = true;
            return res;
        }
        if (cur.fuel_kg >= incumbent * (1.0 - tolerance))
            continue;
        if (cur.node == g.target()) {
            bestTarget = item.label;
            break; // ordered by fuel + h with h(target) = 0
        }
        const double limit = incumbent * (1.0 - tolerance);
        const bool dynamic = c.timeDependent();
        for (int e = g.outBegin(cur.node); e < g.outEnd(cur.node); ++e) {
            const int w = g.edge(e).to;
            const double restTime = timeToGo(w);
            // The best multiplier's cut alone rejects most labels cheaply.
            const double cut = bound ? bound->reducedToGo[static_cast<size_t>(w)] - bound->lambda * T : 0.0;
            const double lambda = bound ? bound->lambda : 0.0;
            const double* timeRow = c.timeRow(e);
            const double* fuelRow = c.fuelRow(e);
            if (dynamic) {
                // The table holds each option's least time and fuel over the
                // sampled departures: when even those cannot pass the cuts
                // below, the weather need not be looked up for this edge.
                bool promising = false;
                for (int o = 0; o < c.options() && !promising; ++o) {
                    const double t = cur.time_s + timeRow[o];
                    const double f = cur.fuel_kg + fuelRow[o];
                    promising = timeRow[o] < kInfinity && t + restTime <= T * (1.0 + 1e-12) && f < limit &&
                                (!bound || (f + cut + lambda * t < limit && f + bound->fuelToGoBound(w, T - t) < limit));
                }
                if (!promising)
                    continue;
                c.evaluateAll(e, cur.time_s, dynamicTime.data(), dynamicFuel.data());
                timeRow = dynamicTime.data();
                fuelRow = dynamicFuel.data();
            }
            for (int o = 0; o < c.options(); ++o) {
                const double dt = timeRow[o], df = fuelRow[o];
                if (dt == kInfinity)
                    continue;
                const double t = cur.time_s + dt;
                if (t + restTime > T * (1.0 + 1e-12))
                    continue;
                const double f = cur.fuel_kg + df;
                if (f >= limit)
                    continue;
                double toGo = 0.0;
                if (bound) {
                    if (f + cut + lambda * t >= limit)
                        continue;
                    toGo = bound->fuelToGoBound(w, T - t);
                    if (f + toGo >= limit)
                        continue;
                }
                const int id = insert({t, f, w, item.label, e, o, true});
                if (id < 0)
                    continue;
                double key = f;
                if (opt.kind == SearchKind::AStar)
                    key += std::max(toGo, leastRate * g.remaining_m(w));
                else if (opt.kind == SearchKind::PaperAStar)
                    key += df / g.geometry(e).distance_m * g.remaining_m(w);
                queue.push({key, id});
            }
        }
    }
    if (bestTarget < 0)
        return res;
    res.found = true;
    res.fuel_kg = labels[static_cast<size_t>(bestTarget)].fuel_kg;
    res.time_s = labels[static_cast<size_t>(bestTarget)].time_s;
    for (int id = bestTarget; labels[static_cast<size_t>(id)].parent >= 0; id = labels[static_cast<size_t>(id)].parent)
        res.path.push_back({labels[static_cast<size_t>(id)].edge, labels[static_cast<size_t>(id)].option});
    std::reverse(res.path.begin(), res.path.end());
    return res;
}

} // namespace passage::core
