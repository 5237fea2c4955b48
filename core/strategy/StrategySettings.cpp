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

} // namespace passage::core
