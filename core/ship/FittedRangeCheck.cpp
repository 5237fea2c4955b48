#include "ship/FittedRangeCheck.h"

#include "util/Error.h"
#include "util/NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace passage::core {
namespace {

std::string number(double v) { return trimmedFixedText(v, 2); }

std::string spanText(double lo, double hi, const std::string& unit)
{
    return number(lo) + "–" + number(hi) + " " + unit;
}

std::string fittedRpmText(const ShipModel& ship) { return spanText(ship.fittedRpm.min, ship.fittedRpm.max, "rpm"); }

/// The rpm range against the range V_calm(n) and K_Q(J) were fitted over.
std::optional<FittedRangeExcess> rpmExcess(const ShipModel& ship, const ShipDuty& duty)
{
    const bool low = duty.rpm.min < ship.fittedRpm.min;
    if (!low && !(duty.rpm.max > ship.fittedRpm.max))
        return std::nullopt;
    const double value = low ? duty.rpm.min : duty.rpm.max;
    return FittedRangeExcess{
        low ? "rpm.min" : "rpm.max",
        number(value) + " rpm is " + (low ? "below" : "above") + " the ship's fitted range " + fittedRpmText(ship) +
            " (where V_calm(n) and K_Q(J) were fitted)",
        "rpm " + spanText(duty.rpm.min, duty.rpm.max, "rpm") + ": outside the ship's fitted range " + fittedRpmText(ship) +
            "; results extrapolated"};
}

/// The calm-water rpm that each end of the speed range needs.
std::optional<FittedRangeExcess> speedExcess(const ShipModel& ship, const ShipDuty& duty)
{
    for (const bool low : {true, false}) {
        const double speed_mps = low ? duty.speed_mps.min : duty.speed_mps.max;
        const double rpm = 60.0 * ship.rpsForCalmSpeed(speed_mps);
        if (ship.fittedRpm.contains(rpm))
            continue;
        const std::string speed = number(speed_mps / kMpsPerKnot) + " kn";
        const std::string needs = std::isnan(rpm) ? speed + " is beyond the ship's calm-water speed curve V_calm(n)"
                                                  : speed + " needs " + number(rpm) + " rpm in calm water, outside";
        return FittedRangeExcess{
            low ? "speed_kn.min" : "speed_kn.max",
            needs + " the ship's fitted range " + fittedRpmText(ship),
            "speed " + spanText(duty.speed_mps.min / kMpsPerKnot, duty.speed_mps.max / kMpsPerKnot, "kn") +
                ": needs rpm outside the ship's fitted range " + fittedRpmText(ship) +
                " in calm water; results extrapolated"};
    }
    return std::nullopt;
}

/// With power_model "paper", P_D(V) is read at the calm-water speed of each rpm.
std::optional<FittedRangeExcess> deliveredPowerExcess(const ShipModel& ship, const ShipDuty& duty)
{
    if (!duty.usesDeliveredPowerCurve)
        return std::nullopt;
    const double atMin_mps = ship.calmSpeed_mps(duty.rpm.min / 60.0);
    const double atMax_mps = ship.calmSpeed_mps(duty.rpm.max / 60.0);
    const bool low = !ship.fittedSpeed_mps.contains(atMin_mps);
    if (!low && ship.fittedSpeed_mps.contains(atMax_mps))
        return std::nullopt;
    const double rpm = low ? duty.rpm.min : duty.rpm.max;
    const std::string fitted =
        spanText(ship.fittedSpeed_mps.min / kMpsPerKnot, ship.fittedSpeed_mps.max / kMpsPerKnot, "kn");
    return FittedRangeExcess{
        low ? "rpm.min" : "rpm.max",
        number(rpm) + " rpm gives " + number((low ? atMin_mps : atMax_mps) / kMpsPerKnot) +
            " kn in calm water, outside the speed range " + fitted + " P_D(V) was fitted over (power_model \"paper\")",
        "power_model paper: P_D(V) at " +
            spanText(std::min(atMin_mps, atMax_mps) / kMpsPerKnot, std::max(atMin_mps, atMax_mps) / kMpsPerKnot, "kn") +
            ": outside its fitted range " + fitted + "; results extrapolated"};
}

} // namespace

std::vector<FittedRangeExcess> fittedRangeExcesses(const ShipModel& ship, const ShipDuty& duty)
{
    std::vector<FittedRangeExcess> found;
    for (const auto& excess : {rpmExcess(ship, duty), speedExcess(ship, duty), deliveredPowerExcess(ship, duty)})
        if (excess)
            found.push_back(*excess);
    return found;
}

void requireFittedRanges(const ShipModel& ship, const ShipDuty& duty, const std::string& where)
{
    if (ship.extrapolate)
        return;
    const std::vector<FittedRangeExcess> found = fittedRangeExcesses(ship, duty);
    if (found.empty())
        return;
    const FittedRangeExcess& first = found.front();
    throw InputError(where + ": " + first.key + ": " + first.error + "; expected " + first.key +
                     " within the fitted range, or set ship.extrapolate: true to plan with the curves extrapolated");
}

std::vector<std::string> extrapolationNotes(const ShipModel& ship, const ShipDuty& duty)
{
    std::vector<std::string> notes;
    if (!ship.extrapolate)
        return notes;
    for (const FittedRangeExcess& excess : fittedRangeExcesses(ship, duty))
        notes.push_back(excess.note);
    return notes;
}

} // namespace passage::core
