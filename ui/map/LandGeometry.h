#pragma once

#include "geo/LatLon.h"
#include "land/LandMask.h"
#include "map/MapProjection.h"

#include <QPainterPath>
#include <QRectF>

#include <memory>
#include <vector>

namespace passage::ui {

/// Polygons → rings (outer first, then holes) → positions, as core's land
/// mask hands them over.
using Polygons = std::vector<std::vector<std::vector<core::LatLon>>>;

/// Land outlines prepared for painting: every polygon unwrapped so its
/// longitudes are continuous, then projected once into the plane of each
/// projection kind. Painting is then a transform and a fill per polygon,
/// cheap enough to redraw while panning. Immutable, shared by render jobs.
class LandGeometry {
public:
    explicit LandGeometry(const Polygons& polygons);

    struct Piece {
        QPainterPath mercator;        ///< plane units of MercatorProjection
        QPainterPath equirectangular; ///< plane units of EquirectangularProjection
        double west_deg = 0.0;        ///< unwrapped longitude extent
        double east_deg = 0.0;
        const QPainterPath& path(ProjectionKind kind) const
        {
            return kind == ProjectionKind::Mercator ? mercator : equirectangular;
        }
    };

    const std::vector<Piece>& pieces() const { return pieces_; }
    bool empty() const { return pieces_.empty(); }

    /// Land polygons from core's land mask at its default path (the copy of
    /// Natural Earth shipped in resources/); an empty geometry when none is
    /// found, so the map still draws.
    /// `mask` receives core's land mask too, for "is this land?" queries.
    static std::shared_ptr<const LandGeometry> loadDefault(QString* error = nullptr,
                                                           std::shared_ptr<const core::LandMask>* mask = nullptr);

private:
    std::vector<Piece> pieces_;
};

} // namespace passage::ui
