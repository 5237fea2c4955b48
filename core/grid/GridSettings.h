#pragma once

namespace passage::core {

/// The voyage file's "grid": the shape of the RouteGrid.
struct GridSettings {
    int stages = 40;
    int lateralNodes = 10;          ///< per side of the great circle
    double lateralSpacing_nm = 30.0;
    int maxLateralStep = 2;
};

} // namespace passage::core
