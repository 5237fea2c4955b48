#pragma once

namespace passage::core {

/// Which search a strategy uses (voyage key "search"):
/// - Buckets: dynamic programming over (node, arrival-time bucket), the
///   buckets refined until a lower bound proves the answer within the
///   optimality gap (see StrategySolver);
/// - AStar, Dijkstra: the exact best-first label search (LabelSearch);
/// - PaperAStar: the paper's heuristic, which need not find the optimum.
enum class SearchKind { Buckets, AStar, Dijkstra, PaperAStar };

/// The voyage file's search settings.
struct SearchSettings {
    SearchKind kind = SearchKind::Buckets;
    /// The search stops once its answer is proven within this fraction
    /// (percent) of the optimum over the discretisation; 0 = exact.
    double optimalityGap_pct = 0.1;
};

} // namespace passage::core
