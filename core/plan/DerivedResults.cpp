#include "plan/DerivedResults.h"

#include <cmath>

namespace passage::core {

double relativeFuel_pct(const StrategyResult& result, const Plan& plan)
{
    if (!result.feasible || !std::isfinite(plan.referenceFuel_t) || !(plan.referenceFuel_t > 0.0))
        return kNaN;
    return 100.0 * result.fuel_t / plan.referenceFuel_t;
}

std::vector<LatLon> seaCorridor(const RouteGrid& grid, const LandMask* land)
{
    std::vector<LatLon> corridor;
    for (int k = 0; k <= grid.stages(); ++k)
        for (int i = grid.minLateral(k); i <= grid.maxLateral(k); ++i)
            if (grid.usable(k, i) && !(land && land->isLand(grid.node(k, i))))
                corridor.push_back(grid.node(k, i));
    return corridor;
}

std::vector<ClosedLeg> closedLegs(const RouteGraph& graph, const SeaLimits& limits, const Environment& environment,
                                  double time_s)
{
    std::vector<ClosedLeg> closed;
    if (!limits.any())
        return closed;
    for (int e = 0; e < graph.edgeCount(); ++e) {
        const LegGeometry& leg = graph.geometry(e);
        int broken = 0;
        for (const LegSample& s : leg.samples)
            broken |= limits.broken(environment.at(s.midpoint, time_s));
        if (broken)
            closed.push_back({leg.from, leg.to, broken});
    }
    return closed;
}

std::vector<ClosedLeg> closedLegs(const Plan& plan, const Environment& environment, double time_s)
{
    if (!plan.graph)
        return {};
    return closedLegs(*plan.graph, plan.voyage.limits, environment, time_s);
}

} // namespace passage::core
