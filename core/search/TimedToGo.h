#pragma once

#include <cstddef>
#include <vector>

namespace passage::core {

/// On a sea that changes in time: a bound on the fuel still to burn from a
/// node that depends on when the node is left, for several multipliers λ_k.
///
/// The departures from a node are cut into spans at `cuts_s` (within the
/// node's window of times, ArcCosts::restrictToWindows). For span j of node
/// v, reduced(v, k, j) is at most fuel + λ_k·time of every way from v,
/// leaving within the span, to the arrival in time: a backward dynamic
/// programme in which each leg is bounded over the span as a whole (its least
/// fuel and least time) and arrives within [span start + least time, span end
/// + most time], where the best span of the next node is taken. So a path
/// that has burnt F1 in τ1 to reach v within span j burns at least
/// (F1 + λ_k·τ1) + reduced(v, k, j) − λ_k·T in all, T the limit.
///
/// Unlike LagrangianBound's fuel to go, which takes every leg at the best
/// time of its node's window (hours wide in the middle of a voyage), each leg
/// here is met in the sea of the hour the ship can be on it.
///
/// It holds only for paths that pass every node within its window; the
/// windows StrategySolver narrows to hold every path that can still beat the
/// route found, so pruning on it against that route is sound. A node left
/// outside its window has no bound here (infinite): no such path can win.
struct TimedToGo {
    std::vector<double> cuts_s;     ///< ascending; span j is [cuts_s[j], cuts_s[j + 1]] (setCuts)
    double step_s = 0.0;            ///< the cuts' spacing when even, else 0
    std::vector<double> lambdas;    ///< the multipliers λ_k (kg/s)
    /// Set before filling: each span of the sea's cuts is divided into this
    /// many states, so that a state is narrower than the span its legs are
    /// bounded over (see ArcCosts::restrictToWindows).
    int subdivisions = 1;
    int target = -1;
    double limit_s = 0.0;
    /// Per node: the first span index and the number of spans (0: none).
    std::vector<int> firstSpan, spanCount;
    /// Per node: where its values start; value (k, j) is at
    /// offset[v] + (j − firstSpan[v]) × lambdas.size() + k.
    std::vector<size_t> offset;
    std::vector<double> reduced;

    bool empty() const { return reduced.empty(); }

    /// Sets the cuts, and whether they are evenly spaced (then spanAt() is
    /// a division rather than a search).
    void setCuts(std::vector<double> cuts);

    /// The span index holding time t: the last cut at or before it (0 before
    /// the first).
    int spanAt(double t_s) const;

    /// The least of reduced(node, k, ·) over the node's spans that meet
    /// [from_s, to_s], into out[k] for every k; kInfinity where none does.
    /// At the target: 0 when from_s is within the limit.
    void leastOver(int node, double from_s, double to_s, double* out) const;
};

} // namespace passage::core
