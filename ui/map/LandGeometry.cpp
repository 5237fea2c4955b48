#include "map/LandGeometry.h"

#include "land/LandMask.h"
#include "map/MapViewport.h"

#include <algorithm>

namespace passage::ui {

using core::LatLon;

namespace {

void addRing(QPainterPath& path, const std::vector<LatLon>& ring, const MapProjection& projection)
{
    if (ring.size() < 3)
        return;
    path.moveTo(projection.forward(ring.front().lat_deg, ring.front().lon_deg));
    for (std::size_t i = 1; i < ring.size(); ++i)
        path.lineTo(projection.forward(ring[i].lat_deg, ring[i].lon_deg));
    path.closeSubpath();
}

} // namespace

LandGeometry::LandGeometry(const Polygons& polygons)
{
    const MapProjection& mercator = projectionFor(ProjectionKind::Mercator);
    const MapProjection& equirect = projectionFor(ProjectionKind::Equirectangular);
    pieces_.reserve(polygons.size());
    for (const auto& polygon : polygons) {
        if (polygon.empty() || polygon.front().size() < 3)
            continue;
        Piece piece;
        piece.mercator.setFillRule(Qt::OddEvenFill);
        piece.equirectangular.setFillRule(Qt::OddEvenFill);
        // Holes are unwrapped next to the outer ring's first point so they
        // land inside it even when the polygon touches the 180° meridian.
        const double reference = polygon.front().front().lon_deg;
        piece.west_deg = 1e9;
        piece.east_deg = -1e9;
        for (const auto& ring : polygon) {
            const std::vector<LatLon> unwrapped = unwrapPath(ring, reference);
            for (const LatLon& p : unwrapped) {
                piece.west_deg = std::min(piece.west_deg, p.lon_deg);
                piece.east_deg = std::max(piece.east_deg, p.lon_deg);
            }
            addRing(piece.mercator, unwrapped, mercator);
            addRing(piece.equirectangular, unwrapped, equirect);
        }
        pieces_.push_back(std::move(piece));
    }
}

std::shared_ptr<const LandGeometry> LandGeometry::loadDefault(QString* error,
                                                              std::shared_ptr<const core::LandMask>* maskOut)
{
    try {
        auto mask = std::make_shared<const core::LandMask>(core::LandMask::load(core::defaultLandPath()));
        if (maskOut)
            *maskOut = mask;
        return std::make_shared<const LandGeometry>(mask->polygons());
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return std::make_shared<const LandGeometry>(Polygons{});
    }
}

} // namespace passage::ui
