#pragma once

#include "sailing/SailingSettings.h"
#include "search/SearchSettings.h"
#include "ship/ShipModel.h"

#include <vector>

namespace passage::core {

/// A range of speed or rpm levels of the voyage file: {"min", "max", "step"}.
struct Range {
    double min = 0.0;
    double max = 0.0;
    double step = 0.0;
    /// The levels min, min+step, ..., max (max included when it falls on a step
    /// within 1e-9 of it).
    std::vector<double> levels() const;
};

/// The voyage file's "eta_curve": the least fuel at every time limit
/// from_h, from_h + step_h, ..., to_h, computed with the plan's own solve.
/// Off when step_h is 0.
struct EtaCurveSettings {
    double from_h = 0.0;
    double to_h = 0.0;
    double step_h = 0.0;
    bool enabled() const { return step_h > 0.0; }
    /// The time limits asked, ascending.
    std::vector<double> timeLimits_h() const;
    bool operator==(const EtaCurveSettings&) const = default;
};

/// What a strategy solve reads from the voyage.
struct StrategySettings {
    double timeLimit_h = 240.0;
    Range speed_kn{17.0, 25.0, 0.1};
    Range rpm{65.0, 90.0, 0.5};
    ShipModel ship;
    SearchSettings search;
    SeaLimits limits;
    EtaCurveSettings etaCurve;
};

} // namespace passage::core
