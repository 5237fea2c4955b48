#include "ship/ShipModel.h"

#include "util/Error.h"
#include "util/JsonInput.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>

namespace passage::core {

Cubic fitCubic(const std::vector<double>& x, const std::vector<double>& y, const std::string& what)
{
    if (x.size() != y.size())
        throw InputError(what + ": " + std::to_string(x.size()) + " x values but " + std::to_string(y.size()) +
                         " y values; expected pairs");
    std::set<double> distinct(x.begin(), x.end());
    if (distinct.size() < 4)
        throw InputError(what + ": a cubic fit needs at least 4 points with distinct x, got " +
                         std::to_string(distinct.size()));
    const auto n = static_cast<Eigen::Index>(x.size());
    Eigen::MatrixXd a(n, 4);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double xi = x[static_cast<size_t>(i)];
        a(i, 0) = xi * xi * xi;
        a(i, 1) = xi * xi;
        a(i, 2) = xi;
        a(i, 3) = 1.0;
        b(i) = y[static_cast<size_t>(i)];
    }
    // Column-pivoted QR: sea-trial x spans a narrow range, so the
    // Vandermonde matrix is badly conditioned for the normal equations.
    const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
    return {c(0), c(1), c(2), c(3)};
}

void cubicRange(const Cubic& c, double lo, double hi, double& least, double& most)
{
    least = std::min(c(lo), c(hi));
    most = std::max(c(lo), c(hi));
    // c'(x) = 3 a3 x² + 2 a2 x + a1.
    const double qa = 3.0 * c.a3, qb = 2.0 * c.a2, qc = c.a1;
    double roots[2];
    int n = 0;
    if (qa == 0.0) {
        if (qb != 0.0)
            roots[n++] = -qc / qb;
    } else {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
            const double r = std::sqrt(disc);
            roots[n++] = (-qb - r) / (2.0 * qa);
            roots[n++] = (-qb + r) / (2.0 * qa);
        }
    }
    for (int i = 0; i < n; ++i)
        if (roots[i] > lo && roots[i] < hi) {
            least = std::min(least, c(roots[i]));
            most = std::max(most, c(roots[i]));
        }
}

double ShipModel::leastPropellerPower_W(double nLeast_rps, double nMost_rps, double speedLeast_mps,
                                        double speedMost_mps) const
{
    const double perSpeed = (1.0 - wakeFraction) / propellerDiameter_m;
    double kqLeast = 0.0, kqMost = 0.0;
    cubicRange(torqueCoefficient, std::max(0.0, speedLeast_mps) * perSpeed / nMost_rps,
               std::max(0.0, speedMost_mps) * perSpeed / nLeast_rps, kqLeast, kqMost);
    thread_local double lastDiameter_m = std::numeric_limits<double>::quiet_NaN(), lastD5 = 0.0;
    if (!(propellerDiameter_m == lastDiameter_m)) {
        lastDiameter_m = propellerDiameter_m;
        lastD5 = std::pow(propellerDiameter_m, 5);
    }
    return std::max(0.0, 2.0 * kPi * waterDensity_kgpm3 * lastD5 * nLeast_rps * nLeast_rps * nLeast_rps * kqLeast);
}

double ShipModel::propellerPower_W(double n_rps, double speedThroughWater_mps) const
{
    const double advance = speedThroughWater_mps * (1.0 - wakeFraction);
    const double j = advance / (n_rps * propellerDiameter_m);
    // The same std::pow, once per diameter: this runs for every piece of
    // every rpm level a time-dependent search costs.
    thread_local double lastDiameter_m = std::numeric_limits<double>::quiet_NaN(), lastD5 = 0.0;
    if (!(propellerDiameter_m == lastDiameter_m)) {
        lastDiameter_m = propellerDiameter_m;
        lastD5 = std::pow(propellerDiameter_m, 5);
    }
    const double d5 = lastD5;
    return 2.0 * kPi * waterDensity_kgpm3 * d5 * n_rps * n_rps * n_rps * torqueCoefficient(j);
}

double ShipModel::rpsForCalmSpeed(double speed_mps) const
{
    // V_calm is a cubic in n; on the ship's range it rises monotonically.
    // Solve by bisection on [0.1, n at the curve's first maximum].
    double lo = 0.05;
    double hi = 5.0;
    // Locate the first maximum (derivative zero) scanning upwards.
    const int steps = 400;
    double prev = calmSpeed.derivative(lo);
    for (int i = 1; i <= steps; ++i) {
        const double n = lo + (5.0 - lo) * i / steps;
        const double d = calmSpeed.derivative(n);
        if (prev > 0.0 && d <= 0.0) {
            hi = n;
            break;
        }
        prev = d;
    }
    if (speed_mps > calmSpeed(hi) || speed_mps < calmSpeed(lo))
        return std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (calmSpeed(mid) < speed_mps)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

std::vector<std::string> shipPresetNames() { return {"7000teu-paper"}; }

ShipModel shipPreset(const std::string& name)
{
    if (name == "7000teu-paper")
        return ShipModel{};
    std::string known;
    for (const auto& n : shipPresetNames())
        known += (known.empty() ? "" : ", ") + n;
    throw InputError("ship: unknown preset '" + name + "'; expected one of: " + known);
}

namespace {

/// A curve as [a3, a2, a1, a0] or fitted to {"points": [[x, y], ...]}; for
/// points, `pointsRange` becomes the range of their x.
Cubic cubicFromJson(const nlohmann::json& j, const std::string& where, std::optional<Interval>& pointsRange)
{
    if (j.is_array()) {
        if (j.size() != 4 || !std::all_of(j.begin(), j.end(), [](const auto& v) { return v.is_number(); }))
            throw InputError(where + ": expected 4 numbers [a3, a2, a1, a0]");
        return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()};
    }
    if (j.is_object() && j.contains("points")) {
        const auto& pts = j.at("points");
        if (!pts.is_array())
            throw InputError(where + ".points: expected an array of [x, y] pairs");
        std::vector<double> xs, ys;
        for (size_t i = 0; i < pts.size(); ++i) {
            const auto& p = pts[i];
            if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                throw InputError(where + ".points[" + std::to_string(i) + "]: expected [x, y] numbers");
            xs.push_back(p[0].get<double>());
            ys.push_back(p[1].get<double>());
        }
        const Cubic fitted = fitCubic(xs, ys, where + ".points");
        const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
        pointsRange = Interval{*lo, *hi};
        return fitted;
    }
    throw InputError(where + ": expected [a3, a2, a1, a0] or {\"points\": [[x, y], ...]}");
}

/// "fitted_rpm": [min, max] and the like: two positive numbers, min < max.
Interval rangeFromJson(const nlohmann::json& j, const std::string& where)
{
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number() || !(j[0].get<double>() > 0.0) ||
        !(j[1].get<double>() > j[0].get<double>()))
        throw InputError(where + ": expected [min, max], two positive numbers with min < max, got " + jsonExcerpt(j));
    return {j[0].get<double>(), j[1].get<double>()};
}

nlohmann::json rangeToJson(const Interval& r) { return nlohmann::json::array({r.min, r.max}); }

nlohmann::json cubicToJson(const Cubic& c) { return nlohmann::json::array({c.a3, c.a2, c.a1, c.a0}); }

std::string shortNumber(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

double positive(const nlohmann::json& j, const std::string& key, double fallback, const std::string& where)
{
    if (!j.contains(key))
        return fallback;
    const auto& v = j.at(key);
    if (!v.is_number() || !(v.get<double>() > 0.0))
        throw InputError(where + "." + key + ": expected a positive number, got " + jsonExcerpt(v));
    return v.get<double>();
}

/// A particular inside the range a real merchant ship can have (the largest
/// afloat are about 460 m long, 70 m wide, 30 m deep in draught), so a slip
/// such as lpp_m 1e308 or draught 500 m is refused instead of planned.
double physical(const nlohmann::json& j, const std::string& key, double fallback, double max, const std::string& where)
{
    const double v = positive(j, key, fallback, where);
    if (!std::isfinite(v) || v > max)
        throw InputError(where + "." + key + ": " + jsonExcerpt(j.contains(key) ? j.at(key) : nlohmann::json(v)) +
                         " is outside a ship's physical range; expected a number in (0, " + shortNumber(max) + "]");
    return v;
}

int bladeCount(const nlohmann::json& j, const std::string& where, int fallback)
{
    if (!j.contains("propeller_blades"))
        return fallback;
    const auto& v = j.at("propeller_blades");
    if (!v.is_number_integer() || v.get<long long>() < 2 || v.get<long long>() > 9)
        throw InputError(where + ".propeller_blades: expected a whole number of blades from 2 to 9, got " + jsonExcerpt(v));
    return static_cast<int>(v.get<long long>());
}

void readParticulars(const nlohmann::json& j, const std::string& where, ShipModel& s)
{
    if (j.contains("name")) {
        if (!j.at("name").is_string())
            throw InputError(where + ".name: expected a string");
        s.name = j.at("name").get<std::string>();
    }
    s.lpp_m = physical(j, "lpp_m", s.lpp_m, 500.0, where);
    s.beam_m = physical(j, "beam_m", s.beam_m, 100.0, where);
    s.depth_m = physical(j, "depth_m", s.depth_m, 60.0, where);
    s.draught_m = physical(j, "draught_m", s.draught_m, 40.0, where);
    s.blockCoefficient = positive(j, "block_coefficient", s.blockCoefficient, where);
    s.midshipCoefficient = physical(j, "midship_coefficient", s.midshipCoefficient, 1.0, where);
    s.displacement_m3 = physical(j, "displacement_m3", s.displacement_m3, 1.0e6, where);
    s.propellerDiameter_m = physical(j, "propeller_diameter_m", s.propellerDiameter_m, 15.0, where);
    s.pitchRatio = physical(j, "pitch_ratio", s.pitchRatio, 3.0, where);
    s.propellerBlades = bladeCount(j, where, s.propellerBlades);
    s.waterDensity_kgpm3 = physical(j, "water_density_kgpm3", s.waterDensity_kgpm3, 1100.0, where);
    if (s.waterDensity_kgpm3 < 950.0)
        throw InputError(where + ".water_density_kgpm3: " + shortNumber(s.waterDensity_kgpm3) +
                         " is not sea or fresh water; expected 950 to 1100 kg/m³");
    if (j.contains("wake_fraction")) {
        const auto& w = j.at("wake_fraction");
        if (!w.is_number() || w.get<double>() < 0.0 || w.get<double>() >= 1.0)
            throw InputError(where + ".wake_fraction: expected a number in [0, 1), got " + jsonExcerpt(w));
        s.wakeFraction = w.get<double>();
    }
    if (s.blockCoefficient >= 1.0)
        throw InputError(where + ".block_coefficient: expected a number in (0, 1), got " + std::to_string(s.blockCoefficient));
    if (s.draught_m > s.depth_m)
        throw InputError(where + ".draught_m: " + shortNumber(s.draught_m) + " m is more than the depth_m " +
                         shortNumber(s.depth_m) + " m; expected a draught within the hull's depth");
}

/// K_Q(J) must be positive where the ship sails: at every J the calm-water
/// speed gives over the fitted rpm range. A non-positive torque coefficient
/// would make every leg unsailable, blamed on the sea instead of the ship.
void requirePositiveTorque(const ShipModel& s, const std::string& where)
{
    constexpr int kSamples = 32;
    for (int i = 0; i <= kSamples; ++i) {
        const double rpm = s.fittedRpm.min + (s.fittedRpm.max - s.fittedRpm.min) * i / kSamples;
        const double n_rps = rpm / 60.0;
        const double j = s.calmSpeed_mps(n_rps) * (1.0 - s.wakeFraction) / (n_rps * s.propellerDiameter_m);
        const double kq = s.torqueCoefficient(j);
        if (!(kq > 0.0) || !std::isfinite(kq))
            throw InputError(where + ".kq_coefficients: K_Q(" + shortNumber(j) + ") = " + shortNumber(kq) +
                             " at " + shortNumber(rpm) + " rpm in calm water; expected a positive torque coefficient "
                             "over the fitted rpm range " + shortNumber(s.fittedRpm.min) + "-" +
                             shortNumber(s.fittedRpm.max));
    }
}

/// The three curves and the ranges they were fitted over: a curve fitted to
/// points takes the points' range, an explicit "fitted_rpm" or
/// "fitted_speed_mps" wins over both.
void readCurves(const nlohmann::json& j, const std::string& where, ShipModel& s)
{
    std::optional<Interval> kqJ, calmRps, powerSpeed;
    if (j.contains("kq_coefficients"))
        s.torqueCoefficient = cubicFromJson(j.at("kq_coefficients"), where + ".kq_coefficients", kqJ);
    if (j.contains("calm_speed_mps_coefficients"))
        s.calmSpeed = cubicFromJson(j.at("calm_speed_mps_coefficients"), where + ".calm_speed_mps_coefficients", calmRps);
    if (j.contains("delivered_power_kw_coefficients"))
        s.deliveredPower =
            cubicFromJson(j.at("delivered_power_kw_coefficients"), where + ".delivered_power_kw_coefficients", powerSpeed);
    if (calmRps)
        s.fittedRpm = {calmRps->min * 60.0, calmRps->max * 60.0};
    if (powerSpeed)
        s.fittedSpeed_mps = *powerSpeed;
    if (j.contains("fitted_rpm"))
        s.fittedRpm = rangeFromJson(j.at("fitted_rpm"), where + ".fitted_rpm");
    if (j.contains("fitted_speed_mps"))
        s.fittedSpeed_mps = rangeFromJson(j.at("fitted_speed_mps"), where + ".fitted_speed_mps");
}

} // namespace

ShipModel shipFromJson(const nlohmann::json& j, const std::string& where)
{
    if (j.is_string())
        return shipPreset(j.get<std::string>());
    if (!j.is_object())
        throw InputError(where + ": expected a preset name or an object");
    static const std::set<std::string> known{
        "preset", "name", "lpp_m", "beam_m", "depth_m", "draught_m", "block_coefficient", "midship_coefficient",
        "displacement_m3", "propeller_diameter_m", "pitch_ratio", "propeller_blades", "wake_fraction",
        "water_density_kgpm3", "kq_coefficients", "calm_speed_mps_coefficients", "delivered_power_kw_coefficients",
        "fitted_rpm", "fitted_speed_mps", "extrapolate"};
    for (const auto& [key, value] : j.items())
        if (!known.count(key))
            throw InputError(where + ": unknown key '" + key + "'");
    if (j.contains("preset") && !j.at("preset").is_string())
        throw InputError(where + ".preset: expected a preset name (a string) such as \"7000teu-paper\", got " +
                         jsonExcerpt(j.at("preset")));
    ShipModel s = j.contains("preset") ? shipPreset(j.at("preset").get<std::string>()) : ShipModel{};
    readParticulars(j, where, s);
    readCurves(j, where, s);
    if (j.contains("extrapolate")) {
        if (!j.at("extrapolate").is_boolean())
            throw InputError(where + ".extrapolate: expected true or false, got " + jsonExcerpt(j.at("extrapolate")));
        s.extrapolate = j.at("extrapolate").get<bool>();
    }
    requirePositiveTorque(s, where);
    return s;
}

nlohmann::json shipToJson(const ShipModel& s)
{
    return {{"name", s.name},
            {"lpp_m", s.lpp_m},
            {"beam_m", s.beam_m},
            {"depth_m", s.depth_m},
            {"draught_m", s.draught_m},
            {"block_coefficient", s.blockCoefficient},
            {"midship_coefficient", s.midshipCoefficient},
            {"displacement_m3", s.displacement_m3},
            {"propeller_diameter_m", s.propellerDiameter_m},
            {"pitch_ratio", s.pitchRatio},
            {"propeller_blades", s.propellerBlades},
            {"wake_fraction", s.wakeFraction},
            {"water_density_kgpm3", s.waterDensity_kgpm3},
            {"kq_coefficients", cubicToJson(s.torqueCoefficient)},
            {"calm_speed_mps_coefficients", cubicToJson(s.calmSpeed)},
            {"delivered_power_kw_coefficients", cubicToJson(s.deliveredPower)},
            {"fitted_rpm", rangeToJson(s.fittedRpm)},
            {"fitted_speed_mps", rangeToJson(s.fittedSpeed_mps)},
            {"extrapolate", s.extrapolate}};
}

} // namespace passage::core
