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
using Front = std::vector<FrontEntry>;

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

// What every option of one edge out of a label is checked against.
struct EdgeCuts {
    int to;             ///< the edge's head node
    double restTime_s;  ///< least time to go from there
    double cut;         ///< the best multiplier's reduced fuel to go, less λ·T
    double lambda;
};

/// One run of labelSearch(): the labels, the fronts and the queue.
class LabelSearch {
public:
    LabelSearch(const ArcCosts& costs, const LabelSearchOptions& options);
    LabelSearchResult run();

private:
    double leastFuelPerMetre() const;
    bool dominated(const Front& front, Front::const_iterator pos, double key, double fuel_kg) const;
    int pushLabel(const Label& label);
    bool mustStop();
    void expand(int labelId);
    EdgeCuts cutsFor(int edge) const;
    bool passesCuts(const EdgeCuts& cuts, double time_s, double fuel_kg, double& toGo_kg) const;
    bool edgeIsPromising(const Label& from, int edge, const EdgeCuts& cuts) const;
    void pushOptions(int labelId, const Label& from, int edge, const EdgeCuts& cuts, const double* timeRow,
                     const double* fuelRow);
    double heuristic(int edge, int node, double edgeFuel_kg, double toGo_kg) const;
    LabelSearchResult resultFor(int targetLabel);

    const ArcCosts& costs_;
    const RouteGraph& graph_;
    const LabelSearchOptions& options_;
    const double timeLimit_s_;
    const LagrangianBound* pruningBound_;
    const bool bucketed_;
    /// Labels burning this much or more cannot beat the incumbent by the tolerance.
    const double fuelLimit_kg_;
    double leastFuelPerMetre_ = kInfinity;
    std::vector<Label> labels_;
    std::vector<Front> fronts_;
    std::priority_queue<QueueItem, std::vector<QueueItem>, std::greater<>> queue_;
    // Costs of one edge's options at the label's time (time-dependent sea).
    std::vector<double> dynamicTime_s_, dynamicFuel_kg_;
    LabelSearchResult result_;
};

LabelSearch::LabelSearch(const ArcCosts& costs, const LabelSearchOptions& options)
    : costs_(costs), graph_(costs.graph()), options_(options), timeLimit_s_(options.timeLimit_s),
      pruningBound_(options.pruneWithBound ? options.bound : nullptr), bucketed_(costs.timeDependent()),
      fuelLimit_kg_(options.incumbent_kg * (1.0 - std::max(1e-9, options.relativeTolerance))),
      fronts_(static_cast<size_t>(graph_.nodeCount())), dynamicTime_s_(static_cast<size_t>(costs.options())),
      dynamicFuel_kg_(static_cast<size_t>(costs.options()))
{
    if (options.kind == SearchKind::AStar)
        leastFuelPerMetre_ = leastFuelPerMetre();
    labels_.reserve(1 << 14);
}

/// A*'s admissible rate: the least fuel per metre of any edge and option.
double LabelSearch::leastFuelPerMetre() const
{
    double leastRate = kInfinity;
    for (int e = 0; e < graph_.edgeCount(); ++e)
        for (int o = 0; o < costs_.options(); ++o)
            if (costs_.tableTime_s(e, o) < kInfinity)
                leastRate = std::min(leastRate, costs_.tableFuel_kg(e, o) / graph_.geometry(e).distance_m);
    return leastRate == kInfinity ? 0.0 : leastRate;
}

/// The entry just before `pos` (key ≤) dominates when it burns no more; one
/// with an equal key at `pos` may too.
bool LabelSearch::dominated(const Front& front, Front::const_iterator pos, double key, double fuel_kg) const
{
    if (pos != front.begin() && (pos - 1)->fuel_kg <= fuel_kg)
        return true;
    return pos != front.end() && pos->timeKey_s == key && pos->fuel_kg <= fuel_kg;
}

/// Inserts into the node's front unless dominated, killing the labels it
/// dominates; returns the new id or -1.
int LabelSearch::pushLabel(const Label& label)
{
    Front& f = fronts_[static_cast<size_t>(label.node)];
    const double key = bucketed_ ? std::floor(label.time_s / kTimeResolution_s) : label.time_s;
    auto pos = std::lower_bound(f.begin(), f.end(), key, [](const FrontEntry& e, double k) { return e.timeKey_s < k; });
    if (dominated(f, pos, key, label.fuel_kg))
        return -1;
    auto end = pos;
    while (end != f.end() && end->fuel_kg >= label.fuel_kg) {
        labels_[static_cast<size_t>(end->label)].alive = false;
        ++end;
    }
    const int id = static_cast<int>(labels_.size());
    labels_.push_back(label);
    if (end != pos) {
        *pos = {key, label.fuel_kg, id};
        f.erase(pos + 1, end);
    } else {
        f.insert(pos, {key, label.fuel_kg, id});
    }
    return id;
}

/// Cancelled by the caller (asked every 256 expansions) or out of labels.
bool LabelSearch::mustStop()
{
    if ((result_.expanded & 255) == 0 && options_.keepGoing && !options_.keepGoing()) {
        result_.cancelled = true;
        return true;
    }
    if (static_cast<long long>(labels_.size()) > options_.maxLabels) {
        result_.exhausted = true;
        return true;
    }
    return false;
}

LabelSearchResult LabelSearch::run()
{
    const int start = pushLabel({0.0, 0.0, graph_.source(), -1, -1, -1, true});
    queue_.push({0.0, start});
    while (!queue_.empty()) {
        const QueueItem item = queue_.top();
        queue_.pop();
        const Label& label = labels_[static_cast<size_t>(item.label)];
        if (!label.alive)
            continue;
        ++result_.expanded;
        if (mustStop())
            return result_;
        if (label.fuel_kg >= fuelLimit_kg_)
            continue;
        if (label.node == graph_.target())
            return resultFor(item.label); // ordered by fuel + h with h(target) = 0
        expand(item.label);
    }
    return result_;
}

void LabelSearch::expand(int labelId)
{
    // A copy: pushing labels may move the vector.
    const Label from = labels_[static_cast<size_t>(labelId)];
    for (int e = graph_.outBegin(from.node); e < graph_.outEnd(from.node); ++e) {
        const EdgeCuts cuts = cutsFor(e);
        const double* timeRow = costs_.timeRow(e);
        const double* fuelRow = costs_.fuelRow(e);
        if (costs_.timeDependent()) {
            if (!edgeIsPromising(from, e, cuts))
                continue;
            costs_.evaluateAll(e, from.time_s, dynamicTime_s_.data(), dynamicFuel_kg_.data());
            timeRow = dynamicTime_s_.data();
            fuelRow = dynamicFuel_kg_.data();
        }
        pushOptions(labelId, from, e, cuts, timeRow, fuelRow);
    }
}

EdgeCuts LabelSearch::cutsFor(int edge) const
{
    const int w = graph_.edge(edge).to;
    const double restTime_s = options_.bound ? options_.bound->leastTimeToGo_s[static_cast<size_t>(w)] : 0.0;
    if (!pruningBound_)
        return {w, restTime_s, 0.0, 0.0};
    // The best multiplier's cut alone rejects most labels cheaply.
    return {w, restTime_s, pruningBound_->reducedToGo[static_cast<size_t>(w)] - pruningBound_->lambda * timeLimit_s_,
            pruningBound_->lambda};
}

/// Whether a label at the edge's head with (time, fuel) can still meet the
/// time limit and beat the incumbent; `toGo_kg` is then its fuel-to-go bound.
bool LabelSearch::passesCuts(const EdgeCuts& cuts, double time_s, double fuel_kg, double& toGo_kg) const
{
    if (time_s + cuts.restTime_s > timeLimit_s_ * (1.0 + 1e-12))
        return false;
    if (fuel_kg >= fuelLimit_kg_)
        return false;
    toGo_kg = 0.0;
    if (pruningBound_) {
        if (fuel_kg + cuts.cut + cuts.lambda * time_s >= fuelLimit_kg_)
            return false;
        toGo_kg = pruningBound_->fuelToGoBound(cuts.to, timeLimit_s_ - time_s);
        if (fuel_kg + toGo_kg >= fuelLimit_kg_)
            return false;
    }
    return true;
}

/// The table holds each option's least time and fuel over the sampled
/// departures: when even those cannot pass the cuts, the weather need not be
/// looked up for this edge.
bool LabelSearch::edgeIsPromising(const Label& from, int edge, const EdgeCuts& cuts) const
{
    const double* timeRow = costs_.timeRow(edge);
    const double* fuelRow = costs_.fuelRow(edge);
    double toGo_kg = 0.0;
    for (int o = 0; o < costs_.options(); ++o)
        if (timeRow[o] < kInfinity && passesCuts(cuts, from.time_s + timeRow[o], from.fuel_kg + fuelRow[o], toGo_kg))
            return true;
    return false;
}

/// A label for every option of the edge that passes the cuts and is not dominated.
void LabelSearch::pushOptions(int labelId, const Label& from, int edge, const EdgeCuts& cuts, const double* timeRow,
                              const double* fuelRow)
{
    for (int o = 0; o < costs_.options(); ++o) {
        const double dt = timeRow[o], df = fuelRow[o];
        if (dt == kInfinity)
            continue;
        const double t = from.time_s + dt;
        const double f = from.fuel_kg + df;
        double toGo_kg = 0.0;
        if (!passesCuts(cuts, t, f, toGo_kg))
            continue;
        const int id = pushLabel({t, f, cuts.to, labelId, edge, o, true});
        if (id >= 0)
            queue_.push({f + heuristic(edge, cuts.to, df, toGo_kg), id});
    }
}

/// h of the queue key fuel + h (see labelSearch() in the header).
double LabelSearch::heuristic(int edge, int node, double edgeFuel_kg, double toGo_kg) const
{
    if (options_.kind == SearchKind::AStar)
        return std::max(toGo_kg, leastFuelPerMetre_ * graph_.remaining_m(node));
    if (options_.kind == SearchKind::PaperAStar)
        return edgeFuel_kg / graph_.geometry(edge).distance_m * graph_.remaining_m(node);
    return 0.0;
}

LabelSearchResult LabelSearch::resultFor(int targetLabel)
{
    const Label& target = labels_[static_cast<size_t>(targetLabel)];
    result_.found = true;
    result_.fuel_kg = target.fuel_kg;
    result_.time_s = target.time_s;
    for (int id = targetLabel; labels_[static_cast<size_t>(id)].parent >= 0; id = labels_[static_cast<size_t>(id)].parent)
        result_.path.push_back({labels_[static_cast<size_t>(id)].edge, labels_[static_cast<size_t>(id)].option});
    std::reverse(result_.path.begin(), result_.path.end());
    return result_;
}

} // namespace

LabelSearchResult labelSearch(const ArcCosts& c, const LabelSearchOptions& opt)
{
    return LabelSearch(c, opt).run();
}

} // namespace passage::core
