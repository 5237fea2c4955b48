#pragma once

#include "geo/LatLon.h"

#include <QPointF>
#include <QString>

namespace passage::ui {

enum class ProjectionKind { Mercator, Equirectangular };

/// A map projection as a small stateless object (Marble's AbstractProjection):
/// geographic degrees to a flat plane and back. Plane units: x is the
/// longitude in degrees exactly as given (so the caller decides how
/// longitudes are unwrapped around the 180° meridian), y grows northwards in
/// degree-sized units. Both projections repeat every 360 units in x, which
/// is what lets a Tokyo → San Francisco map be drawn in one piece.
class MapProjection {
public:
    virtual ~MapProjection() = default;
    virtual ProjectionKind kind() const = 0;
    virtual QString name() const = 0;
    /// Latitudes beyond ±maxLatitude are clamped (Mercator's pole is at infinity).
    virtual double maxLatitude_deg() const = 0;
    /// Plane y of a latitude.
    virtual double y(double lat_deg) const = 0;
    /// Latitude of a plane y.
    virtual double latitude_deg(double y) const = 0;

    QPointF forward(double lat_deg, double lon_deg) const { return {lon_deg, y(lat_deg)}; }
    /// The inverse; the longitude is returned unwrapped (as the plane holds it).
    core::LatLon inverse(const QPointF& p) const { return {latitude_deg(p.y()), p.x()}; }

    /// The plane repeats every 360° of longitude, so the map can scroll east
    /// and west without end.
    bool repeatableX() const { return true; }
    /// Lines may cross the 180° meridian once their longitudes are unwrapped.
    bool traversableDateLine() const { return true; }
};

class MercatorProjection final : public MapProjection {
public:
    ProjectionKind kind() const override { return ProjectionKind::Mercator; }
    QString name() const override { return QStringLiteral("Mercator"); }
    double maxLatitude_deg() const override { return 85.0511; }
    double y(double lat_deg) const override;
    double latitude_deg(double y) const override;
};

class EquirectangularProjection final : public MapProjection {
public:
    ProjectionKind kind() const override { return ProjectionKind::Equirectangular; }
    QString name() const override { return QStringLiteral("Equirectangular"); }
    double maxLatitude_deg() const override { return 90.0; }
    double y(double lat_deg) const override;
    double latitude_deg(double y) const override;
};

/// The shared instance of a projection kind (they hold no state).
const MapProjection& projectionFor(ProjectionKind kind);

QString projectionName(ProjectionKind kind);

} // namespace passage::ui
