#pragma once

#include "geo/LatLon.h"
#include "grid/GridSettings.h"

#include <functional>
#include <vector>

namespace passage::core {

/// The search graph of paper §4/model.md §6: the great circle from departure
/// to arrival cut into `stages` equal parts; at every inner stage a line of
/// 2·lateralNodes+1 nodes across the track along the local perpendicular
/// geodesic. Stage 0 is the departure and stage `stages` the arrival, each a
/// single node at lateral index 0. An edge joins (k, i) to (k+1, j) when
/// |i − j| ≤ maxLateralStep and both nodes are usable.
///
/// Topology only: the weights (weather, time) live with the search. The grid
/// is immutable after construction and shared by all threads.
class RouteGrid {
public:
    /// `usable(position)` may reject nodes (land); nullptr accepts all.
    RouteGrid(const LatLon& departure, const LatLon& arrival, const GridSettings& settings,
              const std::function<bool(const LatLon&)>& usable = nullptr);

    /// A single line of nodes through given waypoints (no lateral nodes),
    /// for evaluating a route someone else planned: stage k is waypoint k.
    explicit RouteGrid(const std::vector<LatLon>& waypoints);

    int stages() const { return stages_; }
    int lateralNodes() const { return lateral_; }
    int maxLateralStep() const { return maxStep_; }
    int nodesPerStage() const { return 2 * lateral_ + 1; }

    /// Lateral index range of a stage: {0,0} at the ends, {-L, L} inside.
    int minLateral(int stage) const { return (stage == 0 || stage == stages_) ? 0 : -lateral_; }
    int maxLateral(int stage) const { return (stage == 0 || stage == stages_) ? 0 : lateral_; }

    /// Position of a node; lateral > 0 is to starboard of the track (right
    /// when looking towards the arrival).
    const LatLon& node(int stage, int lateral) const { return nodes_[index(stage, lateral)]; }
    bool usable(int stage, int lateral) const { return usable_[index(stage, lateral)] != 0; }

    /// Dense index of a node, for per-node arrays of size nodeCount().
    int index(int stage, int lateral) const { return stage * nodesPerStage() + lateral + lateral_; }
    int nodeCount() const { return (stages_ + 1) * nodesPerStage(); }

    /// The great circle's stage points (stages + 1 of them).
    const std::vector<LatLon>& greatCircle() const { return centre_; }
    double greatCircleDistance_m() const { return gcDistance_m_; }

private:
    int stages_;
    int lateral_;
    int maxStep_;
    double gcDistance_m_ = 0.0;
    std::vector<LatLon> centre_;
    std::vector<LatLon> nodes_;
    std::vector<char> usable_;
};

} // namespace passage::core
