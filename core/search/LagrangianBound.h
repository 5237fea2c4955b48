#pragma once

#include "search/ArcCosts.h"

#include <functional>
#include <vector>

namespace passage::core {

/// Lower bound on the least fuel of a time-limited path by Lagrangian
/// relaxation: for a multiplier λ ≥ 0 the cheapest path under fuel + λ·time
/// gives L(λ) = min(fuel + λ·time) − λ·T ≤ optimum; λ is bisected on the
/// subgradient (the relaxed path's time minus T). The relaxed paths that
/// meet the limit are feasible, and the best of them is an upper bound.
///
/// Computed on ArcCosts' table, so with a sea that changes in time it is a
/// bound of the optimistic relaxation (still a lower bound).
struct LagrangianBound {
    bool timeFeasible = false;       ///< the least-time path meets the limit
    bool cancelled = false;          ///< keepGoing said stop; the fields are incomplete
    double leastTime_s = kInfinity;  ///< of the least-time path
    double lambda = 0.0;             ///< the multiplier of the best bound
    double lowerBound_kg = kInfinity;
    double upperBound_kg = kInfinity;    ///< kInfinity when no relaxed path met the limit
    double upperBoundTime_s = kInfinity;
    std::vector<PathStep> upperBoundPath;
    std::vector<double> leastTimeToGo_s;     ///< per node
    std::vector<double> leastFuelToGo_kg;    ///< per node, time ignored
    std::vector<double> reducedToGo;         ///< per node: min fuel + λ·time to go, at `lambda`
    /// The bound on the fuel to go as a function of the time left is the
    /// upper envelope of lines (min fuel + λ·time to go) − λ·timeLeft, one
    /// per multiplier tried; per node it is kept as its pieces: on
    /// [start_s, next start) the line c − λ·timeLeft is the largest.
    struct Piece {
        double start_s;
        double c;
        double lambda;
    };
    std::vector<int> envelopeBegin;   ///< per node + 1, into envelope
    std::vector<Piece> envelope;

    /// A lower bound on the fuel still to burn from `node` with `timeLeft_s`.
    double fuelToGoBound(int node, double timeLeft_s) const
    {
        const Piece* first = envelope.data() + envelopeBegin[static_cast<size_t>(node)];
        const Piece* last = envelope.data() + envelopeBegin[static_cast<size_t>(node) + 1];
        double best = leastFuelToGo_kg[static_cast<size_t>(node)];
        if (first == last)
            return best;
        // The last piece starting at or before timeLeft_s.
        const Piece* lo = first;
        const Piece* hi = last;
        while (hi - lo > 1) {
            const Piece* mid = lo + (hi - lo) / 2;
            if (mid->start_s <= timeLeft_s)
                lo = mid;
            else
                hi = mid;
        }
        const double b = lo->c - lo->lambda * timeLeft_s;
        return b > best ? b : best;
    }
};

/// The cheapest path under fuel + λ·time over the costs' table: its value
/// min(fuel + λ·time) from the departure, and the path's own time and fuel.
/// For every time limit T, `reduced_kg − λ·T` is a lower bound on the least
/// fuel arriving within T (the Lagrangian bound at λ).
struct RelaxedPath {
    double lambda = 0.0;
    double reduced_kg = kInfinity;
    double time_s = kInfinity;
    double fuel_kg = kInfinity;
    std::vector<PathStep> path;
};
RelaxedPath relaxAt(const ArcCosts& costs, double lambda);

/// Sets a bound's multiplier to `lambda` and its reduced fuel to go
/// (reducedToGo) to that multiplier's over the costs' table, so that searches
/// pruned on it share a multiplier chosen elsewhere (a TimedToGo's). Its
/// envelope and lowerBound_kg stay as they were: they hold for any.
void pinMultiplier(LagrangianBound& bound, const ArcCosts& costs, double lambda);

/// `keepGoing`, when given, is asked before every relaxation; when it
/// returns false the bound stops where it is and `cancelled` is set.
LagrangianBound computeLagrangianBound(const ArcCosts& costs, double timeLimit_s, int iterations = 50,
                                       const std::function<bool()>& keepGoing = nullptr);

} // namespace passage::core
