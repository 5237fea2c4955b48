#pragma once

#include "environment/Environment.h"
#include "ship/ShipModel.h"
#include "ship/SpeedLoss.h"
#include "sailing/SailingSettings.h"

#include <limits>
#include <vector>

namespace passage::core {

/// One piece of a leg where the sea is sampled (SeaSampling).
struct LegSample {
    /// Where the sea of the piece is looked up: the piece's midpoint, or
    /// with SeaReading::Stage the midpoint of its stage part.
    LatLon midpoint;
    double distance_m = 0.0;
    double course_deg = 0.0;   ///< track direction at the piece's own midpoint, true
    double sinCourse = 0.0;    ///< of course_deg: every rpm level and time splits the current with it
    double cosCourse = 1.0;
};

/// The geometry of a leg between two grid nodes.
struct LegGeometry {
    LatLon from;
    LatLon to;
    double distance_m = 0.0;
    double course_deg = 0.0;   ///< initial true course
    std::vector<LegSample> samples;
};

/// `samplesPerLeg` pieces of equal length, each at its midpoint.
LegGeometry makeLegGeometry(const LatLon& from, const LatLon& to, int samplesPerLeg);
/// SeaReading::Distance: ⌈length / spacing⌉ pieces (at least
/// minPiecesPerLeg). SeaReading::Stage: one piece, which is what a grid leg
/// from one stage line to the next is.
LegGeometry makeLegGeometry(const LatLon& from, const LatLon& to, const SeaSampling& sampling);
/// The pieces of a leg between fractions t0 < t1 of its geodesic, each at
/// `seaAt` (the piece's own midpoint when null).
LegSample legPiece(const LatLon& from, const LatLon& to, double length_m, double t0, double t1,
                   const LatLon* seaAt = nullptr);

/// What a leg costs when sailed one way, with the details a user sees.
struct LegOutcome {
    bool feasible = false;
    double time_s = 0.0;
    double fuel_kg = 0.0;
    double energy_J = 0.0;
    double rps = 0.0;               ///< time-weighted mean over the samples
    double speedThroughWater_mps = 0.0;
    double speedOverGround_mps = 0.0; ///< distance / time
    double beaufort = 0.0;          ///< the highest met on the leg
    /// The highest significant wave height met; NaN when no sample has one.
    double waveHeight_m = kNaN;
    /// Time-weighted mean over the samples whose data give one; NaN when none does.
    double wavePeriod_s = kNaN;
    double weatherAngle_deg = 0.0;
    double current_mps = 0.0;
    double currentAlong_mps = 0.0;
};

/// Bounds on what a leg costs when left at any time of a span of departure
/// times (LegModel::boundsAtRpsLevels): no such departure sails it faster
/// than leastTime_s, slower than mostTime_s, or on less fuel than
/// leastFuel_kg. Built from the sea's range over the times the ship can be
/// at each piece, not from samples.
struct LegBounds {
    bool feasible = false;  ///< false: no departure of the span can sail it
    double leastTime_s = std::numeric_limits<double>::infinity();
    /// Of the departures that can sail it; infinite when nothing bounds it.
    double mostTime_s = std::numeric_limits<double>::infinity();
    double leastFuel_kg = std::numeric_limits<double>::infinity();
};

/// The physics of sailing a leg: speed loss (Kwon), current, propeller
/// power and fuel, per model.md §2-4. Immutable; thread-safe.
class LegModel {
public:
    LegModel(const LegModelSettings& settings, EnvironmentPtr environment);

    /// Sail the leg at a fixed propeller speed (fixed-rpm and variable-rpm).
    LegOutcome atRps(const LegGeometry& leg, double rps, double departure_s) const;
    /// atRps for `count` propeller speeds at once, into out[0..count), with
    /// the same results bit for bit. In a static sea every sample is looked
    /// up once for all levels; in a sea that changes in time each sample's
    /// place is found once (Environment::atTimes) and read at every level's
    /// own time there: with forecast files the look-up costs more than the
    /// ship's physics.
    void atRpsLevels(const LegGeometry& leg, const double* rps, int count, double departure_s, LegOutcome* out) const;
    /// Hold a speed over ground (fixed-speed): each piece's rpm is the one
    /// that makes good `speedOverGround_mps` after weather and current.
    /// Where that rpm is outside the limits, the piece is sailed at the
    /// limit (voyage setting fixed_speed_at_rpm_limit = "clamp") or the leg
    /// is infeasible ("infeasible").
    LegOutcome atSpeedOverGround(const LegGeometry& leg, double speedOverGround_mps, double departure_s) const;

    /// Bounds on atRps() for every departure time in [from_s, to_s], each
    /// of `count` levels into out[i]. Piece by piece, a level reaches the
    /// piece within [from_s + least time so far, to_s + most time so far],
    /// and the sea's range over those times (Environment::rangeOver) bounds
    /// the piece: the least loss and the most favourable current give its
    /// least time and (as power falls with speed through water at a fixed
    /// rpm, K_Q falling with J) its least power; the worst that the limits
    /// still allow gives its most time. Exact for an instant.
    void boundsAtRpsLevels(const LegGeometry& leg, const double* rps, int count, double from_s, double to_s,
                           LegBounds* out) const;
    /// Bounds on atSpeedOverGround() likewise. The rpm that holds the speed
    /// is at least the one that holds it in the most favourable sea of the
    /// range (speed over ground rises with rpm, as atSpeedOverGround
    /// assumes), and the power is bounded from it.
    LegBounds boundsAtSpeedOverGround(const LegGeometry& leg, double speedOverGround_mps, double from_s,
                                      double to_s) const;

    /// Speed made good along the track for a speed through water and a
    /// current split into along/across-track parts (model.md §4). NaN when
    /// the ship cannot hold the track or makes no headway.
    double speedMadeGood(double speedThroughWater_mps, double currentAlong_mps, double currentAcross_mps) const;

    /// The angle between heading and weather for a track course and the
    /// conditions met (0 head … 180 following).
    double weatherAngle(double course_deg, const Conditions& c) const;

    /// Which of the voyage's hard limits (SeaLimits) the conditions break:
    /// bit 1 Beaufort, bit 2 wave height; 0 when none. A missing wave
    /// height (NaN) breaks no limit: the data cannot say.
    int limitsBroken(const Conditions& c) const;

    const ShipModel& ship() const { return ship_; }
    const SpeedLossModel& speedLoss() const { return loss_; }
    const EnvironmentPtr& environment() const { return environment_; }
    double rpsMin() const { return rpsMin_; }
    double rpsMax() const { return rpsMax_; }

    /// One sample piece of a leg as sailed at a given rpm: what LegSum adds up.
    struct Piece {
        bool feasible = false;
        double sog_mps = 0.0;
        double stw_mps = 0.0;
        double power_W = 0.0;
        double bn = 0.0;
        double waveHeight_m = kNaN;
        double wavePeriod_s = kNaN;
        double angle_deg = 0.0;
        double current_mps = 0.0;
        double currentAlong_mps = 0.0;
    };

private:
    /// One piece at a fixed rpm over a range of seas (pieceBounds).
    struct PieceBounds {
        bool feasible = false;     ///< false: no sea of the range sails it
        double sogMost_mps = 0.0;
        double sogLeast_mps = 0.0; ///< ≤ 0: nothing bounds it from below
        double stwMost_mps = 0.0;
        double stwLeast_mps = 0.0;
        double powerLeast_W = 0.0;
    };
    /// What a range of seas gives a piece whatever the rpm: the least and
    /// most of Kwon's sea factor μ·C_form within the limits, and the
    /// current's parts on the piece's course.
    struct SeaBounds {
        bool sailable = false; ///< false: no sea of the range is within the limits
        double factorLeast = 0.0, factorMost = 0.0;
        double alongLeast = 0.0, alongMost = 0.0, acrossLeast = 0.0, acrossMost = 0.0;
        double currentMost = 0.0;
    };
    SeaBounds seaBounds(const LegSample& s, const SeaRange& r) const;
    /// Kwon's α (paper Table 1) at a calm-water speed: its Froude number.
    double alphaAt(double calmSpeed_mps) const;
    /// A piece at `rps` (calm-water speed `calm`, Kwon's α there) over those seas.
    PieceBounds pieceBounds(const SeaBounds& sea, double rps, double calm, double alpha) const;
    /// The weather angles (0 head … 180 following) a range's bearings give on a course.
    void angleRange(double course_deg, const SeaRange& r, double& least_deg, double& most_deg) const;
    /// Along-track current, and the size of the across-track part, over a range's box.
    static void currentParts(const LegSample& s, const SeaRange& r, double& alongLeast, double& alongMost,
                             double& acrossLeast, double& acrossMost);
    Piece pieceAtRps(const LegSample& s, const Conditions& c, double rps) const;
    /// The rps holding `target_mps` over ground on a piece (at a limit when
    /// clamped), searched near `guess` first when it is > 0; false when none.
    bool rpsHolding(const LegSample& s, const Conditions& c, double target_mps, double guess, double& n, Piece& pm) const;
    /// The first `givenCount` pieces in the seas `given`, the rest looked up.
    LegOutcome atRpsGiven(const LegGeometry& leg, double rps, double departure_s, const Conditions* given,
                          size_t givenCount) const;
    double fuelForEnergy_kg(double energy_J) const;

    ShipModel ship_;
    SpeedLossModel loss_;
    KwonFactorRange lossRange_;
    EnvironmentPtr environment_;
    WeatherDirection direction_;
    CurrentModel currentModel_;
    PowerModel powerModel_;
    double sfoc_g_per_kWh_;
    double rpsMin_;
    double rpsMax_;
    bool clampAtRpmLimit_;
    SeaLimits limits_;
};

} // namespace passage::core
