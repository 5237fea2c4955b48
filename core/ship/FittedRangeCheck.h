#pragma once

#include "ship/ShipModel.h"

#include <string>
#include <vector>

namespace passage::core {

/// What a voyage asks of the ship's curves: the rpm it may use, the speeds
/// it must make, and whether P_D(V) gives the power (power_model "paper",
/// at the calm-water speed of each rpm).
struct ShipDuty {
    Interval rpm;
    Interval speed_mps;
    bool usesDeliveredPowerCurve = false;
};

/// One of the voyage's ranges that leaves a range the ship's curves were
/// fitted over.
struct FittedRangeExcess {
    std::string key;     ///< the voyage key at fault: "rpm.max", "speed_kn.min", ...
    std::string error;   ///< what is wrong with it: "200 rpm is above the ship's fitted range 62.76–98.42 rpm ..."
    std::string note;    ///< the plan's note when extrapolating: "rpm 65–200 rpm: outside ...; results extrapolated"
};

/// Where `duty` leaves the ship's fitted ranges, at most one excess per
/// range (rpm; the calm-water rpm the speeds need; P_D's speeds), in that
/// order; empty when every curve is used where it was fitted.
std::vector<FittedRangeExcess> fittedRangeExcesses(const ShipModel& ship, const ShipDuty& duty);

/// Unless ship.extrapolate, refuses a voyage whose duty leaves the fitted
/// ranges: InputError "<where>: rpm.max: 200 rpm is above ...; expected ...,
/// or set ship.extrapolate: true ...".
void requireFittedRanges(const ShipModel& ship, const ShipDuty& duty, const std::string& where);

/// The plan's notes for a ship that extrapolates (empty when it need not).
std::vector<std::string> extrapolationNotes(const ShipModel& ship, const ShipDuty& duty);

} // namespace passage::core
