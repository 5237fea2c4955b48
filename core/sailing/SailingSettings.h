#pragma once

#include "environment/Environment.h"
#include "ship/ShipModel.h"

#include <optional>

namespace passage::core {

enum class WeatherDirection { Head, Bow, Beam, Quarter, Following, Data };
enum class CurrentModel { Exact, PaperLinear };
enum class PowerModel { Propeller, Paper };

struct SpeedLossSettings {
    double cformK = 2.7;
    /// Head seas (the presets) unless the voyage says otherwise; "data"
    /// when the environment is forecast files and the voyage does not say.
    WeatherDirection weatherDirection = WeatherDirection::Head;
    bool clipGain = false;
};

/// Hard limits of the sea a leg may be sailed in (absent = no limit). A leg
/// that meets more than a limit at any of its sample points is not used.
struct SeaLimits {
    std::optional<double> maxBeaufort;
    std::optional<double> maxWaveHeight_m;
    bool any() const { return maxBeaufort.has_value() || maxWaveHeight_m.has_value(); }
    /// Which limits the conditions break: bit 0 max BN, bit 1 max wave
    /// height; 0 when none. Unknown values (NaN) break nothing.
    int broken(const Conditions& c) const
    {
        int bits = 0;
        if (maxBeaufort && c.beaufort > *maxBeaufort + 1e-9)
            bits |= 1;
        if (maxWaveHeight_m && c.waveHeight_m > *maxWaveHeight_m)
            bits |= 2;
        return bits;
    }
};

/// What the physics of sailing a leg (LegModel) reads from the voyage.
struct LegModelSettings {
    ShipModel ship;
    SpeedLossSettings speedLoss;
    CurrentModel currentModel = CurrentModel::Exact;
    PowerModel powerModel = PowerModel::Propeller;
    double sfoc_g_per_kWh = 170.0;
    double rpmMin = 65.0;
    double rpmMax = 90.0;
    /// fixed-speed where no rpm in range holds the speed: true sails the
    /// leg at the rpm limit, false makes it unusable at that speed.
    bool fixedSpeedClampAtRpmLimit = true;
    SeaLimits limits;
};

} // namespace passage::core
