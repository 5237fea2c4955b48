#include "voyage/Voyage.h"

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

const std::vector<std::string>& allStrategyNames()
{
    static const std::vector<std::string> names{"fixed-speed", "fixed-rpm", "variable-rpm", "great-circle-fixed-speed",
                                                "great-circle-fixed-rpm"};
    return names;
}

std::string_view EnvironmentSettings::sourceName() const
{
    static constexpr std::string_view names[] = {"paper", "calm", "files"};
    return names[field.index()];
}

std::string Voyage::departureTimeText() const { return departureTime ? formatUtcTime(*departureTime) : std::string(); }

} // namespace passage::core
