#include "environment/Beaufort.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace passage::core {
namespace {

constexpr std::array<double, 13> kBandLowerBound_mps = {0.0,  0.3,  1.6,  3.4,  5.5,  8.0, 10.8,
                                                         13.9, 17.2, 20.8, 24.5, 28.5, 32.7};
constexpr std::array<double, 13> kProbableWaveHeight_m = {0.0, 0.1, 0.2, 0.6, 1.0,  2.0, 3.0,
                                                           4.0, 5.5, 7.0, 9.0, 11.5, 14.0};

} // namespace

double beaufortFromWindSpeed(double windSpeed_mps)
{
    if (std::isnan(windSpeed_mps))
        return windSpeed_mps;
    return std::pow(std::max(0.0, windSpeed_mps) / 0.836, 2.0 / 3.0);
}

double beaufortBandFromWindSpeed(double windSpeed_mps)
{
    if (std::isnan(windSpeed_mps))
        return windSpeed_mps;
    // The bands' lower bounds ascend, so the band is how many of bands
    // 1..12 the speed reaches (a binary search: this runs for every piece
    // of every leg a time-dependent search costs).
    const auto reached = std::upper_bound(kBandLowerBound_mps.begin() + 1, kBandLowerBound_mps.end(), windSpeed_mps);
    return static_cast<double>(reached - (kBandLowerBound_mps.begin() + 1));
}

double beaufortFromWaveHeight(double significantWaveHeight_m)
{
    if (std::isnan(significantWaveHeight_m))
        return significantWaveHeight_m;
    const double hs = std::max(0.0, significantWaveHeight_m);
    for (std::size_t b = 1; b < kProbableWaveHeight_m.size(); ++b) {
        if (hs <= kProbableWaveHeight_m[b]) {
            const double h0 = kProbableWaveHeight_m[b - 1], h1 = kProbableWaveHeight_m[b];
            return static_cast<double>(b - 1) + (hs - h0) / (h1 - h0);
        }
    }
    return 12.0;
}

double beaufortBandFromWaveHeight(double significantWaveHeight_m)
{
    return std::floor(beaufortFromWaveHeight(significantWaveHeight_m) + 0.5);
}

} // namespace passage::core
