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

/// How the sea is read along a route (model.md §6; voyage key
/// environment.sampling). The cost of a route must not depend on how its
/// legs are split, so the sea is read by where the ship is, not per leg.
enum class SeaReading {
    /// Every leg is cut into pieces no longer than `spacing_nm` (and at least
    /// `minPiecesPerLeg`), each sailed in the sea at its midpoint at the time
    /// the ship is there.
    Distance,
    /// The paper's reading: one sea per stage of the great-circle grid
    /// (model.md §6, "sampled at each leg's midpoint"). The route is cut at
    /// the stage lines, and each part between two lines is sailed in the sea
    /// at that part's midpoint, whatever waypoints lie inside it.
    Stage,
};

struct SeaSampling {
    SeaReading reading = SeaReading::Distance;
    /// 5 nm: finer than the global forecasts' grids (GFS 0.25 deg = 15 nm,
    /// ECMWF 0.1 deg = 6 nm, linearly interpolated in between) and a quarter
    /// hour of sailing at 20 kn; a 112 nm paper stage becomes 23 pieces.
    double spacing_nm = 5.0;
    int minPiecesPerLeg = 1;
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
