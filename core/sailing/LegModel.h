#pragma once

#include "environment/Environment.h"
#include "ship/ShipModel.h"
#include "ship/SpeedLoss.h"
#include "sailing/SailingSettings.h"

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
