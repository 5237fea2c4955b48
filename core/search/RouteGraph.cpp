#include "search/RouteGraph.h"

#include "geo/Geodesy.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace passage::core {
namespace {
/// So long that every leg is one piece: samples_per_leg alone decides.
constexpr double kInfiniteSpacing_nm = 1e12;
} // namespace

RouteGraph::RouteGraph(const RouteGrid& grid, int samplesPerLeg, bool centreOnly,
                       const std::function<bool(const LatLon&, const LatLon&)>& edgeUsable)
    : RouteGraph(grid, SeaSampling{SeaReading::Distance, kInfiniteSpacing_nm, samplesPerLeg}, centreOnly, edgeUsable)
{
}

RouteGraph::RouteGraph(const RouteGrid& chain, std::vector<LegGeometry> legs)
    : RouteGraph(chain, SeaSampling{SeaReading::Stage}, true)
{
    if (legs.size() != edges_.size() || chain.lateralNodes() != 0)
        throw std::logic_error("RouteGraph: " + std::to_string(legs.size()) + " leg geometries for a chain of "
                               + std::to_string(edges_.size()) + " legs");
    geometry_ = std::move(legs);
}

RouteGraph::RouteGraph(const RouteGrid& grid, const SeaSampling& sampling, bool centreOnly,
                       const std::function<bool(const LatLon&, const LatLon&)>& edgeUsable)
    : grid_(&grid), source_(grid.index(0, 0)), target_(grid.index(grid.stages(), 0))
{
    const int n = grid.nodeCount();
    firstOut_.assign(static_cast<size_t>(n) + 1, 0);
    remaining_m_.assign(static_cast<size_t>(n), 0.0);
    const LatLon& arrival = grid.node(grid.stages(), 0);
    for (int k = 0; k <= grid.stages(); ++k) {
        const int lo = centreOnly ? 0 : grid.minLateral(k);
        const int hi = centreOnly ? 0 : grid.maxLateral(k);
        for (int i = grid.minLateral(k); i <= grid.maxLateral(k); ++i) {
            const int v = grid.index(k, i);
            firstOut_[static_cast<size_t>(v)] = static_cast<int>(edges_.size());
            remaining_m_[static_cast<size_t>(v)] = geodesicInverse(grid.node(k, i), arrival).distance_m;
            if (k == grid.stages() || i < lo || i > hi || !grid.usable(k, i))
                continue;
            const int jlo = centreOnly ? 0 : std::max(grid.minLateral(k + 1), i - grid.maxLateralStep());
            const int jhi = centreOnly ? 0 : std::min(grid.maxLateral(k + 1), i + grid.maxLateralStep());
            for (int j = jlo; j <= jhi; ++j) {
                if (!grid.usable(k + 1, j))
                    continue;
                const LatLon& a = grid.node(k, i);
                const LatLon& b = grid.node(k + 1, j);
                if (edgeUsable && !grid.legKnownAtSea(k, i, j) && !edgeUsable(a, b))
                    continue;
                edges_.push_back({v, grid.index(k + 1, j)});
                geometry_.push_back(makeLegGeometry(a, b, sampling));
            }
        }
        // Nodes of a stage that are not listed keep an empty edge range.
    }
    // Fill ranges for indices never visited (outside a stage's lateral span).
    int next = static_cast<int>(edges_.size());
    firstOut_[static_cast<size_t>(n)] = next;
    for (int v = n - 1; v >= 0; --v) {
        const int k = v / grid.nodesPerStage();
        const int i = v % grid.nodesPerStage() - grid.lateralNodes();
        if (i < grid.minLateral(k) || i > grid.maxLateral(k))
            firstOut_[static_cast<size_t>(v)] = next;
        next = firstOut_[static_cast<size_t>(v)];
    }
}

} // namespace passage::core
