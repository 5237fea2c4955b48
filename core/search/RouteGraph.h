#pragma once

#include "grid/RouteGrid.h"
#include "sailing/LegModel.h"

#include <functional>
#include <vector>

namespace passage::core {

/// The edges of a RouteGrid with their leg geometry, in a compact form for
/// the searches: node ids are RouteGrid::index(), edges leaving a node are
/// contiguous (outBegin(v) … outEnd(v)). Immutable, shared by all threads.
class RouteGraph {
public:
    struct Edge {
        int from = 0;
        int to = 0;
    };

    /// `centreOnly` keeps only the great-circle nodes (lateral 0), for the
    /// great-circle baselines. `edgeUsable(from, to)` may reject legs (land);
    /// it is not asked of legs the grid knows to be at sea (legKnownAtSea).
    RouteGraph(const RouteGrid& grid, int samplesPerLeg, bool centreOnly = false,
               const std::function<bool(const LatLon&, const LatLon&)>& edgeUsable = nullptr);
    /// The same, each leg sampled by makeLegGeometry(from, to, sampling).
    RouteGraph(const RouteGrid& grid, const SeaSampling& sampling, bool centreOnly = false,
               const std::function<bool(const LatLon&, const LatLon&)>& edgeUsable = nullptr);
    /// The chain of a one-line grid (RouteGrid(waypoints)) with each leg's
    /// geometry given (trackGeometry): legs[k] is stage k → k+1.
    RouteGraph(const RouteGrid& chain, std::vector<LegGeometry> legs);

    const RouteGrid& grid() const { return *grid_; }
    int nodeCount() const { return grid_->nodeCount(); }
    int edgeCount() const { return static_cast<int>(edges_.size()); }
    int source() const { return source_; }
    int target() const { return target_; }
    int outBegin(int node) const { return firstOut_[static_cast<size_t>(node)]; }
    int outEnd(int node) const { return firstOut_[static_cast<size_t>(node) + 1]; }
    const Edge& edge(int e) const { return edges_[static_cast<size_t>(e)]; }
    const LegGeometry& geometry(int e) const { return geometry_[static_cast<size_t>(e)]; }
    int stageOf(int node) const { return node / grid_->nodesPerStage(); }
    /// Node ids run stage by stage, this many a stage.
    int nodesPerStage() const { return grid_->nodesPerStage(); }
    /// Geodesic distance from a node to the arrival.
    double remaining_m(int node) const { return remaining_m_[static_cast<size_t>(node)]; }

private:
    const RouteGrid* grid_;
    int source_;
    int target_;
    std::vector<int> firstOut_;
    std::vector<Edge> edges_;
    std::vector<LegGeometry> geometry_;
    std::vector<double> remaining_m_;
};

} // namespace passage::core
