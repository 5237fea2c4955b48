#include "strategy/StrategySettings.h"

#include <cmath>

namespace passage::core {

std::vector<double> Range::levels() const
{
    std::vector<double> out;
    if (step <= 0.0)
        return out;
    const long count = static_cast<long>(std::floor((max - min) / step + 1e-9));
    for (long i = 0; i <= count; ++i)
        out.push_back(std::round((min + step * static_cast<double>(i)) * 1e9) / 1e9);
    return out;
}

std::vector<double> EtaCurveSettings::timeLimits_h() const
{
    std::vector<double> out;
    if (!enabled())
        return out;
    const long count = static_cast<long>(std::floor((to_h - from_h) / step_h + 1e-9));
    for (long i = 0; i <= count; ++i)
        out.push_back(std::round((from_h + step_h * static_cast<double>(i)) * 1e9) / 1e9);
    return out;
}

} // namespace passage::core
