#pragma once

#include "environment/Environment.h"
#include "geo/LatLon.h"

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
    double wavePeriod_s = kNaN;      ///< time-weighted mean over the sample points that have one; NaN: none has
    double weatherAngle_deg = 0.0;   ///< 0 = head sea, 180 = following
    double current_mps = 0.0;        ///< current speed at the leg's sample point
    double currentAlong_mps = 0.0;   ///< current component along the track
    bool outsideMethodRange = false; ///< BN > 6: Kwon's method extrapolated
};

/// One strategy's answer.
struct StrategyResult {
    std::string strategy;            ///< "fixed-speed", "fixed-rpm", ...
    bool feasible = false;
    std::string infeasibleReason;    ///< filled when !feasible
    double fuel_t = kNaN;
    double co2_t = kNaN;
    double eta_h = kNaN;
    double distance_nm = kNaN;
    double relativeFuel_pct = kNaN;  ///< against great-circle-fixed-rpm
    double speed_kn = kNaN;          ///< fixed-speed kinds
    double rpm = kNaN;               ///< fixed-rpm kinds
    double lowerBoundFuel_t = kNaN;
    double gap_pct = kNaN;
    long long expandedNodes = 0;
    double solve_ms = 0.0;
    std::vector<Leg> legs;
    std::vector<std::string> notes;  ///< e.g. "BN > 6 met on 3 legs: outside Kwon's range"
};

} // namespace passage::core
