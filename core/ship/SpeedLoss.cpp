#include "ship/SpeedLoss.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace passage::core {
namespace {

// Paper Table 1: rows Cb 0.60 … 0.80, columns Fn 0.10 … 0.30; blanks absent.
constexpr std::array<double, 5> kFroude{0.10, 0.15, 0.20, 0.25, 0.30};
constexpr std::array<double, 5> kBlock{0.60, 0.65, 0.70, 0.75, 0.80};
constexpr double kBlank = -1.0;
constexpr std::array<std::array<double, 5>, 5> kAlpha{{
    {kBlank, 1.54, 1.26, 1.00, 0.56},
    {kBlank, 1.81, 1.36, 1.00, 0.42},
    {kBlank, 2.08, 1.52, 1.00, 0.38},
    {1.42, 1.00, 0.69, 0.37, kBlank},
    {1.48, 1.00, 0.57, 0.25, kBlank},
}};

double rowAlpha(size_t row, double fn)
{
    const auto& r = kAlpha[row];
    size_t first = 0;
    while (r[first] == kBlank)
        ++first;
    size_t last = r.size() - 1;
    while (r[last] == kBlank)
        --last;
    if (fn <= kFroude[first])
        return r[first];
    if (fn >= kFroude[last])
        return r[last];
    for (size_t i = first; i < last; ++i) {
        if (fn <= kFroude[i + 1]) {
            const double t = (fn - kFroude[i]) / (kFroude[i + 1] - kFroude[i]);
            return r[i] + t * (r[i + 1] - r[i]);
        }
    }
    return r[last];
}

} // namespace

double kwonAlpha(double cb, double fn)
{
    if (cb <= kBlock.front())
        return rowAlpha(0, fn);
    if (cb >= kBlock.back())
        return rowAlpha(kBlock.size() - 1, fn);
    size_t i = 0;
    while (cb > kBlock[i + 1])
        ++i;
    const double t = (cb - kBlock[i]) / (kBlock[i + 1] - kBlock[i]);
    return rowAlpha(i, fn) + t * (rowAlpha(i + 1, fn) - rowAlpha(i, fn));
}

double kwonMu(double angle_deg, double bn)
{
    const double a = std::fabs(angle_deg);
    double twoMu = 0.0;
    if (a <= 30.0)
        twoMu = 2.0;
    else if (a <= 60.0)
        twoMu = 1.7 - 0.03 * (bn - 4.0) * (bn - 4.0);
    else if (a <= 150.0)
        twoMu = 0.9 - 0.06 * (bn - 6.0) * (bn - 6.0);
    else
        twoMu = 0.4 - 0.03 * (bn - 8.0) * (bn - 8.0);
    return 0.5 * twoMu;
}

double kwonCForm(double bn, double displacement_m3, double k)
{
    // The same std::pow values, found once: BN is a whole band on the WMO
    // scale, and one ship's displacement is met again and again.
    static const std::array<double, 13> bandPowers = [] {
        std::array<double, 13> p{};
        for (std::size_t b = 0; b < p.size(); ++b)
            p[b] = std::pow(static_cast<double>(b), 6.5);
        return p;
    }();
    thread_local double lastDisplacement_m3 = std::numeric_limits<double>::quiet_NaN(), lastDisplacementPower = 0.0;
    if (!(displacement_m3 == lastDisplacement_m3)) {
        lastDisplacement_m3 = displacement_m3;
        lastDisplacementPower = std::pow(displacement_m3, 2.0 / 3.0);
    }
    const bool wholeBand = bn >= 0.0 && bn <= 12.0 && bn == std::floor(bn);
    const double bnPower = wholeBand ? bandPowers[static_cast<std::size_t>(bn)] : std::pow(bn, 6.5);
    return 0.7 * bn + bnPower / (k * lastDisplacementPower);
}

double SpeedLossModel::lossPercent(const ShipModel& ship, double calmSpeed_mps, double bn, double angle_deg) const
{
    if (bn <= 0.0)
        return 0.0;
    const double fn = calmSpeed_mps / std::sqrt(kGravity_mps2 * ship.lpp_m);
    const double pct = kwonAlpha(ship.blockCoefficient, fn) * kwonMu(angle_deg, bn) *
                       kwonCForm(bn, ship.displacement_m3, cformK);
    return clipGain ? std::max(0.0, pct) : pct;
}

} // namespace passage::core
