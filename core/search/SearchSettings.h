#pragma once

namespace passage::core {

/// Which shortest-path search a fixed-level strategy uses (voyage key "search").
enum class SearchKind { AStar, Dijkstra, PaperAStar };

/// The voyage file's search settings.
struct SearchSettings {
    SearchKind kind = SearchKind::AStar;
    /// The search stops once its answer is proven within this fraction
    /// (percent) of the optimum over the discretisation; 0 = exact.
    double optimalityGap_pct = 0.0;
};

} // namespace passage::core
