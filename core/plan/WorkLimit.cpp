#include "plan/WorkLimit.h"

#include "grid/GridSizing.h"
#include "util/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace passage::core {
namespace {

/// Levels of a range counted, not enumerated: a step of 1e-9 is refused
/// without building a billion levels.
double levelCount(const Range& r)
{
    if (!(r.step > 0.0) || !(r.max >= r.min))
        return 1.0;
    return std::floor((r.max - r.min) / r.step + 1e-9) + 1.0;
}

std::string scientific(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

std::string whole(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", v);
    return text;
}

} // namespace

WorkEstimate estimateWork(const Voyage& voyage, double baseRouteLength_nm)
{
    const ResolvedGrid grid = resolveGrid(voyage.grid, std::max(baseRouteLength_nm, kMinStageLength_nm));
    WorkEstimate w;
    w.stages = grid.stages;
    w.nodesPerStage = 2.0 * grid.lateralNodes + 1.0;
    w.stepsPerNode = std::min(2.0 * grid.maxLateralStep + 1.0, w.nodesPerStage);
    w.levels = std::max(levelCount(voyage.rpm), levelCount(voyage.speed_kn));
    return w;
}

void requireWorkWithinLimit(const Voyage& voyage, double baseRouteLength_nm)
{
    const WorkEstimate w = estimateWork(voyage, baseRouteLength_nm);
    if (!(w.legLevels() > voyage.maxWork))
        return;
    throw InputError("the plan's work is " + scientific(w.legLevels()) + " leg-levels: " + whole(w.stages) +
                     " stages (grid.stages) × " + whole(w.nodesPerStage) + " nodes a stage (grid.lateral_nodes " +
                     whole((w.nodesPerStage - 1.0) / 2.0) + ") × " + whole(w.stepsPerNode) +
                     " steps a node (grid.max_lateral_step) × " + whole(w.levels) +
                     " speed or rpm levels (speed_kn, rpm), more than the limit " + scientific(voyage.maxWork) +
                     "; expected a coarser grid or fewer levels, or \"max_work\" set to at least " +
                     scientific(w.legLevels() * 1.001) + " to run it anyway");
}

} // namespace passage::core
