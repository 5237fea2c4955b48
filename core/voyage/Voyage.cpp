#include "voyage/Voyage.h"

#include <cmath>

namespace passage::core {

std::vector<Strategy> allStrategies()
{
    std::vector<Strategy> out;
    for (const auto& info : kStrategies)
        out.push_back(info.strategy);
    return out;
}

std::string_view EnvironmentSettings::sourceName() const
{
    static constexpr std::string_view names[] = {"paper", "calm", "files"};
    return names[field.index()];
}

Port portOf(const PortEntry& entry)
{
    Port p;
    p.name = entry.name;
    p.position = entry.approach;
    p.code = entry.locode;
    return p;
}

Port portOf(const NamedPoint& point)
{
    Port p;
    p.name = point.name;
    p.position = point.position;
    p.code = point.id;
    return p;
}

StrategySettings Voyage::strategySettings() const
{
    StrategySettings s;
    s.timeLimit_h = timeLimit_h;
    s.speed_kn = speed_kn;
    s.rpm = rpm;
    s.ship = ship;
    s.search = {search, optimalityGap_pct};
    s.limits = limits;
    s.etaCurve = etaCurve;
    return s;
}

LegModelSettings Voyage::legModelSettings() const
{
    LegModelSettings s;
    s.ship = ship;
    s.speedLoss = speedLoss;
    s.currentModel = currentModel;
    s.powerModel = powerModel;
    s.sfoc_g_per_kWh = sfoc_g_per_kWh;
    s.rpmMin = rpm.min;
    s.rpmMax = rpm.max;
    s.fixedSpeedClampAtRpmLimit = fixedSpeedClampAtRpmLimit;
    s.limits = limits;
    return s;
}

ShipDuty shipDuty(const Voyage& v)
{
    return {{v.rpm.min, v.rpm.max},
            {v.speed_kn.min * kMpsPerKnot, v.speed_kn.max * kMpsPerKnot},
            v.powerModel == PowerModel::Paper};
}

std::string Voyage::departureTimeText() const { return departureTime ? formatUtcTime(*departureTime) : std::string(); }

} // namespace passage::core
