#pragma once

#include "environment/Environment.h"
#include "geo/LatLon.h"
#include "strategy/Strategy.h"

#include <string>
#include <vector>

namespace passage::core {

/// One leg of a planned route, as sailed.
struct Leg {
    LatLon from;
    LatLon to;
    double start_h = 0.0;            ///< hours after departure
    double duration_h = 0.0;
    double distance_nm = 0.0;
    double course_deg = 0.0;         ///< initial true course of the leg
    double rpm = 0.0;
    double stw_kn = 0.0;             ///< speed through water
    double sog_kn = 0.0;             ///< speed over ground (made good along the track)
    double power_kw = 0.0;
    double fuel_t = 0.0;
    double beaufort = 0.0;
    double waveHeight_m = kNaN;      ///< highest significant wave height met; NaN: no sample has one
    double wavePeriod_s = kNaN;      ///< time-weighted mean over the sample points that have one; NaN: none has
    double weatherAngle_deg = 0.0;   ///< 0 = head sea, 180 = following
    double current_mps = 0.0;        ///< current speed at the leg's sample point
    double currentAlong_mps = 0.0;   ///< current component along the track
    bool outsideMethodRange = false; ///< BN > 6: Kwon's method extrapolated
};

/// Where one of the voyage's hard limits (SeaLimits) closes legs of the
/// grid: for the plan's notes, its JSON and the map. The spans are of the
/// closed legs only; NaN (stages -1) when no leg is closed.
struct LimitReport {
    std::string limit;              ///< the voyage key: "max_beaufort", "max_wave_height_m"
    double value = kNaN;            ///< the limit, in `unit`
    std::string unit;               ///< "BN", "m"
    /// False when the sea gives nothing to hold against the limit (no wave
    /// height in the data): it then closes nothing.
    bool dataPresent = true;
    int legs = 0;                   ///< legs of the grid
    int legsClosed = 0;             ///< at some time checked (static sea: at all times)
    int legsClosedAlways = 0;       ///< at every time checked
    int stages = 0;                 ///< of the grid: stage 0 is the departure, `stages` the arrival
    /// The closed legs lie between these stages, and as far from the
    /// departure along the great circle (the stages cut it in equal parts).
    int stageFrom = -1;
    int stageTo = -1;
    double distanceFrom_nm = kNaN;
    double distanceTo_nm = kNaN;
    /// The span of the closed legs' midpoints. Longitudes are in [-180, 180)
    /// and the span runs eastwards from west to east, so west > east means
    /// it crosses 180° (as a GeoJSON bbox does); it is the narrowest such span.
    double southLat_deg = kNaN;
    double northLat_deg = kNaN;
    double westLon_deg = kNaN;
    double eastLon_deg = kNaN;
    /// Time-dependent seas only: the first and the last of the times checked
    /// (hours after departure, every `checkStep_h`) at which a leg is closed.
    double fromHours = kNaN;
    double toHours = kNaN;
    double checkStep_h = kNaN;      ///< NaN for a static sea (checked once)
};

/// One point of a strategy's fuel against arrival-time curve: the least fuel
/// of any route and engine setting of the grid arriving within
/// `timeLimit_h`, and when that route arrives (at or before the limit).
struct EtaPoint {
    double timeLimit_h = kNaN;
    double fuel_t = kNaN;
    double eta_h = kNaN;
    /// No route of the grid arriving within the limit burns less.
    double lowerBound_t = kNaN;
};

/// One strategy's answer.
struct StrategyResult {
    Strategy strategy = Strategy::FixedSpeed;
    /// Set for a result that is none of the planned strategies: a route the
    /// user imported and passage evaluated ("imported: route.gpx"); then
    /// `strategy` says how it was evaluated. Empty for the planner's results.
    std::string importedName;
    /// A great-circle strategy that sailed the base route, because the great
    /// circle crosses land: it is then named "base-route-fixed-rpm".
    bool onBaseRoute = false;
    /// The name written to JSON, tables and route files: importedName when
    /// set, otherwise the strategy's ("fixed-speed", "base-route-fixed-rpm").
    std::string name() const
    {
        if (!importedName.empty())
            return importedName;
        return std::string(onBaseRoute ? baseRouteName(strategy) : strategyName(strategy));
    }
    bool feasible = false;
    std::string infeasibleReason;    ///< filled when !feasible
    double fuel_t = kNaN;
    double co2_t = kNaN;
    double eta_h = kNaN;
    double distance_nm = kNaN;
    double relativeFuel_pct = kNaN;  ///< against great-circle-fixed-rpm (on the base route where it sails that)
    double speed_kn = kNaN;          ///< fixed-speed kinds
    double rpm = kNaN;               ///< fixed-rpm kinds
    double lowerBoundFuel_t = kNaN;
    double gap_pct = kNaN;
    long long expandedNodes = 0;
    double solve_ms = 0.0;
    std::vector<Leg> legs;
    /// The least fuel at each time limit the voyage's "eta_curve" asks for
    /// (empty when it asks none); time limits no route meets are left out.
    std::vector<EtaPoint> etaCurve;
    std::vector<std::string> notes;  ///< e.g. "BN > 6 met on 3 legs: outside Kwon's range"
};

} // namespace passage::core
