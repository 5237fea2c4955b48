#pragma once

#include "geo/LatLon.h"

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace passage::core {

/// A cubic a3 x³ + a2 x² + a1 x + a0.
struct Cubic {
    double a3 = 0.0, a2 = 0.0, a1 = 0.0, a0 = 0.0;
    double operator()(double x) const { return ((a3 * x + a2) * x + a1) * x + a0; }
    double derivative(double x) const { return (3.0 * a3 * x + 2.0 * a2) * x + a1; }
};

/// The least and most of a cubic over [lo, hi] (lo ≤ hi): at the ends or
/// where its derivative vanishes inside.
void cubicRange(const Cubic& c, double lo, double hi, double& least, double& most);

/// Least-squares fit of a cubic through points (Eigen); needs at least 4
/// points with distinct x. Throws InputError otherwise.
Cubic fitCubic(const std::vector<double>& x, const std::vector<double>& y, const std::string& what);

/// A closed interval [min, max]: the range a curve was fitted over, or the
/// range a voyage asks of it.
struct Interval {
    double min = 0.0;
    double max = 0.0;
    bool contains(double x) const { return x >= min && x <= max; }
};

/// The paper's ship was fitted to sea-trial records the paper does not
/// list. Its section 5.2 gives the speeds the ship can make as 17-25 kn
/// (model.md §2 "Limits"), and eq. 26 and 27 are fitted to the same trials
/// (its 2.1, 2.2): P_D(V) is taken as fitted over 17-25 kn, and V_calm(n)
/// and K_Q(J) over the rpm eq. 26 needs for those speeds in calm water,
/// 62.7625-98.4150 rpm (here rounded outwards). The paper's own per-leg rpm
/// (Fig. 8: 65-92 rpm) and its limits (65-90 rpm) lie inside.
inline constexpr Interval kPaperFittedRpm{62.76, 98.42};
inline constexpr Interval kPaperFittedSpeed_mps{17.0 * kMpsPerKnot, 25.0 * kMpsPerKnot};

/// Ship particulars and propulsion (paper Table 3, eq. 25-27), SI units.
struct ShipModel {
    std::string name = "7000teu-paper";
    double lpp_m = 288.0;
    double beam_m = 40.0;
    double depth_m = 24.2;
    double draught_m = 12.0;
    double blockCoefficient = 0.691;
    double midshipCoefficient = 0.972;
    double displacement_m3 = 95524.0;
    double propellerDiameter_m = 9.08;
    double pitchRatio = 0.95;
    int propellerBlades = 6;
    double wakeFraction = 0.358;
    double waterDensity_kgpm3 = 1025.0;
    Cubic torqueCoefficient{0.0143, -0.039, -0.0359, 0.0656};   ///< K_Q(J)
    Cubic calmSpeed{0.0, -3.5878, 16.564, -4.6553};            ///< V_calm(n) [m/s], n [rps]
    Cubic deliveredPower{258.11, -7236.4, 72472.0, -242966.0}; ///< P_D(V) [kW], V [m/s]
    /// The rpm V_calm(n) and K_Q(J) were fitted over: a curve given by
    /// points, the points' range; by coefficients, "fitted_rpm" or the preset's.
    Interval fittedRpm = kPaperFittedRpm;
    /// The speed through water P_D(V) was fitted over, likewise.
    Interval fittedSpeed_mps = kPaperFittedSpeed_mps;
    /// Plan a voyage whose rpm or speeds leave the fitted ranges, the
    /// curves extrapolated (the plan's notes say so); false refuses it.
    bool extrapolate = false;

    /// Calm-water speed through water at n revolutions per second.
    double calmSpeed_mps(double n_rps) const { return calmSpeed(n_rps); }
    /// Shaft power 2π ρ D⁵ n³ K_Q(J) [W], J from the speed through water.
    double propellerPower_W(double n_rps, double speedThroughWater_mps) const;
    /// The least shaft power 2πρD⁵n³K_Q(J) at any rps in [nLeast, nMost] and
    /// speed through water in [lo, hi]: n³ at nLeast, K_Q's least over the
    /// advance ratios they give; never below 0 (a ship sails only on
    /// positive power).
    double leastPropellerPower_W(double nLeast_rps, double nMost_rps, double speedLeast_mps,
                                 double speedMost_mps) const;
    /// The paper's eq. 27 in watts.
    double paperPower_W(double speed_mps) const { return deliveredPower(speed_mps) * 1000.0; }
    /// The rps whose calm-water speed is v (the rising branch of V_calm);
    /// NaN when v is beyond the curve's maximum.
    double rpsForCalmSpeed(double speed_mps) const;
};

ShipModel shipPreset(const std::string& name);   ///< throws InputError
std::vector<std::string> shipPresetNames();
ShipModel shipFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json shipToJson(const ShipModel& ship);

} // namespace passage::core
