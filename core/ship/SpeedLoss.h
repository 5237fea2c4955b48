#pragma once

#include "ship/ShipModel.h"

#include <vector>

namespace passage::core {

/// Kwon's speed loss in wind and waves (paper §3.1, model.md §3).
///
/// ΔV/V [%] = α(Cb, Fn) · μ(angle, BN) · C_form(BN), with
/// C_form = 0.7 BN + BN^6.5 / (K ∇^(2/3)).
struct SpeedLossModel {
    double cformK = 2.7;     ///< the paper's printed K; Kwon's container value is 22
    bool clipGain = false;   ///< true: negative losses (speed gains) become 0

    /// Speed loss in percent of the calm-water speed. `weatherAngle_deg` is
    /// the angle between the heading and the direction the weather comes
    /// from: 0 = head sea, 180 = following sea.
    double lossPercent(const ShipModel& ship, double calmSpeed_mps, double beaufort, double weatherAngle_deg) const;
};

/// α of paper Table 1, interpolated linearly in Fn within a row (clamped at
/// the row's ends), then linearly in Cb between neighbouring rows.
double kwonAlpha(double blockCoefficient, double froudeNumber);

/// μ of paper Table 2 by the weather angle (0 head … 180 following).
double kwonMu(double weatherAngle_deg, double beaufort);

/// C_form(BN) = 0.7 BN + BN^6.5 / (K ∇^(2/3)).
double kwonCForm(double beaufort, double displacement_m3, double cformK);

/// The least and most of μ(angle, BN)·C_form(BN), the part of Kwon's loss
/// that the sea sets, over a range of weather angles and Beaufort numbers:
/// what a bound over a span of times needs. For whole WMO bands each band
/// is read; for a continuous scale each cell of 1/64 BN holds interval
/// bounds of the product (μ is a parabola and C_form rises, so both are
/// bounded exactly over a cell), and a range takes the cells it touches.
/// Sound: the true least over the range is never below `least`, the most
/// never above `most`.
class KwonFactorRange {
public:
    KwonFactorRange(double displacement_m3, double cformK);
    void range(double angleLeast_deg, double angleMost_deg, double bnLeast, double bnMost, bool wholeBands,
               double& least, double& most) const;

private:
    static constexpr int kClasses = 4;
    static constexpr int kCellsPerBn = 64;
    static constexpr int kCells = 16 * kCellsPerBn; // BN 0-16; beyond, unbounded
    double band_[kClasses][13];
    // Sparse tables of the cells' least and most: level j holds 2^j cells.
    std::vector<std::vector<double>> least_[kClasses], most_[kClasses];
    double cellRange(int cls, int first, int last, bool wantLeast) const;
};

/// Kwon's method is stated valid up to this Beaufort number.
inline constexpr double kKwonValidMaxBeaufort = 6.0;

} // namespace passage::core
