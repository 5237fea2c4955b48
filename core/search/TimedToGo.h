#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace passage::core {

/// On a sea that changes in time: a bound on the fuel still to burn from a
/// node that depends on when the node is left, for several multipliers λ_k.
///
/// The departures from a node are cut into states at `cuts_s`, within the
/// node's window of times (ArcCosts::restrictToWindows fills it): the spans
/// the sea is bounded over, each divided into `subdivisions`. For state j of
/// node v, reduced(v, k, j) is at most fuel + λ_k·time of every way from v,
/// leaving within the state, to the arrival in time. It is a backward
/// dynamic programme: each leg takes its bounds over the sea's span that
/// holds the state (its least fuel, least and most time) and arrives within
/// [state start + least time, state end + most time], where the best state
/// of the next node is taken. So a path that has burnt F1 in τ1 to reach v
/// within state j burns at least (F1 + λ_k·τ1) + reduced(v, k, j) − λ_k·T
/// in all, T the limit. Time is charged by each leg's least time, so a
/// state's width only lets the relaxed route pick its sea a little later
/// than it could be there, never gain time.
///
/// Unlike LagrangianBound's fuel to go, which takes every leg at the best
/// time of its node's window (hours wide in the middle of a voyage), each leg
/// here is bounded over the few minutes in which the ship can leave on it.
///
/// It holds only for paths that pass every node within its window; the
/// windows StrategySolver narrows to hold every path that can still beat the
/// route found, so pruning on it against that route is sound. A node left
/// outside its window has no bound here (infinite): no such path can win.
struct TimedToGo {
    std::vector<double> cuts_s;     ///< ascending; state j is [cuts_s[j], cuts_s[j + 1]] (setCuts)
    double step_s = 0.0;            ///< the cuts' spacing when even, else 0
    std::vector<double> lambdas;    ///< the multipliers λ_k (kg/s)
    /// Set before filling: each span of the sea's cuts is divided into this
    /// many states, so that a state is narrower than the span its legs are
    /// bounded over.
    int subdivisions = 1;
    int target = -1;
    double limit_s = 0.0;
    /// Per node: its first state and its number of states (0: none).
    std::vector<int> firstSpan, spanCount;
    /// Per node: where its values start; value (k, j) is at
    /// offset[v] + (j − firstSpan[v]) × lambdas.size() + k.
    std::vector<size_t> offset;
    /// Stored as floats over a base per node and multiplier (`base`, at
    /// base[v × lambdas.size() + k]), rounded down (floorFloat): half the
    /// memory of doubles, as 30-second states over windows of hours are
    /// millions at 40 nodes a side. The differences are kilograms to tonnes,
    /// so the rounding is below a gram where the values themselves (fuel +
    /// λ_k × days) would lose a kilogram at every stage.
    std::vector<float> reduced;
    std::vector<double> base;

    bool empty() const { return reduced.empty(); }

    /// The largest float no greater than x (so a bound stays a bound).
    static float floorFloat(double x)
    {
        float f = static_cast<float>(x);
        if (static_cast<double>(f) > x)
            f = std::nextafter(f, -std::numeric_limits<float>::infinity());
        return f;
    }

    /// Sets the cuts, and whether they are evenly spaced (then spanAt() is
    /// a division rather than a search).
    void setCuts(std::vector<double> cuts);

    /// The state holding time t: the last cut at or before it (0 before the
    /// first).
    int spanAt(double t_s) const;

    /// The node's states that meet [from_s, to_s], as lo..hi counted from
    /// its first: false when there are none, `out` (lambdas.size() values)
    /// then holding the answer, 0 at the target when from_s is within the
    /// limit and kInfinity otherwise; true with `out` set to kInfinity, for
    /// the caller's least over those states and the node's base.
    bool statesOver(int node, double from_s, double to_s, double* out, int& lo, int& hi) const;

    /// The least of reduced(node, k, ·) over the node's states that meet
    /// [from_s, to_s], into out[k] for every k; kInfinity where none does.
    /// At the target: 0 when from_s is within the limit.
    void leastOver(int node, double from_s, double to_s, double* out) const;
};

} // namespace passage::core
