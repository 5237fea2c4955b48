#include "search/BucketSearch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace passage::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Lower-bound mode on a sea that changes in time: labels also carry the least
// fuel + m·λ·time for these m (see tighten()). Each m gives a floor
// fuel ≥ that less m·λ·time, a line that is tight where the paths' own
// front has the slope m·λ; read at a cut piece's latest time, a line
// steeper than the front lets the piece keep an earlier path's floor, one
// flatter a later path's, and the loss adds up node after node. So the m
// are dense around the front's slope at the limit (1.7-2 λ on the 10-day
// benchmark) and span where a node's front may lie. On that benchmark at 640
// stages × 5 a side the bound after two rounds was 784.76 t with {2, 4},
// 789.40 t with {0.5, 1.5, 2, 2.5, 3, 4, 6} and 792.90 t with these (the
// routes then 798.5 t).
constexpr int kMultipliers = 15;
constexpr double kMultiplier[kMultipliers] = {0.25, 0.5, 0.75, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 8.0};

constexpr std::array<double, kMultipliers> unreached()
{
    std::array<double, kMultipliers> a{};
    for (double& x : a)
        x = kInfinity;
    return a;
}

// A floor on fuel that follows time: value - slope·t (kg, kg/s).
struct FloorLine {
    double slope = 0.0;
    double value = kInfinity;
};

// A label: how one node was reached. Candidates waiting in a node's buckets
// and the labels kept have the same shape.
struct Label {
    double time_s = kInfinity;
    double fuel_kg = kInfinity;
    int parent = -1;
    int edge = -1;
    int option = -1;
    // Lower-bound mode: the least fuel + λ·time of the labels merged into
    // this one (λ the bound's multiplier). A merged label keeps the least
    // time and the least fuel, and so gains up to a bucket of time at every
    // node; its fuel bound then drifts by λ × that gain, stage after stage.
    // The value is merged by its own least, and since fuel + λ·time is
    // stationary along the front at the limit (λ its slope there) a path
    // that drifts late by δ lowers it only by the curvature × δ².
    double value = kInfinity;
    // Lower-bound mode on a sea that changes in time: the latest time of the
    // labels merged. Every path merged into this label is at the node
    // between time_s and latest_s, so a leg is bounded over every departure
    // of that span (costedOver). The span never leaves its bucket (see
    // offerPieces).
    double latest_s = 0.0;
    // Lower-bound mode on a sea that changes in time: the least fuel +
    // kMultiplier[i]·λ·time of the paths merged, as `value` is for λ.
    std::array<double, kMultipliers> values = unreached();
    // Lower-bound mode on a sea that changes in time: one more floor line,
    // of its own slope: a path merged here at time t in the span burns at
    // least line.value - line.slope·t (kg, kg/s). A leg carries it as it
    // carries `value`. Merging takes the lower hull of the two labels'
    // floors (mergeLines()), so the slope follows the front of the paths in
    // the bucket rather than one of kMultiplier. On the 10-day benchmark
    // at 640 stages × 5 a side it raised the bound after three rounds from
    // 794.88 t to 795.58 t (the route 796.03 t).
    FloorLine line{};
};

// The buckets of one node, over the window of times a ship can be there:
// dense, with the list of those filled so the sweep visits only them.
struct NodeBuckets {
    long long base = 0;            // the bucket index of slots[0]
    std::vector<Label> slots;
    std::vector<int> filled;
};

class BucketSearch {
public:
    BucketSearch(const ArcCosts& costs, const BucketSearchOptions& options)
        : costs_(costs), graph_(costs.graph()), o_(options), T_s_(options.timeLimit_s * (1.0 + 1e-12)),
          lambda_(options.bound->lambda), keepSlope_(options.keepSlope_kg_per_s > 0.0 ? options.keepSlope_kg_per_s : lambda_),
          bucketShift_s_(spans() ? bucketShift(options) : 0.0),
          earliest_s_(leastTimeFromSource(costs)), nodes_(static_cast<size_t>(graph_.nodeCount())),
          dynamicTime_s_(static_cast<size_t>(costs.options())), dynamicFuel_kg_(static_cast<size_t>(costs.options()))
    {
        if (o_.toGo && o_.toGo->lambdas != timedToGoMultipliers(lambda_))
            throw std::logic_error("bucketSearch: the fuel to go by departure span has other multipliers than the bound");
        if (o_.toGo && !o_.toGo->empty())
            toGo_ = o_.toGo;
    }

    BucketSearchResult run()
    {
        if (spans()) {
            // A row per out-edge of the most edges any node has (costedOver).
            int most = 0;
            for (int v = 0; v < graph_.nodeCount(); ++v)
                most = std::max(most, graph_.outEnd(v) - graph_.outBegin(v));
            costed_.resize(static_cast<size_t>(most));
            for (CostedRow& r : costed_) {
                r.leastTime_s.resize(static_cast<size_t>(costs_.options()));
                r.mostTime_s.resize(static_cast<size_t>(costs_.options()));
                r.leastFuel_kg.resize(static_cast<size_t>(costs_.options()));
            }
        }
        if (spans()) {
            result_.windowFrom_s.assign(static_cast<size_t>(graph_.nodeCount()), kInfinity);
            result_.windowTo_s.assign(static_cast<size_t>(graph_.nodeCount()), -kInfinity);
        }
        prepareCurveCut();
        const int source = graph_.source();
        if (o_.bound->leastTimeToGo_s[static_cast<size_t>(source)] > T_s_)
            return result_;
        Label start{0.0, 0.0, -1, -1, -1, 0.0, 0.0};
        start.values.fill(0.0);
        start.line = {2.0 * lambda_, 0.0}; // one instant: any slope
        offer(source, start);
        for (int v = 0; v < graph_.nodeCount(); ++v) {
            // On a sea that changes in time a node's labels look the weather
            // up again and take milliseconds, so every node asks.
            if (((v & 63) == 0 || costs_.timeDependent()) && o_.keepGoing && !o_.keepGoing()) {
                result_.cancelled = true;
                return result_;
            }
            sweep(v);
        }
        return result_;
    }

private:
    NodeBuckets& bucketsOf(int node)
    {
        NodeBuckets& b = nodes_[static_cast<size_t>(node)];
        if (b.slots.empty()) {
            const double latest_s = T_s_ - o_.bound->leastTimeToGo_s[static_cast<size_t>(node)];
            b.base = bucketIndex(std::max(0.0, earliest_s_[static_cast<size_t>(node)]));
            const long long last = bucketIndex(std::max(0.0, latest_s));
            b.slots.assign(static_cast<size_t>(std::max(0LL, last - b.base) + 1), Label{});
        }
        return b;
    }

    long long bucketIndex(double time_s) const
    {
        return static_cast<long long>(std::floor((time_s + bucketShift_s_) / o_.resolution_s));
    }
    double bucketStart(long long k) const { return static_cast<double>(k) * o_.resolution_s - bucketShift_s_; }

    /// How far the buckets of a span-carrying search are shifted so that the
    /// time limit is the edge of one: a label at the arrival then either
    /// arrives in time with every path it holds or is not kept.
    static double bucketShift(const BucketSearchOptions& o)
    {
        return std::ceil(o.timeLimit_s / o.resolution_s) * o.resolution_s - o.timeLimit_s;
    }

    /// Lower-bound mode on a sea that changes in time: a candidate whose span
    /// of times crosses buckets' edges is cut there, and each piece, with the
    /// candidate's fuel and value, goes to its own bucket. Its paths are each
    /// in one of the pieces, so together they still hold them all, and no
    /// label's span grows past a bucket as it would if merged labels took the
    /// union of their spans (by the arrival a label then held paths 7-21 h
    /// apart on the 10-day benchmark, each leg costed at the better end).
    void offerPieces(int node, const Label& c)
    {
        NodeBuckets& b = bucketsOf(node);
        const long long last = b.base + static_cast<long long>(b.slots.size()) - 1;
        const long long first = std::clamp(bucketIndex(c.time_s), b.base, last);
        const long long end = std::clamp(bucketIndex(c.latest_s), first, last);
        const double rest_s = o_.bound->leastTimeToGo_s[static_cast<size_t>(node)];
        for (long long k = first; k <= end; ++k) {
            Label piece = c;
            piece.time_s = std::max(c.time_s, bucketStart(k));
            piece.latest_s = std::max(piece.time_s, std::min(c.latest_s, bucketStart(k + 1)));
            // A piece that starts where no path can still arrive in time
            // holds only paths at that instant, which the piece before holds.
            if (k > first && piece.time_s + rest_s >= o_.timeLimit_s)
                break;
            tighten(piece);
            if (worthOffering(node, piece))
                offer(node, piece);
        }
    }

    /// Lower-bound mode on a sea that changes in time, where a label's span
    /// holds the times of all its paths: each of them burns at least the
    /// label's value less λ times its latest time (and so for each other
    /// multiplier), and at least its floor line at either end; its
    /// fuel + λ·time is at least the label's fuel + λ times its earliest, and
    /// at least the line's + λ·time at either end. A cut candidate's pieces
    /// each carry the least fuel and values of all its paths, which may be at
    /// the other pieces' times; this raises them. On the 10-day benchmark the
    /// floors from λ took the gap from 0.64 % to 0.33 % after two rounds,
    /// those of 2λ and 4λ to 0.19 %. (Raising a merged label as well changed
    /// nothing.)
    void tighten(Label& l) const
    {
        l.fuel_kg = std::max(l.fuel_kg, l.value - lambda_ * l.latest_s);
        for (int i = 0; i < kMultipliers; ++i)
            l.fuel_kg = std::max(l.fuel_kg, l.values[i] - kMultiplier[i] * lambda_ * l.latest_s);
        l.fuel_kg = std::max(l.fuel_kg, std::min(lineAt(l, l.time_s), lineAt(l, l.latest_s)));
        l.value = std::max({l.value, l.fuel_kg + lambda_ * l.time_s, lineLeast(l, lambda_)});
        for (int i = 0; i < kMultipliers; ++i)
            l.values[i] = std::max({l.values[i], l.fuel_kg + kMultiplier[i] * lambda_ * l.time_s,
                                   lineLeast(l, kMultiplier[i] * lambda_)});
        // The floor line may be raised to any of the others (each a line
        // under the paths too): the one highest at the span's middle.
        const double mid = 0.5 * (l.time_s + l.latest_s);
        auto consider = [&](double slope, double value) {
            if (value - slope * mid > lineAt(l, mid)) {
                l.line = {slope, value};
            }
        };
        consider(0.0, l.fuel_kg);
        consider(lambda_, l.value);
        for (int i = 0; i < kMultipliers; ++i)
            consider(kMultiplier[i] * lambda_, l.values[i]);
    }

    /// The floor line of a label at time t.
    static double lineAt(const Label& l, double t) { return l.line.value - l.line.slope * t; }

    /// The least, over a label's span, of its floor line + m·time (m in kg/s):
    /// a floor on fuel + m·time of its paths.
    static double lineLeast(const Label& l, double m)
    {
        return std::min(lineAt(l, l.time_s) + m * l.time_s, lineAt(l, l.latest_s) + m * l.latest_s);
    }

    /// A line under the floors of two labels, each over its own span: the
    /// lower convex hull of the four ends' floors, at the middle of the
    /// merged span (the edge of the hull there lies under every end, so
    /// under each floor over its span).
    static FloorLine mergeLines(const Label& a, const Label& b, double earliest_s, double latest_s)
    {
        const double t[4] = {a.time_s, a.latest_s, b.time_s, b.latest_s};
        const double y[4] = {lineAt(a, a.time_s), lineAt(a, a.latest_s), lineAt(b, b.time_s), lineAt(b, b.latest_s)};
        const double mid = 0.5 * (earliest_s + latest_s);
        if (!(latest_s - earliest_s > 1e-9)) {
            // One instant: a level floor at the least.
            return {0.0, *std::min_element(y, y + 4)};
        }
        double best = kInfinity, bestSlope = 0.0;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                if (!(t[i] <= mid && mid <= t[j] && t[j] - t[i] > 1e-9))
                    continue;
                const double slope = (y[i] - y[j]) / (t[j] - t[i]);
                const double at = y[i] - slope * (mid - t[i]);
                if (at < best) {
                    best = at;
                    bestSlope = slope;
                }
            }
        return {bestSlope, best + bestSlope * mid};
    }

    /// A candidate label at `node`: kept in its bucket when it improves it.
    void offer(int node, const Label& c)
    {
        NodeBuckets& b = bucketsOf(node);
        const long long k = std::clamp(bucketIndex(c.time_s) - b.base, 0LL, static_cast<long long>(b.slots.size()) - 1);
        Label& s = b.slots[static_cast<size_t>(k)];
        if (s.fuel_kg == kInfinity)
            b.filled.push_back(static_cast<int>(k));
        if (o_.lowerBound) {
            // The bucket's label takes the least time and the least fuel of all.
            const double t = std::min(s.time_s, c.time_s), value = std::min(s.value, c.value);
            const double latest = s.fuel_kg == kInfinity ? c.latest_s : std::max(s.latest_s, c.latest_s);
            std::array<double, kMultipliers> values;
            for (int i = 0; i < kMultipliers; ++i)
                values[i] = std::min(s.values[i], c.values[i]);
            const FloorLine line = spans() && s.fuel_kg < kInfinity ? mergeLines(s, c, t, latest) : c.line;
            if (c.fuel_kg < s.fuel_kg)
                s = c;
            s.time_s = t;
            s.value = value;
            s.latest_s = latest;
            s.values = values;
            s.line = line;
        } else if (s.fuel_kg == kInfinity || c.fuel_kg + keepSlope_ * c.time_s < s.fuel_kg + keepSlope_ * s.time_s) {
            s = c;
        }
    }

    /// Whether a candidate is worth offering: not already beaten in its
    /// bucket, and able to come under prune_kg with the fuel still to burn.
    bool worthOffering(int node, const Label& c)
    {
        const double time_s = c.time_s, fuel_kg = c.fuel_kg;
        NodeBuckets& b = bucketsOf(node);
        const long long k = std::clamp(bucketIndex(time_s) - b.base, 0LL, static_cast<long long>(b.slots.size()) - 1);
        const Label& s = b.slots[static_cast<size_t>(k)];
        if (s.time_s <= time_s && dominates(s, c))
            return false;
        if (!o_.lowerBound && s.fuel_kg + keepSlope_ * s.time_s <= fuel_kg + keepSlope_ * time_s)
            return false;
        if (o_.useFuelBound && fuel_kg + o_.bound->fuelToGoBound(node, o_.timeLimit_s - time_s) >= o_.prune_kg)
            return false;
        return !toGo_ || mayComeUnder(node, c);
    }

    /// By the fuel to go by departure span: whether some path a label holds
    /// may still come under prune_kg. Each of them burns at least its fuel
    /// + λ_k·time so far (the label's value for that multiplier, or its own
    /// in upper-bound mode), plus reduced(λ_k) from its time, less λ_k·T.
    bool mayComeUnder(int node, const Label& c) const
    {
        std::array<double, kMultipliers + 1> rest;
        toGo_->leastOver(node, c.time_s, spans() ? c.latest_s : c.time_s, rest.data());
        for (int k = 0; k <= kMultipliers; ++k) {
            const double lambda = toGo_->lambdas[static_cast<size_t>(k)];
            double sofar = c.fuel_kg + lambda * c.time_s;
            if (o_.lowerBound)
                sofar = k == 0 ? c.value : (spans() ? c.values[static_cast<size_t>(k - 1)] : sofar);
            if (sofar + rest[static_cast<size_t>(k)] - lambda * T_s_ >= o_.prune_kg)
                return false;
        }
        return true;
    }

    /// The node's labels are final: keep those no earlier bucket dominates,
    /// expand each, and free the buckets.
    void sweep(int v)
    {
        NodeBuckets& b = nodes_[static_cast<size_t>(v)];
        if (b.filled.empty())
            return;
        std::sort(b.filled.begin(), b.filled.end());
        if (spans()) {
            double& from = result_.windowFrom_s[static_cast<size_t>(v)];
            double& to = result_.windowTo_s[static_cast<size_t>(v)];
            for (int k : b.filled) {
                from = std::min(from, b.slots[static_cast<size_t>(k)].time_s);
                to = std::max(to, b.slots[static_cast<size_t>(k)].latest_s);
            }
        }
        arrivalsFrom_ = labels_.size();
        for (CostedRow& r : costed_)
            r.from_s = r.to_s = kNaN; // rows of the node swept before
        // Earlier labels kept: the one least in fuel (the last) and, in
        // lower-bound mode, the one least in value. A label either of them
        // beats in both is dominated.
        Label leastFuel, leastValue;
        const bool atTarget = v == graph_.target();
        for (int k : b.filled) {
            const Label s = b.slots[static_cast<size_t>(k)];
            if (dominates(leastFuel, s) || (o_.lowerBound && dominates(leastValue, s)))
                continue;
            leastFuel = s;
            if (s.value < leastValue.value)
                leastValue = s;
            const int id = static_cast<int>(labels_.size());
            labels_.push_back(s);
            if (atTarget)
                result_.front.push_back({s.time_s, s.fuel_kg});
            else
                expand(id, v);
        }
        if (atTarget)
            finish();
        std::vector<Label>().swap(b.slots);
        std::vector<int>().swap(b.filled);
        result_.labels = static_cast<long long>(labels_.size());
    }

    /// An earlier label (no later, by the sweep's order) that burns no more
    /// and, in lower-bound mode, has no greater value (nor a greater value of
    /// another multiplier, nor a higher floor line over the other's span, nor
    /// a span that does not hold the other's, on a sea that changes in time).
    bool dominates(const Label& earlier, const Label& s) const
    {
        if (!(earlier.fuel_kg <= s.fuel_kg && (!o_.lowerBound || earlier.value <= s.value)))
            return false;
        if (!spans())
            return true;
        for (int i = 0; i < kMultipliers; ++i)
            if (earlier.values[i] > s.values[i])
                return false;
        return earlier.latest_s >= s.latest_s && lineAt(earlier, s.time_s) <= lineAt(s, s.time_s) &&
               lineAt(earlier, s.latest_s) <= lineAt(s, s.latest_s);
    }

    /// Whether lower-bound labels carry the span of times of their paths: on
    /// a sea that changes in time, where a label covers another only when its
    /// span holds the other's.
    bool spans() const { return o_.lowerBound && costs_.timeDependent(); }

    void expand(int id, int v)
    {
        const Label from = labels_[static_cast<size_t>(id)];
        for (int e = graph_.outBegin(v); e < graph_.outEnd(v); ++e)
            expandEdge(id, from, e);
    }

    /// Every option of an edge over the span of times a lower-bound label's
    /// paths leave at, on a sea that changes in time: the least and most
    /// time and the least fuel of any departure in the span.
    struct CostedRow {
        double from_s = kNaN, to_s = kNaN;
        std::vector<double> leastTime_s, mostTime_s, leastFuel_kg;
    };

    /// Edge `e` (out of the node being swept) over the departures in
    /// [from_s, to_s]: bounded as a whole (ArcCosts::boundAll), or costed at
    /// the one time of a span that is an instant. Each out-edge keeps the
    /// row it was last costed for, which labels of equal spans share.
    const CostedRow& costedOver(int e, double from_s, double to_s)
    {
        CostedRow& row = costed_[static_cast<size_t>(e - graph_.outBegin(graph_.edge(e).from))];
        if (row.from_s == from_s && row.to_s == to_s)
            return row;
        if (to_s > from_s) {
            costs_.boundAll(e, from_s, to_s, row.leastTime_s.data(), row.mostTime_s.data(), row.leastFuel_kg.data());
        } else {
            costs_.evaluateAll(e, from_s, row.leastTime_s.data(), row.leastFuel_kg.data());
            std::copy(row.leastTime_s.begin(), row.leastTime_s.end(), row.mostTime_s.begin());
        }
        result_.piecesCosted += static_cast<long long>(graph_.geometry(e).samples.size());
        row.from_s = from_s;
        row.to_s = to_s;
        return row;
    }

    /// The least, over the paths of a span, of fuel + m·time (m in kg/s, of
    /// either sign) for a leg: its least fuel plus m times its least time,
    /// or its most when m is negative.
    static double leastWith(double perSecond, double leastTime_s, double mostTime_s, double leastFuel_kg)
    {
        return leastFuel_kg + perSecond * (perSecond >= 0.0 ? leastTime_s : mostTime_s);
    }

    void expandEdge(int id, const Label& from, int e)
    {
        const int w = graph_.edge(e).to;
        const double rest_s = o_.bound->leastTimeToGo_s[static_cast<size_t>(w)];
        const double* timeRow = costs_.timeRow(e);
        const double* fuelRow = costs_.fuelRow(e);
        const bool fuelCut = o_.useFuelBound && o_.prune_kg < kInfinity;
        const double lambda = fuelCut ? o_.bound->lambda : 0.0;
        const double cut = fuelCut ? o_.bound->reducedToGo[static_cast<size_t>(w)] - lambda * o_.timeLimit_s : 0.0;
        const double reduced = o_.bound->reducedToGo.empty() ? 0.0 : o_.bound->reducedToGo[static_cast<size_t>(w)];
        // `value`: fuel + λ·time in upper-bound mode; in lower-bound mode the
        // merged label's own, which is no less.
        auto passes = [&](double t, double f, double value) {
            return t + rest_s <= T_s_ && f < o_.prune_kg && (!fuelCut || value + cut < o_.prune_kg) &&
                   mayImproveCurve(t + rest_s, value + reduced);
        };
        auto valueOf = [&](double dt, double df) {
            return o_.lowerBound ? from.value + df + lambda_ * dt : from.fuel_kg + df + lambda_ * (from.time_s + dt);
        };
        if (costs_.timeDependent()) {
            // The table is optimistic: when no option passes on it, none will.
            bool any = false;
            for (int k = 0; k < costs_.options() && !any; ++k)
                any = timeRow[k] < kInfinity &&
                      passes(from.time_s + timeRow[k], from.fuel_kg + fuelRow[k], valueOf(timeRow[k], fuelRow[k]));
            if (!any)
                return;
            if (spans())
                return expandSpan(id, from, e, w, passes);
            costs_.evaluateAll(e, from.time_s, dynamicTime_s_.data(), dynamicFuel_kg_.data());
            result_.piecesCosted += static_cast<long long>(graph_.geometry(e).samples.size());
            timeRow = dynamicTime_s_.data();
            fuelRow = dynamicFuel_kg_.data();
        }
        for (int k = 0; k < costs_.options(); ++k) {
            if (timeRow[k] == kInfinity)
                continue;
            ++result_.relaxations;
            const double t = from.time_s + timeRow[k];
            const double f = from.fuel_kg + fuelRow[k];
            const double value = o_.lowerBound ? from.value + fuelRow[k] + lambda_ * timeRow[k] : f + lambda_ * t;
            if (!passes(t, f, value))
                continue;
            Label candidate{t, f, id, e, k, value, t};
            if (worthOffering(w, candidate))
                offer(w, candidate);
        }
    }

    /// expandEdge() for a lower-bound label on a sea that changes in time,
    /// whose paths leave between its time and its latest: each option
    /// bounded over that span, so that the candidate holds every path.
    template <typename Passes>
    void expandSpan(int id, const Label& from, int e, int w, const Passes& passes)
    {
        const CostedRow& row = costedOver(e, from.time_s, from.latest_s);
        const double rest_s = o_.bound->leastTimeToGo_s[static_cast<size_t>(w)];
        for (int k = 0; k < costs_.options(); ++k) {
            const double leastTime = row.leastTime_s[static_cast<size_t>(k)];
            const double mostTime = row.mostTime_s[static_cast<size_t>(k)];
            const double leastFuel = row.leastFuel_kg[static_cast<size_t>(k)];
            if (leastTime == kInfinity)
                continue;
            ++result_.relaxations;
            const double t = from.time_s + leastTime;
            const double f = from.fuel_kg + leastFuel;
            const double value = from.value + leastWith(lambda_, leastTime, mostTime, leastFuel);
            if (!passes(t, f, value))
                continue;
            // A path arriving after the limit less the least time to go
            // cannot arrive in time: the span needs to hold no later ones.
            const double latest = std::max(t, std::min(from.latest_s + mostTime, T_s_ - rest_s));
            Label candidate{t, f, id, e, k, value, latest};
            for (int i = 0; i < kMultipliers; ++i)
                candidate.values[i] = from.values[i] + leastWith(kMultiplier[i] * lambda_, leastTime, mostTime, leastFuel);
            // The floor line at the arrival: a path leaving at τ on line(τ)
            // arrives at τ + d on line(τ + d) + slope·d, so the line keeps
            // its slope and rises by the least of fuel + slope·time.
            candidate.line = {from.line.slope, from.line.value + leastWith(from.line.slope, leastTime, mostTime, leastFuel)};
            offerPieces(w, candidate);
        }
    }

    /// With a curve to improve: the largest, over the limits from each one
    /// on, of (fuel found + λ·limit); a label whose line value at the
    /// arrival (fuel + reduced fuel to go + λ·time) reaches it at every
    /// limit it can meet cannot improve any.
    void prepareCurveCut()
    {
        const auto& limits = o_.curveLimits_s;
        curveSuffixMax_.assign(limits.size(), kInfinity);
        double running = -kInfinity;
        for (size_t i = limits.size(); i-- > 0;) {
            running = std::max(running, o_.curveUpper_kg[i] + lambda_ * limits[i]);
            curveSuffixMax_[i] = running;
        }
    }

    bool mayImproveCurve(double earliestArrival_s, double lineValue) const
    {
        if (curveSuffixMax_.empty() || o_.bound->reducedToGo.empty())
            return true;
        const auto& limits = o_.curveLimits_s;
        const auto it = std::lower_bound(limits.begin(), limits.end(), earliestArrival_s * (1.0 - 1e-12));
        if (it == limits.end())
            return false; // meets no limit of the curve
        return lineValue < curveSuffixMax_[static_cast<size_t>(it - limits.begin())];
    }

    /// The arrival's front is complete: its last label burns the least.
    void finish()
    {
        if (result_.front.empty())
            return;
        result_.found = true;
        const int best = static_cast<int>(labels_.size()) - 1;
        result_.fuel_kg = labels_[static_cast<size_t>(best)].fuel_kg;
        if (o_.lowerBound) {
            // Every path arriving in time is beaten by some label here in
            // time, fuel and value; it burns at least that label's fuel and
            // at least its value less λ·limit.
            double bound = kInfinity;
            for (size_t id = arrivalsFrom_; id < labels_.size(); ++id) {
                const Label& l = labels_[id];
                double least = std::max(l.fuel_kg, l.value - lambda_ * o_.timeLimit_s);
                if (spans()) {
                    for (int i = 0; i < kMultipliers; ++i)
                        least = std::max(least, l.values[i] - kMultiplier[i] * lambda_ * o_.timeLimit_s);
                    // The line at the span's ends, both in time (the buckets
                    // end at the limit).
                    least = std::max(least, std::min(lineAt(l, l.time_s), lineAt(l, l.latest_s)));
                }
                bound = std::min(bound, least);
            }
            result_.fuel_kg = bound;
        }
        result_.time_s = labels_[static_cast<size_t>(best)].time_s;
        for (int id = best; labels_[static_cast<size_t>(id)].parent >= 0; id = labels_[static_cast<size_t>(id)].parent)
            result_.path.push_back({labels_[static_cast<size_t>(id)].edge, labels_[static_cast<size_t>(id)].option});
        std::reverse(result_.path.begin(), result_.path.end());
    }

    const ArcCosts& costs_;
    const RouteGraph& graph_;
    const BucketSearchOptions& o_;
    const TimedToGo* toGo_ = nullptr; // o_.toGo unless empty
    const double T_s_;
    // The bound's multiplier λ: fuel per second saved at the limit.
    const double lambda_;
    // Upper-bound mode keeps, of the labels in one bucket, the one least in
    // fuel + this × time: with λ (the default) that is the one worth most to
    // the rest of the voyage; keeping the least fuel alone would keep the
    // latest and drift late stage by stage. On a sea that changes in time the
    // planner asks for a flatter slope, which found better routes there
    // (BucketSearchOptions::keepSlope_kg_per_s).
    const double keepSlope_;
    // Lower-bound mode on a sea that changes in time: how far the buckets are
    // shifted (bucketShift()); 0 otherwise.
    const double bucketShift_s_;
    const std::vector<double> earliest_s_;
    std::vector<NodeBuckets> nodes_;
    std::vector<Label> labels_;
    std::vector<double> dynamicTime_s_, dynamicFuel_kg_;
    std::vector<CostedRow> costed_; // lower-bound mode on a sea that changes in time: costedOver()
    std::vector<double> curveSuffixMax_;
    size_t arrivalsFrom_ = 0; // the first label of the node being swept
    BucketSearchResult result_;
};

} // namespace

std::vector<double> timedToGoMultipliers(double lambda)
{
    std::vector<double> m{lambda};
    for (double f : kMultiplier)
        m.push_back(f * lambda);
    return m;
}

std::vector<double> leastTimeFromSource(const ArcCosts& costs)
{
    const RouteGraph& g = costs.graph();
    std::vector<double> earliest(static_cast<size_t>(g.nodeCount()), kInfinity);
    earliest[static_cast<size_t>(g.source())] = 0.0;
    for (int v = 0; v < g.nodeCount(); ++v) {
        const double t0 = earliest[static_cast<size_t>(v)];
        if (t0 == kInfinity)
            continue;
        for (int e = g.outBegin(v); e < g.outEnd(v); ++e) {
            const double* row = costs.timeRow(e);
            const double fastest = *std::min_element(row, row + costs.options());
            double& w = earliest[static_cast<size_t>(g.edge(e).to)];
            w = std::min(w, t0 + fastest);
        }
    }
    return earliest;
}

BucketSearchResult bucketSearch(const ArcCosts& costs, const BucketSearchOptions& options)
{
    return BucketSearch(costs, options).run();
}

} // namespace passage::core
