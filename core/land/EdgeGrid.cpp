#include "land/EdgeGrid.h"

#include <algorithm>
#include <stdexcept>

namespace passage::core {
namespace {

/// Twice the signed area of (a, b, c): > 0 when c is left of a→b.
double orient(double ax, double ay, double bx, double by, double cx, double cy)
{
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

} // namespace

EdgeGrid::EdgeGrid(std::vector<LandEdge> edges, double cellSize_deg)
    : edges_(std::move(edges)), cellSize_deg_(cellSize_deg)
{
    if (!(cellSize_deg > 0.0) || cellSize_deg > 90.0)
        throw std::invalid_argument("EdgeGrid: cell size must be in (0, 90] degrees");
    lonCells_ = static_cast<int>(std::ceil(360.0 / cellSize_deg_));
    latCells_ = static_cast<int>(std::ceil(180.0 / cellSize_deg_));
    // Fractions of a cell chosen to be far from simple decimals.
    refLonOffset_deg_ = cellSize_deg_ * 0.2763932022;
    refLatOffset_deg_ = cellSize_deg_ * 0.3819660113;

    const std::size_t cellCount = static_cast<std::size_t>(lonCells_) * latCells_;
    cellStart_.assign(cellCount + 1, 0);

    // Two passes over the edges' cell ranges: count, then fill (CSR layout
    // keeps the index in two flat arrays).
    auto forEachCellOf = [&](const LandEdge& e, auto&& f) {
        const int i0 = lonCell(std::min(e.lon1_deg, e.lon2_deg));
        const int i1 = lonCell(std::max(e.lon1_deg, e.lon2_deg));
        const int j0 = latCell(std::min(e.lat1_deg, e.lat2_deg));
        const int j1 = latCell(std::max(e.lat1_deg, e.lat2_deg));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                f(static_cast<std::size_t>(j) * lonCells_ + i);
    };
    for (const LandEdge& e : edges_)
        forEachCellOf(e, [&](std::size_t cell) { ++cellStart_[cell + 1]; });
    for (std::size_t c = 0; c < cellCount; ++c)
        cellStart_[c + 1] += cellStart_[c];
    cellEdges_.resize(cellStart_[cellCount]);
    std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::uint32_t k = 0; k < edges_.size(); ++k)
        forEachCellOf(edges_[k], [&](std::size_t cell) { cellEdges_[fill[cell]++] = k; });

    // Scan line through each row's reference points: the parity of the edge
    // crossings west of a reference point says whether it is inside.
    std::vector<std::vector<double>> rowCrossings(static_cast<std::size_t>(latCells_));
    for (const LandEdge& e : edges_) {
        const double latLo = std::min(e.lat1_deg, e.lat2_deg);
        const double latHi = std::max(e.lat1_deg, e.lat2_deg);
        int j0 = std::max(0, static_cast<int>(std::floor((latLo - refLatOffset_deg_ + 90.0) / cellSize_deg_)));
        int j1 = std::min(latCells_ - 1,
                          static_cast<int>(std::floor((latHi - refLatOffset_deg_ + 90.0) / cellSize_deg_)));
        for (int j = j0; j <= j1; ++j) {
            const double y = -90.0 + j * cellSize_deg_ + refLatOffset_deg_;
            if ((e.lat1_deg > y) == (e.lat2_deg > y))
                continue;
            const double t = (y - e.lat1_deg) / (e.lat2_deg - e.lat1_deg);
            rowCrossings[static_cast<std::size_t>(j)].push_back(e.lon1_deg + t * (e.lon2_deg - e.lon1_deg));
        }
    }
    refInside_.assign(cellCount, 0);
    for (int j = 0; j < latCells_; ++j) {
        std::vector<double>& xs = rowCrossings[static_cast<std::size_t>(j)];
        std::sort(xs.begin(), xs.end());
        std::size_t west = 0;
        for (int i = 0; i < lonCells_; ++i) {
            const double x = -180.0 + i * cellSize_deg_ + refLonOffset_deg_;
            while (west < xs.size() && xs[west] < x)
                ++west;
            refInside_[static_cast<std::size_t>(j) * lonCells_ + i] = static_cast<std::uint8_t>(west % 2);
        }
    }
}

int EdgeGrid::lonCell(double lon_deg) const
{
    const int i = static_cast<int>(std::floor((lon_deg + 180.0) / cellSize_deg_));
    return std::clamp(i, 0, lonCells_ - 1);
}

int EdgeGrid::latCell(double lat_deg) const
{
    const int j = static_cast<int>(std::floor((lat_deg + 90.0) / cellSize_deg_));
    return std::clamp(j, 0, latCells_ - 1);
}

bool EdgeGrid::contains(double lon_deg, double lat_deg) const
{
    if (edges_.empty())
        return false;
    const int i = lonCell(lon_deg);
    const int j = latCell(lat_deg);
    const std::size_t cell = static_cast<std::size_t>(j) * lonCells_ + i;
    const double rx = -180.0 + i * cellSize_deg_ + refLonOffset_deg_;
    const double ry = -90.0 + j * cellSize_deg_ + refLatOffset_deg_;
    bool inside = refInside_[cell] != 0;
    // Both the reference point and the query point lie in this cell, so only
    // this cell's edges can cross the path between them. Vertices exactly on
    // the path's line count as left of it in both edges that share them, so a
    // path through a vertex is counted once or not at all, never twice.
    for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
        const LandEdge& e = edges_[cellEdges_[k]];
        const bool aLeft = orient(rx, ry, lon_deg, lat_deg, e.lon1_deg, e.lat1_deg) >= 0.0;
        const bool bLeft = orient(rx, ry, lon_deg, lat_deg, e.lon2_deg, e.lat2_deg) >= 0.0;
        if (aLeft == bLeft)
            continue;
        const bool refLeft = orient(e.lon1_deg, e.lat1_deg, e.lon2_deg, e.lat2_deg, rx, ry) > 0.0;
        const bool pointLeft = orient(e.lon1_deg, e.lat1_deg, e.lon2_deg, e.lat2_deg, lon_deg, lat_deg) > 0.0;
        if (refLeft != pointLeft)
            inside = !inside;
    }
    return inside;
}

} // namespace passage::core
