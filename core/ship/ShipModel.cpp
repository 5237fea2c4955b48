#include "ship/ShipModel.h"

#include "util/Error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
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

double ShipModel::propellerPower_W(double n_rps, double speedThroughWater_mps) const
{
    const double advance = speedThroughWater_mps * (1.0 - wakeFraction);
    const double j = advance / (n_rps * propellerDiameter_m);
    const double d5 = std::pow(propellerDiameter_m, 5);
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
        throw InputError(where + ": expected [min, max], two positive numbers with min < max, got " + j.dump());
    return {j[0].get<double>(), j[1].get<double>()};
}

nlohmann::json rangeToJson(const Interval& r) { return nlohmann::json::array({r.min, r.max}); }

nlohmann::json cubicToJson(const Cubic& c) { return nlohmann::json::array({c.a3, c.a2, c.a1, c.a0}); }

double positive(const nlohmann::json& j, const std::string& key, double fallback, const std::string& where)
{
    if (!j.contains(key))
        return fallback;
    const auto& v = j.at(key);
    if (!v.is_number() || !(v.get<double>() > 0.0))
        throw InputError(where + "." + key + ": expected a positive number, got " + v.dump());
    return v.get<double>();
}

void readParticulars(const nlohmann::json& j, const std::string& where, ShipModel& s)
{
    if (j.contains("name")) {
        if (!j.at("name").is_string())
            throw InputError(where + ".name: expected a string");
        s.name = j.at("name").get<std::string>();
    }
    s.lpp_m = positive(j, "lpp_m", s.lpp_m, where);
    s.beam_m = positive(j, "beam_m", s.beam_m, where);
    s.depth_m = positive(j, "depth_m", s.depth_m, where);
    s.draught_m = positive(j, "draught_m", s.draught_m, where);
    s.blockCoefficient = positive(j, "block_coefficient", s.blockCoefficient, where);
    s.midshipCoefficient = positive(j, "midship_coefficient", s.midshipCoefficient, where);
    s.displacement_m3 = positive(j, "displacement_m3", s.displacement_m3, where);
    s.propellerDiameter_m = positive(j, "propeller_diameter_m", s.propellerDiameter_m, where);
    s.pitchRatio = positive(j, "pitch_ratio", s.pitchRatio, where);
    s.propellerBlades = static_cast<int>(positive(j, "propeller_blades", s.propellerBlades, where));
    s.waterDensity_kgpm3 = positive(j, "water_density_kgpm3", s.waterDensity_kgpm3, where);
    if (j.contains("wake_fraction")) {
        const auto& w = j.at("wake_fraction");
        if (!w.is_number() || w.get<double>() < 0.0 || w.get<double>() >= 1.0)
            throw InputError(where + ".wake_fraction: expected a number in [0, 1), got " + w.dump());
        s.wakeFraction = w.get<double>();
    }
    if (s.blockCoefficient >= 1.0)
        throw InputError(where + ".block_coefficient: expected a number in (0, 1), got " + std::to_string(s.blockCoefficient));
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
    ShipModel s = j.contains("preset") ? shipPreset(j.at("preset").get<std::string>()) : ShipModel{};
    readParticulars(j, where, s);
    readCurves(j, where, s);
    if (j.contains("extrapolate")) {
        if (!j.at("extrapolate").is_boolean())
            throw InputError(where + ".extrapolate: expected true or false, got " + j.at("extrapolate").dump());
        s.extrapolate = j.at("extrapolate").get<bool>();
    }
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
