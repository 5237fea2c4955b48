#pragma once

#include "search/RouteGraph.h"
#include "search/TimedToGo.h"

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace passage::core {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The weights of a RouteGraph for one strategy: every edge has `options()`
/// ways to be sailed (rpm levels, or one fixed speed), each with a time and
/// a fuel. Topology stays in RouteGraph; weather changes only these.
///
/// With a static sea the table is the exact cost. With a sea that changes in
/// time, evaluate() computes the cost at the departure time and the table
/// holds optimistic values for bounds and heuristics: the least time and the
/// least fuel of any departure time a ship can leave at, each span of them
/// bounded as a whole (SpanEvaluator), so no time between samples is missed.
class ArcCosts {
public:
    using Evaluator = std::function<LegOutcome(const LegGeometry&, int option, double departure_s)>;
    /// Every option of an edge at one departure time, into perOption[0..options).
    /// Optional: with a sea that changes in time, the options share the
    /// weather look-ups (see LegModel::atRpsLevels).
    using BatchEvaluator = std::function<void(const LegGeometry&, double departure_s, LegOutcome* perOption)>;
    /// Bounds on every option of an edge over all departures in [from_s, to_s]
    /// (LegModel::boundsAtRpsLevels), into perOption[0..options). Required on
    /// a sea that changes in time: the optimistic tables and the lower-bound
    /// searches are built on it, so that they bound every departure time and
    /// not only the ones sampled.
    using SpanEvaluator = std::function<void(const LegGeometry&, double from_s, double to_s, LegBounds* perOption)>;

    /// `boundTimes_s`: with `timeDependent`, the times that cut the
    /// departures into spans for the optimistic table, each leg taking its
    /// least over the spans between consecutive times (`spans` bounds each);
    /// with one time, the table is the cost at that time only (a start that
    /// restrictToWindows replaces). Ignored otherwise. Evaluation is spread
    /// over `threads` threads.
    /// `keepGoing`, when given, is asked every few dozen edges (from any of
    /// the threads); once it returns false the table is left unfinished and
    /// cancelled() is true.
    ArcCosts(const RouteGraph& graph, int options, Evaluator evaluator, bool timeDependent,
             const std::vector<double>& boundTimes_s = {}, int threads = 1, BatchEvaluator batch = nullptr,
             const std::function<bool()>& keepGoing = nullptr, SpanEvaluator spans = nullptr);

    bool cancelled() const { return cancelled_.load(); }

    int options() const { return options_; }
    bool timeDependent() const { return timeDependent_; }
    /// Table values; kInfinity when the option cannot sail the edge.
    double tableTime_s(int edge, int option) const { return time_[slot(edge, option)]; }
    double tableFuel_kg(int edge, int option) const { return fuel_[slot(edge, option)]; }
    /// The table rows of an edge (options() values each), for tight loops.
    const double* timeRow(int edge) const { return time_.get() + slot(edge, 0); }
    const double* fuelRow(int edge) const { return fuel_.get() + slot(edge, 0); }
    /// With a sea that changes in time: recompute the optimistic table of
    /// each edge over only the times at which a ship can leave its first
    /// node, [earliest_s, latest_s] of that node, cut at `boundTimes_s` into
    /// spans, each bounded as a whole (SpanEvaluator). The table becomes a
    /// much tighter bound, since a leg met on day 3 no longer borrows the
    /// calm of day 9. Edges whose node cannot be left in time become
    /// kInfinity.
    /// `keepGoing`, when given, is asked as in the constructor; once it
    /// returns false the table is left unfinished and cancelled() is true.
    /// With `toGo` (its `lambdas` and `limit_s` set), the same bounds of the
    /// same spans also fill its fuel to go by departure span (TimedToGo):
    /// the nodes are then taken stage by stage from the arrival, no sea read
    /// twice.
    void restrictToWindows(const std::vector<double>& earliest_s, const std::vector<double>& latest_s,
                           const std::vector<double>& boundTimes_s, int threads = 1,
                           const std::function<bool()>& keepGoing = nullptr, TimedToGo* toGo = nullptr);
    /// restrictToWindows() for the edges [firstEdge, endEdge) only, the rest
    /// left as they are: a table filled stage by stage, each stage's windows
    /// known once the stage before is (StrategySolver's fastest table).
    void restrictEdgesToWindows(int firstEdge, int endEdge, const std::vector<double>& earliest_s,
                                const std::vector<double>& latest_s, const std::vector<double>& boundTimes_s,
                                int threads = 1);
    /// A copy with its own table, to restrict to narrower windows while this
    /// one's still bounds every path (StrategySolver's rounds).
    std::unique_ptr<ArcCosts> clone() const;
    /// The cost departing at `departure_s`; false when infeasible.
    bool evaluate(int edge, int option, double departure_s, double& time_s, double& fuel_kg) const;
    /// Every option of an edge departing at `departure_s`: time_s[o] and
    /// fuel_kg[o], kInfinity where the option cannot sail it.
    void evaluateAll(int edge, double departure_s, double* time_s, double* fuel_kg) const;
    /// Bounds on every option of an edge over departures in [from_s, to_s]
    /// (a sea that changes in time; SpanEvaluator): leastTime_s[o],
    /// mostTime_s[o] and leastFuel_kg[o], kInfinity where no departure of
    /// the span can sail the option.
    void boundAll(int edge, double from_s, double to_s, double* leastTime_s, double* mostTime_s,
                  double* leastFuel_kg) const;
    /// Full details (for the result's legs).
    LegOutcome outcome(int edge, int option, double departure_s) const;

    const RouteGraph& graph() const { return *graph_; }

private:
    ArcCosts(const ArcCosts& other);
    ArcCosts& operator=(const ArcCosts&) = delete;
    /// Whether a worker at `edge` (its `step`-th from `first`) stops: every
    /// 32nd edge asks `keepGoing`.
    bool stopAt(int edge, int first, int step, const std::function<bool()>& keepGoing);
    /// restrictToWindows() over the edges [firstEdge, endEdge).
    void restrictRange(int firstEdge, int endEdge, const std::vector<double>& earliest_s,
                       const std::vector<double>& latest_s, const std::vector<double>& boundTimes_s, int threads,
                       const std::function<bool()>& keepGoing);
    /// restrictToWindows() with a TimedToGo to fill.
    void restrictWithToGo(const std::vector<double>& earliest_s, const std::vector<double>& latest_s,
                          const std::vector<double>& cuts_s, int threads, const std::function<bool()>& keepGoing,
                          TimedToGo& toGo);
    /// The least time and fuel of each option of an edge over [from_s, to_s]
    /// cut at `cuts` (ascending), into bestT/bestF (already set).
    void leastOverSpans(int edge, double from_s, double to_s, const std::vector<double>& cuts, double* bestT,
                        double* bestF, std::vector<LegBounds>& scratch) const;
    size_t slot(int edge, int option) const { return static_cast<size_t>(edge) * static_cast<size_t>(options_) + static_cast<size_t>(option); }

    const RouteGraph* graph_;
    int options_;
    Evaluator evaluator_;
    BatchEvaluator batch_;
    SpanEvaluator spans_;
    bool timeDependent_;
    std::atomic<bool> cancelled_{false};
    std::unique_ptr<double[]> time_;
    std::unique_ptr<double[]> fuel_;
};

/// A path through the graph: the edges taken and the option of each.
struct PathStep {
    int edge = 0;
    int option = 0;
};

} // namespace passage::core
