#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace passage::core {

/// One straight polygon edge in planar lon/lat degrees.
struct LandEdge {
    double lon1_deg, lat1_deg, lon2_deg, lat2_deg;
};

/// Spatial index of polygon edges on a uniform lon/lat grid covering
/// [-180, 180] × [-90, 90], with point-in-polygon by parity.
///
/// Each cell lists the edges whose bounding box overlaps it. Each cell also
/// stores whether a fixed reference point inside it is inside the polygons,
/// found once at construction by a horizontal scan line per row of cells. A
/// point query then only counts the crossings between the cell's reference
/// point and the query point with the few edges of that one cell, instead of
/// casting a ray across a whole continent. The reference point sits at an
/// irrational-looking offset inside the cell so that it never coincides with
/// a vertex of data quantised to 1e-6°.
class EdgeGrid {
public:
    EdgeGrid() = default;
    EdgeGrid(std::vector<LandEdge> edges, double cellSize_deg);

    /// Parity point-in-polygon; lon in [-180, 180], lat in [-90, 90].
    bool contains(double lon_deg, double lat_deg) const;

    /// Calls visit(const LandEdge&) for each edge listed in a cell that
    /// overlaps the window. Longitudes may run past ±180: the part beyond is
    /// looked up on the other side of the meridian. An edge can be visited more
    /// than once.
    template <class Visit>
    void forEachEdgeInWindow(double lonMin_deg, double lonMax_deg, double latMin_deg, double latMax_deg,
                             Visit&& visit) const;

    std::size_t edgeCount() const { return edges_.size(); }

private:
    int lonCell(double lon_deg) const;
    int latCell(double lat_deg) const;
    template <class Visit>
    void visitCells(int i0, int i1, int j0, int j1, Visit& visit) const;

    std::vector<LandEdge> edges_;
    double cellSize_deg_ = 1.0;
    int lonCells_ = 0;
    int latCells_ = 0;
    double refLonOffset_deg_ = 0.0;
    double refLatOffset_deg_ = 0.0;
    std::vector<std::uint32_t> cellStart_;   ///< CSR offsets, lonCells_*latCells_ + 1
    std::vector<std::uint32_t> cellEdges_;   ///< edge indices, cell by cell
    std::vector<std::uint8_t> refInside_;    ///< per cell: reference point inside
};

template <class Visit>
void EdgeGrid::visitCells(int i0, int i1, int j0, int j1, Visit& visit) const
{
    for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
            const std::size_t cell = static_cast<std::size_t>(j) * lonCells_ + i;
            for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k)
                visit(edges_[cellEdges_[k]]);
        }
    }
}

template <class Visit>
void EdgeGrid::forEachEdgeInWindow(double lonMin_deg, double lonMax_deg, double latMin_deg, double latMax_deg,
                                   Visit&& visit) const
{
    if (edges_.empty())
        return;
    const int j0 = latCell(latMin_deg);
    const int j1 = latCell(latMax_deg);
    if (!(lonMax_deg - lonMin_deg < 360.0)) {
        visitCells(0, lonCells_ - 1, j0, j1, visit);
        return;
    }
    // Bring lonMin into [-180, 180); the window then ends before 540.
    const double shift = std::floor((lonMin_deg + 180.0) / 360.0) * 360.0;
    const double lo = lonMin_deg - shift;
    const double hi = lonMax_deg - shift;
    if (hi <= 180.0) {
        visitCells(lonCell(lo), lonCell(hi), j0, j1, visit);
    } else {
        visitCells(lonCell(lo), lonCells_ - 1, j0, j1, visit);
        visitCells(0, lonCell(hi - 360.0), j0, j1, visit);
    }
}

} // namespace passage::core
