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

namespace {

/// Kwon's angle classes: head (≤ 30°), bow (≤ 60°), beam (≤ 150°), following.
int angleClass(double angle_deg)
{
    const double a = std::fabs(angle_deg);
    return a <= 30.0 ? 0 : a <= 60.0 ? 1 : a <= 150.0 ? 2 : 3;
}

/// μ of a class as ½(c − k (BN − b)²), and its range over [lo, hi].
void muRange(int cls, double lo, double hi, double& least, double& most)
{
    static constexpr double kC[4] = {2.0, 1.7, 0.9, 0.4}, kK[4] = {0.0, 0.03, 0.06, 0.03}, kB[4] = {0.0, 4.0, 6.0, 8.0};
    auto mu = [&](double bn) { return 0.5 * (kC[cls] - kK[cls] * (bn - kB[cls]) * (bn - kB[cls])); };
    least = std::min(mu(lo), mu(hi));
    most = kB[cls] > lo && kB[cls] < hi ? mu(kB[cls]) : std::max(mu(lo), mu(hi));
}

/// A representative angle of a class, for kwonMu.
constexpr double kClassAngle[4] = {0.0, 45.0, 90.0, 180.0};

} // namespace

KwonFactorRange::KwonFactorRange(double displacement_m3, double cformK)
{
    for (int c = 0; c < kClasses; ++c) {
        for (int b = 0; b <= 12; ++b)
            band_[c][b] = kwonMu(kClassAngle[c], b) * kwonCForm(b, displacement_m3, cformK);
        std::vector<double> lo(kCells), hi(kCells);
        for (int i = 0; i < kCells; ++i) {
            const double x0 = static_cast<double>(i) / kCellsPerBn, x1 = static_cast<double>(i + 1) / kCellsPerBn;
            double m0 = 0.0, m1 = 0.0;
            muRange(c, x0, x1, m0, m1);
            // C_form rises on BN ≥ 0, from C(x0) to C(x1), and is ≥ 0 there.
            const double c0 = kwonCForm(x0, displacement_m3, cformK), c1 = kwonCForm(x1, displacement_m3, cformK);
            lo[static_cast<size_t>(i)] = m0 >= 0.0 ? m0 * c0 : m0 * c1;
            hi[static_cast<size_t>(i)] = m1 >= 0.0 ? m1 * c1 : m1 * c0;
        }
        least_[c].push_back(std::move(lo));
        most_[c].push_back(std::move(hi));
        for (int width = 2; width <= kCells; width *= 2) {
            const auto& lp = least_[c].back();
            const auto& mp = most_[c].back();
            std::vector<double> l(kCells - width + 1), m(kCells - width + 1);
            for (size_t i = 0; i < l.size(); ++i) {
                l[i] = std::min(lp[i], lp[i + static_cast<size_t>(width / 2)]);
                m[i] = std::max(mp[i], mp[i + static_cast<size_t>(width / 2)]);
            }
            least_[c].push_back(std::move(l));
            most_[c].push_back(std::move(m));
        }
    }
}

double KwonFactorRange::cellRange(int cls, int first, int last, bool wantLeast) const
{
    int level = 0;
    while ((2 << level) <= last - first + 1)
        ++level;
    const auto& t = wantLeast ? least_[cls][static_cast<size_t>(level)] : most_[cls][static_cast<size_t>(level)];
    const double a = t[static_cast<size_t>(first)], b = t[static_cast<size_t>(last - (1 << level) + 1)];
    return wantLeast ? std::min(a, b) : std::max(a, b);
}

void KwonFactorRange::range(double angleLeast_deg, double angleMost_deg, double bnLeast, double bnMost, bool wholeBands,
                            double& least, double& most) const
{
    least = std::numeric_limits<double>::infinity();
    most = -least;
    const int c0 = angleClass(angleLeast_deg), c1 = angleClass(angleMost_deg);
    bnLeast = std::max(0.0, bnLeast);
    if (!(bnMost >= bnLeast)) {
        least = most = 0.0;
        return;
    }
    if (wholeBands) {
        const int b0 = static_cast<int>(std::ceil(bnLeast - 1e-9));
        const int b1 = std::min(12, static_cast<int>(std::floor(std::min(bnMost, 12.0) + 1e-9)));
        for (int c = c0; c <= c1; ++c)
            for (int b = b0; b <= b1; ++b) {
                least = std::min(least, band_[c][b]);
                most = std::max(most, band_[c][b]);
            }
        if (least > most) // no whole band inside: the range is of one value
            least = most = 0.0;
        return;
    }
    if (bnMost >= 16.0) {
        least = -std::numeric_limits<double>::infinity();
        most = std::numeric_limits<double>::infinity();
        return;
    }
    const int first = static_cast<int>(std::floor(bnLeast * kCellsPerBn));
    const int last = std::min(kCells - 1, static_cast<int>(std::floor(bnMost * kCellsPerBn)));
    for (int c = c0; c <= c1; ++c) {
        least = std::min(least, cellRange(c, first, last, true));
        most = std::max(most, cellRange(c, first, last, false));
    }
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
