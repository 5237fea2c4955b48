#pragma once

#include "search/ArcCosts.h"
#include "search/LagrangianBound.h"

#include <functional>
#include <vector>

namespace passage::core {

/// One label of the arrival's Pareto front: a way to arrive at `time_s`
/// burning `fuel_kg`, and no way arrives no later on less.
struct FrontPoint {
    double time_s = 0.0;
    double fuel_kg = 0.0;
};

/// Settings of one bucketSearch() run.
struct BucketSearchOptions {
    double timeLimit_s = 0.0;
    /// The width of a time bucket. At a node only the least-fuel label of
    /// each bucket is kept, and a bucket is dropped when an earlier one burns
    /// no more.
    double resolution_s = 360.0;
    /// false: each bucket keeps its least-fuel label with that label's own
    /// time, so every path found is a real one (an upper bound).
    /// true: each bucket keeps a label with the least time, the least fuel
    /// and the least fuel + λ·time (λ the bound's multiplier) of all that
    /// fell in it; that label dominates all of them, so the answer is a lower
    /// bound on the optimum over the graph: the least, over the arrival's
    /// labels, of the larger of their fuel and their fuel + λ·time less
    /// λ·limit. The second does not drift as merged times do. On a sea that
    /// changes in time a label also keeps the latest time merged, each leg
    /// is bounded over every departure of that span (ArcCosts::boundAll: its
    /// least time and fuel, and its most time, which the next span ends at),
    /// and a label covers another only when its span holds the other's. There the
    /// buckets are shifted so that the limit is the edge of one, and a
    /// candidate whose span crosses buckets' edges is cut into one piece per
    /// bucket, so no span is wider than a bucket. Labels there also carry the
    /// least fuel + m·λ·time for fifteen m from 0.25 to 8, and a floor line
    /// of their own slope (fuel ≥ a - b·time, the lower hull of the labels
    /// merged); a piece's fuel is raised to each value less its multiplier ×
    /// the piece's latest time and to the line at its ends (no path it holds
    /// burns less), and the answer takes the largest of these bounds too.
    bool lowerBound = false;
    /// Upper-bound mode: a bucket keeps the label least in fuel + this ×
    /// time (kg/s); 0 for the bound's multiplier λ.
    double keepSlope_kg_per_s = 0.0;
    /// Labels that cannot come under this fuel (the bound's fuel to go added)
    /// are dropped; kInfinity for none.
    double prune_kg = kInfinity;
    /// Required: its least time to go (always) and its fuel-to-go envelope
    /// (when `useFuelBound`).
    const LagrangianBound* bound = nullptr;
    bool useFuelBound = true;
    /// On a sea that changes in time, optional: a fuel to go by the time a
    /// node is left, whose multipliers are timedToGoMultipliers(the bound's
    /// λ). A label that cannot come under prune_kg by it is dropped as well.
    const TimedToGo* toGo = nullptr;
    /// For a fuel–ETA curve: time limits (ascending) and the fuel a route
    /// already found burns at each. A label is dropped when, at every limit
    /// it can still meet, the bound's line (its multiplier λ) shows it cannot
    /// come under that fuel. Empty for none.
    std::vector<double> curveLimits_s;
    std::vector<double> curveUpper_kg;
    /// Called every 64 nodes (every node on a sea that changes in time);
    /// return false to cancel.
    std::function<bool()> keepGoing;
};

struct BucketSearchResult {
    bool found = false;          ///< some label reached the arrival in time under prune_kg
    bool cancelled = false;
    double fuel_kg = kInfinity;  ///< the least at the arrival within the time limit
    double time_s = kInfinity;
    std::vector<PathStep> path;  ///< of that label (upper-bound mode: a real path)
    /// The arrival's front, time ascending and fuel descending, for the fuel
    /// against arrival-time curve.
    std::vector<FrontPoint> front;
    long long labels = 0;        ///< labels kept and expanded
    long long relaxations = 0;   ///< edge options tried
    /// On a sea that changes in time: the leg pieces whose sea was read for
    /// a departure time (every option of a leg shares one reading), the work
    /// a label costs there.
    long long piecesCosted = 0;
    /// Lower-bound mode on a sea that changes in time: per node, the hull of
    /// the spans of the labels offered there (kInfinity and -kInfinity where
    /// none was); empty otherwise. Every path that arrives in time burning
    /// less than prune_kg passes each node of its way within it: some label
    /// holds it at every node (a leg carries a span to one that holds every
    /// arrival from it, bounded by the leg's most time, a label is
    /// dominated only by one whose span holds its own), unless a bound drops
    /// it, and the bounds drop only paths that cannot come under prune_kg
    /// (the bound's table bounds every departure time of a leg).
    std::vector<double> windowFrom_s, windowTo_s;
};

/// Time-limited least-fuel path by dynamic programming over (node, arrival
/// time bucket) in the stage order of the graph: every node's labels are
/// final once the stage before it is done, so each is expanded once, and
/// the work grows with edges × options × the buckets a node's labels occupy
/// (few, once the bound and `prune_kg` have cut those that cannot win).
/// Paired, the two modes bracket the optimum: see StrategySolver.
BucketSearchResult bucketSearch(const ArcCosts& costs, const BucketSearchOptions& options);

/// The multipliers a TimedToGo for bucketSearch() is built with: λ, then
/// the lower-bound labels' others (multiples of λ), in their order.
std::vector<double> timedToGoMultipliers(double lambda);

/// The least time from the departure to each node on the costs' table (a
/// lower bound on the real time when the table is optimistic).
std::vector<double> leastTimeFromSource(const ArcCosts& costs);

} // namespace passage::core
