#pragma once

#include "environment/Environment.h"
#include "routefiles/Route.h"
#include "strategy/Strategy.h"

#include <string>

namespace passage::core {

/// The engine order a strategy holds along a leg, which a merged leg must
/// keep: rpm for fixed-rpm and variable-rpm plans; speed for fixed-speed
/// plans, whose rpm moves with the weather to hold the speed.
enum class HeldQuantity { Rpm, Speed };

/// When consecutive legs may be merged into one for the bridge.
struct ReductionSettings {
    HeldQuantity held = HeldQuantity::Rpm;
    /// Each merged leg's initial course must agree with the course of the
    /// merged geodesic at that point within this.
    double courseTolerance_deg = 2.0;
    /// Each merged leg's rpm must agree with the first merged leg's rpm within
    /// this (legs without rpm merge only with legs without rpm).
    double rpmTolerance = 0.5;
    /// With HeldQuantity::Speed: each merged leg's speed over ground must
    /// agree with the first merged leg's within this.
    double speedTolerance_kn = 0.2;
    /// A dropped waypoint must lie within this of the point at the same
    /// along-track fraction of the merged geodesic (bounds cross-track and
    /// along-track error together, so ETAs at dropped points stay close).
    double maxDeviation_nm = 1.0;
    /// Longest merged leg; 0 = no limit. ECDIS route checks often want
    /// waypoints at least every few hundred miles on ocean passages.
    double maxLegLength_nm = 0.0;
};

/// The held quantity of a strategy: Speed for those that hold a speed
/// (fixed-speed, great-circle-fixed-speed), Rpm otherwise.
HeldQuantity heldQuantityOf(Strategy strategy);

/// A route with the same first and last waypoints and fewer in between:
/// runs of legs that keep course and rpm (or speed) within the tolerances become one
/// geodesic leg. A merged leg carries the sum of its legs' fuel, their
/// duration-weighted mean rpm, speed through water and power, the speed over
/// ground that covers its geodesic length in their summed time (so an ECDIS
/// recomputing ETAs from speed and distance gets the plan's ETAs), and the
/// lowest and highest speed met. Kept waypoints keep their ETAs.
Route reduceWaypoints(const Route& route, const ReductionSettings& settings = {});

struct StrategyResult;
struct Voyage;

/// What a bridge route is held to: the plan's voyage and sea, through which
/// it is sailed exactly as `passage-cli evaluate` sails it (evaluateRoute).
struct BridgeCheck {
    const Voyage* voyage = nullptr;
    EnvironmentPtr environment;
    /// The reduced route's fuel must stay within this of the plan's.
    double fuelTolerance_pct = 0.1;
};

/// The plan's route `full` reduced for a bridge, held to the evaluation:
/// reduceWaypoints at `settings`, then at tolerances halved (four times),
/// and the first whose route, sailed as `evaluate` will sail it (fixed-rpm
/// at the plan's rpm, fixed-speed at its speed, variable-rpm within the
/// voyage's time limit), burns within fuelTolerance_pct of `planned` and
/// arrives within the time limit is kept; when none is, no waypoint is
/// removed. The kept route carries the evaluation's per-leg rpm, speeds,
/// power, fuel and ETAs: those that make it arrive when the plan says.
Route reduceForBridge(const Route& full, const StrategyResult& planned, const ReductionSettings& settings,
                      const BridgeCheck& check);

} // namespace passage::core
