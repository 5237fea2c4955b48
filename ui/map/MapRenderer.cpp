#include "map/MapRenderer.h"

#include "geo/Geodesy.h"
#include "map/MapLegend.h"
#include "map/MapStyle.h"
#include "plan/ShipPosition.h"
#include "search/RouteGraph.h"

#include <QPainterPath>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace passage::ui {

using core::LatLon;

namespace {

bool cancelled(const std::atomic<bool>* cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

/// Size of a Beaufort raster cell in pixels: fine enough that the BN bands
/// of the paper's field (a few degrees wide) have clean edges.
constexpr int kRasterCell_px = 2;
/// Land is also drawn into a coarse mask so arrows are not put on land.
constexpr int kMaskCell_px = 4;

void fillLand(QPainter& p, const MapScene& scene, const QColor& fill, const QPen& pen)
{
    const MapViewport& vp = scene.viewport;
    // Composed with the painter's own transform, so the coarse land mask
    // (a scaled painter) gets the same outlines.
    const QTransform toScreen = vp.planeToScreen() * p.transform();
    p.save();
    p.setPen(pen);
    p.setBrush(fill);
    for (const LandGeometry::Piece& piece : scene.land->pieces()) {
        MapRenderer::forEachWorldCopy(vp, piece.west_deg, piece.east_deg, [&](double offset) {
            p.setTransform(QTransform::fromTranslate(offset, 0.0) * toScreen);
            p.drawPath(piece.path(vp.projectionKind()));
        });
    }
    p.restore();
}

QImage landMask(const MapScene& scene)
{
    const QSize size = scene.viewport.size();
    QImage mask((size.width() + kMaskCell_px - 1) / kMaskCell_px, (size.height() + kMaskCell_px - 1) / kMaskCell_px,
                QImage::Format_Grayscale8);
    mask.fill(0);
    if (!scene.land || !scene.layers.land)
        return mask;
    QPainter p(&mask);
    p.scale(1.0 / kMaskCell_px, 1.0 / kMaskCell_px);
    fillLand(p, scene, Qt::white, Qt::NoPen);
    return mask;
}

bool onLand(const QImage& mask, const QPointF& screen)
{
    const int x = int(screen.x()) / kMaskCell_px;
    const int y = int(screen.y()) / kMaskCell_px;
    return mask.valid(x, y) && qGray(mask.pixel(x, y)) > 127;
}

bool paintBeaufort(QPainter& p, const MapScene& scene, const std::atomic<bool>* cancel)
{
    const MapViewport& vp = scene.viewport;
    const int cols = (vp.size().width() + kRasterCell_px - 1) / kRasterCell_px;
    const int rows = (vp.size().height() + kRasterCell_px - 1) / kRasterCell_px;
    QImage raster(cols, rows, QImage::Format_ARGB32);
    raster.fill(Qt::transparent);
    const double half = kRasterCell_px / 2.0;
    // The cell centres' longitudes depend only on the column and latitudes
    // only on the row; the colours only on the rounded BN.
    std::vector<double> lon(static_cast<std::size_t>(cols));
    for (int c = 0; c < cols; ++c)
        lon[std::size_t(c)] = core::normaliseLongitude(vp.toGeoUnwrapped({c * kRasterCell_px + half, half}).lon_deg);
    std::array<QRgb, 13> colours{};
    for (int bn = 0; bn <= 12; ++bn) {
        QColor colour = MapStyle::beaufortColour(bn);
        colour.setAlpha(MapStyle::kBeaufortAlpha);
        colours[std::size_t(bn)] = colour.rgba();
    }
    for (int r = 0; r < rows; ++r) {
        if (cancelled(cancel))
            return false;
        const double lat = vp.toGeoUnwrapped({half, r * kRasterCell_px + half}).lat_deg;
        auto* line = reinterpret_cast<QRgb*>(raster.scanLine(r));
        for (int c = 0; c < cols; ++c) {
            const double bn = scene.environment->at({lat, lon[std::size_t(c)]}, scene.environmentTime_s).beaufort;
            if (!std::isfinite(bn))
                continue;
            line[c] = colours[std::size_t(std::clamp(int(std::lround(bn)), 0, 12))];
        }
    }
    p.save();
    p.setRenderHint(QPainter::SmoothPixmapTransform, false);
    p.drawImage(QRectF(0, 0, cols * kRasterCell_px, rows * kRasterCell_px), raster);
    p.restore();
    return true;
}

void paintGraticule(QPainter& p, const MapScene& scene)
{
    const MapViewport& vp = scene.viewport;
    const double step = MapLegend::graticuleStep_deg(vp);
    const double w = vp.size().width();
    const double h = vp.size().height();
    p.save();
    QPen pen(MapStyle::graticule(), 1.0);
    pen.setCosmetic(true);
    p.setPen(pen);
    for (double lon = std::floor(vp.westEdge_deg() / step) * step; lon <= vp.eastEdge_deg(); lon += step) {
        const double x = vp.toScreenRaw(0.0, lon).x();
        p.drawLine(QPointF(x, 0), QPointF(x, h));
    }
    const double maxLat = vp.projection().maxLatitude_deg();
    const double south = std::max(-maxLat, vp.toGeo({0, h}).lat_deg);
    const double north = std::min(maxLat, vp.toGeo({0, 0}).lat_deg);
    for (double lat = std::floor(south / step) * step; lat <= north; lat += step) {
        if (lat < -maxLat)
            continue;
        const double y = vp.toScreenRaw(lat, 0.0).y();
        p.drawLine(QPointF(0, y), QPointF(w, y));
    }
    p.restore();
}

void paintArrow(QPainter& p, const QPointF& at, double dx, double dy)
{
    const QPointF tip = at + QPointF(dx, dy) / 2.0;
    const QPointF tail = at - QPointF(dx, dy) / 2.0;
    p.drawLine(tail, tip);
    const double len = std::hypot(dx, dy);
    if (len < 1e-6)
        return;
    const QPointF u(dx / len, dy / len);
    const QPointF n(-u.y(), u.x());
    const double head = std::min(6.0, 0.45 * len + 2.0);
    QPolygonF arrowHead;
    arrowHead << tip << tip - u * head + n * head * 0.5 << tip - u * head - n * head * 0.5;
    p.drawPolygon(arrowHead);
}

bool paintCurrents(QPainter& p, const MapScene& scene, const QImage& mask, const std::atomic<bool>* cancel)
{
    const MapViewport& vp = scene.viewport;
    const double spacing = MapLegend::kCurrentArrowSpacing_px;
    p.save();
    // Lighter than the routes: the arrows are background to the passage.
    QColor ink = MapStyle::currentArrow();
    ink.setAlpha(175);
    p.setPen(QPen(ink, 1.15));
    p.setBrush(ink);
    for (double y = spacing / 2.0; y < vp.size().height(); y += spacing) {
        if (cancelled(cancel)) {
            p.restore();
            return false;
        }
        for (double x = spacing / 2.0; x < vp.size().width(); x += spacing) {
            const QPointF at(x, y);
            if (onLand(mask, at))
                continue;
            const core::Conditions c = scene.environment->at(vp.toGeo(at), scene.environmentTime_s);
            const double speed = std::hypot(c.currentEast_mps, c.currentNorth_mps);
            if (!std::isfinite(speed) || speed < 1e-3)
                continue;
            const double len = std::min(MapLegend::currentArrowLength_px(speed), spacing * 0.95);
            paintArrow(p, at, c.currentEast_mps / speed * len, -c.currentNorth_mps / speed * len);
        }
    }
    p.restore();
    return true;
}

void paintGridNodes(QPainter& p, const MapScene& scene)
{
    const core::RouteGrid& grid = *scene.grid;
    const MapViewport& vp = scene.viewport;
    p.save();
    p.setPen(Qt::NoPen);
    for (int k = 0; k <= grid.stages(); ++k) {
        for (int i = grid.minLateral(k); i <= grid.maxLateral(k); ++i) {
            const QPointF s = vp.toScreen(grid.node(k, i));
            p.setBrush(grid.usable(k, i) ? MapStyle::gridNode() : QColor(0xcc, 0x22, 0x22));
            p.drawEllipse(s, 1.6, 1.6);
        }
    }
    p.restore();
}

QPolygonF screenPolyline(const MapViewport& vp, const std::vector<LatLon>& unwrapped, double offset)
{
    QPolygonF poly;
    poly.reserve(int(unwrapped.size()));
    for (const LatLon& q : unwrapped)
        poly << vp.toScreenRaw(q.lat_deg, q.lon_deg + offset);
    return poly;
}

void paintPolyline(QPainter& p, const MapViewport& vp, const std::vector<LatLon>& unwrapped, const QPen& casing,
                   const QPen& pen)
{
    if (unwrapped.size() < 2)
        return;
    double west = unwrapped.front().lon_deg, east = west;
    for (const LatLon& q : unwrapped) {
        west = std::min(west, q.lon_deg);
        east = std::max(east, q.lon_deg);
    }
    MapRenderer::forEachWorldCopy(vp, west, east, [&](double offset) {
        const QPolygonF poly = screenPolyline(vp, unwrapped, offset);
        if (casing.style() != Qt::NoPen) {
            p.setPen(casing);
            p.drawPolyline(poly);
        }
        p.setPen(pen);
        p.drawPolyline(poly);
    });
}

/// The base route as drawn: its stage points (~110 nm apart) densified so
/// the curve is smooth on screen, unwrapped round the central meridian.
std::vector<LatLon> baseRouteDrawn(const MapScene& scene)
{
    const std::vector<LatLon>& stages = scene.baseRoute;
    std::vector<LatLon> dense;
    for (std::size_t i = 0; i + 1 < stages.size(); ++i) {
        const std::vector<LatLon> piece = core::geodesicLine(stages[i], stages[i + 1], 4);
        dense.insert(dense.end(), piece.begin(), i + 2 == stages.size() ? piece.end() : piece.end() - 1);
    }
    return unwrapPath(dense, scene.viewport.centralMeridian_deg());
}

void paintBaseRoute(QPainter& p, const MapScene& scene)
{
    if (scene.baseRoute.size() < 2)
        return;
    const std::vector<LatLon> unwrapped = baseRouteDrawn(scene);
    QPen casing(QColor(255, 255, 255, 200), 4.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    QPen pen(MapStyle::baseRoute(), 2.2, Qt::CustomDashLine, Qt::FlatCap, Qt::RoundJoin);
    pen.setDashPattern({4.0, 2.5});
    p.save();
    paintPolyline(p, scene.viewport, unwrapped, casing, pen);
    p.restore();
}

/// The rings of an area as one screen path (holes by the odd-even rule),
/// longitudes unwrapped round the central meridian, moved by `offset` degrees.
QPainterPath areaPath(const MapViewport& vp, const core::PlanArea& area, double offset)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    for (const std::vector<LatLon>& ring : area.rings) {
        if (ring.size() < 3)
            continue;
        path.addPolygon(screenPolyline(vp, unwrapPath(ring, vp.centralMeridian_deg()), offset));
        path.closeSubpath();
    }
    return path;
}

void lonSpan(const std::vector<LatLon>& unwrapped, double& west, double& east)
{
    for (const LatLon& q : unwrapped) {
        west = std::min(west, q.lon_deg);
        east = std::max(east, q.lon_deg);
    }
}

void paintClosedArea(QPainter& p, const MapViewport& vp, const core::PlanArea& area)
{
    if (area.rings.empty() || area.rings.front().size() < 3)
        return;
    double west = 1e9, east = -1e9;
    lonSpan(unwrapPath(area.rings.front(), vp.centralMeridian_deg()), west, east);
    const QColor colour = MapStyle::closedArea();
    const QString name = QStringLiteral("Closed: ") + QString::fromStdString(area.name);
    MapRenderer::forEachWorldCopy(vp, west, east, [&](double offset) {
        const QPainterPath path = areaPath(vp, area, offset);
        p.setPen(Qt::NoPen);
        p.setBrush(MapRenderer::closedAreaFill(colour));
        p.drawPath(path);
        p.setBrush(MapRenderer::closedAreaHatch(colour));
        p.drawPath(path);
        p.setPen(QPen(colour, 1.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        // The name inside when it fits, so the area explains itself.
        const QRectF box = path.boundingRect();
        const double width = MapLegend::textWidth(name, 11, true);
        if (!area.name.empty() && box.width() > width + 12 && box.height() > 24)
            MapLegend::paintHaloText(p, QPointF(box.center().x() - width / 2, box.center().y() + 4), name,
                                     colour.darker(150), 11, true);
    });
}

/// A dot (open) or a no-entry ring (closed) where a canal is too short on
/// screen for its line to be seen.
void paintCanalMark(QPainter& p, const QPointF& at, const core::PlanCanal& canal)
{
    const double r = MapRenderer::kCanalMarkRadius_px;
    if (canal.open) {
        p.setPen(QPen(Qt::white, 1.5));
        p.setBrush(MapStyle::canalOpen());
        p.drawEllipse(at, r, r);
        return;
    }
    p.setPen(QPen(MapStyle::canalClosed(), 2.2));
    p.setBrush(Qt::white);
    p.drawEllipse(at, r, r);
    p.drawLine(at + QPointF(-r * 0.7, r * 0.7), at + QPointF(r * 0.7, -r * 0.7));
}

double screenLength(const QPolygonF& line)
{
    double length = 0.0;
    for (int i = 0; i + 1 < line.size(); ++i)
        length += std::hypot(line[i + 1].x() - line[i].x(), line[i + 1].y() - line[i].y());
    return length;
}

void paintCanal(QPainter& p, const MapViewport& vp, const core::PlanCanal& canal)
{
    if (canal.path.empty())
        return;
    const std::vector<LatLon> unwrapped = unwrapPath(canal.path, vp.centralMeridian_deg());
    double west = 1e9, east = -1e9;
    lonSpan(unwrapped, west, east);
    const double width = canal.used ? MapRenderer::kCanalUsedWidth_px : MapRenderer::kCanalWidth_px;
    const QPen casing(QColor(255, 255, 255, 210), width + 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    QPen pen(canal.open ? MapStyle::canalOpen() : MapStyle::canalClosed(), width, Qt::SolidLine,
             canal.open ? Qt::RoundCap : Qt::FlatCap, Qt::RoundJoin);
    if (!canal.open)
        pen.setDashPattern(MapRenderer::closedCanalDashes());
    const QString name = QString::fromStdString(canal.name) + (canal.open ? QString() : QStringLiteral(" (closed)"));
    MapRenderer::forEachWorldCopy(vp, west, east, [&](double offset) {
        const QPolygonF line = screenPolyline(vp, unwrapped, offset);
        if (line.size() >= 2) {
            p.setPen(casing);
            p.drawPolyline(line);
            p.setPen(pen);
            p.drawPolyline(line);
        }
        const QRectF box = line.boundingRect();
        if (screenLength(line) < MapRenderer::kCanalMarkMinLength_px)
            paintCanalMark(p, box.center(), canal);
        // The name beside the canal's east end, clear of its line and mark.
        if (!canal.name.empty())
            MapLegend::paintHaloText(p, QPointF(std::max(box.right(), box.center().x() + MapRenderer::kCanalMarkRadius_px)
                                                    + 5.0, box.center().y() + 4.0),
                                     name, canal.open ? MapStyle::canalOpen() : MapStyle::canalClosed(), 10, true);
    });
}

/// The closed areas, then the canals over them: above the land, under the
/// base route and the routes.
void paintSeaRouteFeatures(QPainter& p, const MapScene& scene)
{
    if (!scene.seaRoute)
        return;
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    for (const core::PlanArea& area : scene.seaRoute->closedAreas)
        paintClosedArea(p, scene.viewport, area);
    // Closed canals first: an open one drawn over them stays whole.
    for (bool open : {false, true})
        for (const core::PlanCanal& canal : scene.seaRoute->canals)
            if (canal.open == open)
                paintCanal(p, scene.viewport, canal);
    p.restore();
}

void paintRoutes(QPainter& p, const MapScene& scene)
{
    const MapViewport& vp = scene.viewport;
    p.save();
    for (const MapRenderer::DrawnRoute& route : MapRenderer::drawnRoutes(scene)) {
        QColor colour = route.colour;
        if (scene.stale)
            colour.setAlpha(route.selected ? 120 : 110);
        const int casingAlpha = scene.stale ? 90 : (route.selected ? 220 : 190);
        QPen casing(QColor(255, 255, 255, casingAlpha), route.selected ? 6.0 : 4.6, Qt::SolidLine, Qt::RoundCap,
                    Qt::RoundJoin);
        QPen pen(colour, route.selected ? 3.2 : 2.4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
        if (route.imported) {
            pen.setCapStyle(Qt::FlatCap);
            pen.setDashPattern({5.0, 2.0, 1.0, 2.0});
        }
        double west = 1e9, east = -1e9;
        for (const QPointF& q : route.screen) {
            west = std::min(west, vp.toGeoUnwrapped(q).lon_deg);
            east = std::max(east, vp.toGeoUnwrapped(q).lon_deg);
        }
        MapRenderer::forEachWorldCopy(vp, west, east, [&](double offset) {
            const QPolygonF line = route.screen.translated(offset * vp.pixelsPerDegree(), 0.0);
            p.setPen(casing);
            p.drawPolyline(line);
            p.setPen(pen);
            p.drawPolyline(line);
        });
    }
    p.restore();
}

/// Each route's ship at scene.environmentTime_s, as an ECDIS draws a
/// vessel: a ring in the route's colour with a white centre (it stands out on
/// its own line) and a heading line along its course; once arrived, the ring
/// alone. The selected route's ship says what the engine and ship do there.
void paintShipPositions(QPainter& p, const MapScene& scene)
{
    const double t_h = scene.environmentTime_s / 3600.0;
    if (!(t_h > 0.0))
        return;
    const MapViewport& vp = scene.viewport;
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    for (const MapRenderer::DrawnRoute& route : MapRenderer::drawnRoutes(scene)) {
        const core::StrategyResult* result = scene.plan->find(route.strategy);
        const auto ship = result ? core::shipPositionAt(*result, t_h) : std::nullopt;
        if (!ship)
            continue;
        // The screen direction of the course, from a point 10 km ahead
        // unwrapped beside the ship (right on Mercator and equirectangular,
        // and across 180°).
        const LatLon ahead = core::geodesicDirect(ship->position, ship->course_deg, 10000.0);
        const double lon = vp.unwrap(ship->position.lon_deg);
        const QPointF at = vp.toScreenRaw(ship->position.lat_deg, lon);
        const QPointF next =
            vp.toScreenRaw(ahead.lat_deg, lon + core::longitudeDifference(ship->position.lon_deg, ahead.lon_deg));
        QPointF d = next - at;
        const double len = std::hypot(d.x(), d.y());
        d = len > 1e-9 ? d / len : QPointF(0.0, -1.0);
        QColor colour = route.colour;
        if (scene.stale)
            colour.setAlpha(140);
        const double radius = MapRenderer::kShipMarkerRadius_px;
        MapRenderer::forEachWorldCopy(vp, lon, lon, [&](double offset) {
            const QPointF c = at + QPointF(offset * vp.pixelsPerDegree(), 0.0);
            if (!ship->arrived) {
                p.setPen(QPen(QColor(255, 255, 255, 220), 4.5, Qt::SolidLine, Qt::RoundCap));
                p.drawLine(c + d * radius, c + d * (radius + MapRenderer::kShipHeadingLine_px));
                // Darker than the route so it reads on the route's own line.
                p.setPen(QPen(MapRenderer::shipHeadingColour(colour), 2.4, Qt::SolidLine, Qt::RoundCap));
                p.drawLine(c + d * radius, c + d * (radius + MapRenderer::kShipHeadingLine_px));
            }
            p.setPen(QPen(QColor(255, 255, 255, 230), 1.0));
            p.setBrush(colour);
            p.drawEllipse(c, radius + 2.5, radius + 2.5);
            p.setPen(Qt::NoPen);
            p.setBrush(Qt::white);
            p.drawEllipse(c, radius - 2.0, radius - 2.0);
        });
        if (route.selected && !ship->arrived) {
            QString label = QStringLiteral("%1 kn").arg(ship->sog_kn, 0, 'f', 1);
            if (ship->rpm > 0.0)
                label = QStringLiteral("%1 rpm, ").arg(ship->rpm, 0, 'f', 1) + label;
            const QPointF n(-d.y(), d.x());
            const QPointF where = at + n * (radius + 14.0) * (n.y() >= 0 ? 1.0 : -1.0);
            MapLegend::paintHaloText(p, where + QPointF(-MapLegend::textWidth(label, 11, true) / 2.0, 8.0), label,
                                     colour.darker(140), 11, true);
        }
    }
    p.restore();
}

void paintClosedLegs(QPainter& p, const MapScene& scene, const std::vector<MapRenderer::ClosedLeg>& closed)
{
    if (closed.empty())
        return;
    const MapViewport& vp = scene.viewport;
    QColor colour = MapStyle::closedLeg();
    colour.setAlpha(200);
    p.save();
    p.setPen(QPen(colour, 1.8, Qt::SolidLine, Qt::RoundCap));
    for (const MapRenderer::ClosedLeg& leg : closed) {
        const double lon = vp.unwrap(leg.from.lon_deg);
        const QPointF a = vp.toScreenRaw(leg.from.lat_deg, lon);
        const QPointF b = vp.toScreenRaw(leg.to.lat_deg, lon + core::longitudeDifference(leg.from.lon_deg, leg.to.lon_deg));
        MapRenderer::forEachWorldCopy(vp, lon, lon, [&](double offset) {
            const QPointF shift(offset * vp.pixelsPerDegree(), 0.0);
            p.drawLine(a + shift, b + shift);
        });
    }
    p.restore();
}

void paintMarker(QPainter& p, const MapViewport& vp, const core::Port& port, const QColor& colour, bool square)
{
    const QPointF s = vp.toScreen(port.position);
    p.save();
    p.setPen(QPen(Qt::white, 2.0));
    p.setBrush(colour);
    if (square)
        p.drawRect(QRectF(s.x() - 6, s.y() - 6, 12, 12));
    else
        p.drawEllipse(s, 6.5, 6.5);
    p.restore();
    if (port.name.empty())
        return;
    // Put the name on the side with room, so a port at the edge stays readable.
    const QString name = QString::fromStdString(port.name);
    const double width = MapLegend::textWidth(name, 12, true);
    const bool left = s.x() + 10 + width > vp.size().width() - 4;
    MapLegend::paintHaloText(p, s + QPointF(left ? -10 - width : 10, -8), name, colour.darker(130), 12, true);
}

} // namespace

void MapRenderer::forEachWorldCopy(const MapViewport& vp, double west_deg, double east_deg,
                                   const std::function<void(double)>& draw)
{
    const double viewWest = vp.westEdge_deg();
    const double viewEast = vp.eastEdge_deg();
    const int first = int(std::floor((viewWest - east_deg) / 360.0));
    const int last = int(std::ceil((viewEast - west_deg) / 360.0));
    for (int k = first; k <= last; ++k) {
        const double offset = 360.0 * k;
        if (east_deg + offset >= viewWest && west_deg + offset <= viewEast)
            draw(offset);
    }
}

std::vector<MapRenderer::DrawnRoute> MapRenderer::drawnRoutes(const MapScene& scene)
{
    std::vector<DrawnRoute> routes;
    if (!scene.plan)
        return routes;
    const MapViewport& vp = scene.viewport;
    const core::StrategyResult* selected = nullptr;
    for (const core::StrategyResult& r : scene.plan->results) {
        if (!r.feasible || r.legs.empty())
            continue;
        if (!(MapStyle::isImportedStrategy(r.name()) ? scene.layers.importedRoutes : scene.layers.routes))
            continue;
        if (r.name() == scene.selectedStrategy) {
            selected = &r;
            continue;
        }
        // The baselines sail the base route, already drawn red and dashed.
        if (MapStyle::isGreatCircleStrategy(r.name()))
            continue;
        routes.push_back({r.name(), screenPolyline(vp, routePoints(r, vp.centralMeridian_deg()), 0.0),
                          MapStyle::strategyColour(r.name()), false, MapStyle::isImportedStrategy(r.name())});
    }
    if (selected)
        routes.push_back({selected->name(), screenPolyline(vp, routePoints(*selected, vp.centralMeridian_deg()), 0.0),
                          MapStyle::selectedRoute(), true, MapStyle::isImportedStrategy(selected->name())});

    // Routes often share stretches (two strategies choosing the same nodes).
    // Where a waypoint coincides with another route's, move it sideways by a
    // few pixels, one side per route, as transit maps do, so every route
    // stays visible; the selected route keeps its true place.
    const std::vector<QPolygonF> original = [&] {
        std::vector<QPolygonF> o;
        for (const DrawnRoute& r : routes)
            o.push_back(r.screen);
        return o;
    }();
    int side = 0;
    for (std::size_t k = 0; k < routes.size(); ++k) {
        if (routes[k].selected)
            continue;
        const double shift = (side % 2 == 0 ? 1.0 : -1.0) * kSharedRouteOffset_px * (1 + side / 2);
        ++side;
        QPolygonF& line = routes[k].screen;
        const QPolygonF& base = original[k];
        for (int i = 0; i < base.size(); ++i) {
            bool shared = false;
            for (std::size_t m = 0; m < routes.size() && !shared; ++m) {
                if (m == k)
                    continue;
                for (const QPointF& q : original[m])
                    if (std::hypot(q.x() - base[i].x(), q.y() - base[i].y()) < 1.5) {
                        shared = true;
                        break;
                    }
            }
            if (!shared)
                continue;
            const QPointF prev = base[std::max(0, i - 1)];
            const QPointF next = base[std::min(int(base.size()) - 1, i + 1)];
            const QPointF d = next - prev;
            const double len = std::hypot(d.x(), d.y());
            if (len < 1e-9)
                continue;
            line[i] = base[i] + QPointF(-d.y() / len, d.x() / len) * shift;
        }
    }
    return routes;
}

std::vector<MapRenderer::ClosedLeg> MapRenderer::closedLegs(const MapScene& scene)
{
    if (!scene.limits.any() || !scene.limitGraph || !scene.environment)
        return {};
    return core::closedLegs(*scene.limitGraph, scene.limits, *scene.environment, scene.environmentTime_s);
}

QBrush MapRenderer::closedAreaFill(const QColor& colour)
{
    QColor c = colour;
    c.setAlpha(48);
    return QBrush(c);
}

QBrush MapRenderer::closedAreaHatch(const QColor& colour)
{
    QColor c = colour;
    c.setAlpha(120);
    return QBrush(c, Qt::BDiagPattern);
}

namespace {

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const QPointF q = a + t * ab;
    return std::hypot(p.x() - q.x(), p.y() - q.y());
}

/// Screen distance from a point to a canal, over the world copies near it.
double distanceToCanal(const MapViewport& vp, const core::PlanCanal& canal, const QPointF& screen)
{
    const std::vector<LatLon> unwrapped = unwrapPath(canal.path, vp.centralMeridian_deg());
    double best = std::numeric_limits<double>::infinity();
    for (double offset : {-360.0, 0.0, 360.0}) {
        const QPolygonF line = screenPolyline(vp, unwrapped, offset);
        if (line.size() == 1)
            best = std::min(best, std::hypot(screen.x() - line[0].x(), screen.y() - line[0].y()));
        for (int i = 0; i + 1 < line.size(); ++i)
            best = std::min(best, distanceToSegment(screen, line[i], line[i + 1]));
    }
    return best;
}

QString canalReadout(const core::PlanCanal& canal)
{
    const QString name = QString::fromStdString(canal.name);
    if (canal.open)
        return name + (canal.used ? QStringLiteral(": open, on the base route") : QStringLiteral(": open"));
    const QString why = QString::fromStdString(canal.whyClosed);
    // The core's reasons usually begin with the canal's name already.
    if (why.startsWith(name))
        return why;
    return name + QStringLiteral(" closed") + (why.isEmpty() ? QString() : QStringLiteral(": ") + why);
}

} // namespace

QString MapRenderer::seaRouteFeatureAt(const MapScene& scene, const QPointF& screen, double radius_px)
{
    if (!scene.layers.canalsAndClosedAreas || !scene.seaRoute)
        return {};
    const MapViewport& vp = scene.viewport;
    const core::PlanCanal* nearest = nullptr;
    double best = radius_px;
    for (const core::PlanCanal& canal : scene.seaRoute->canals) {
        if (canal.path.empty())
            continue;
        const double d = distanceToCanal(vp, canal, screen);
        if (d <= best) {
            best = d;
            nearest = &canal;
        }
    }
    if (nearest)
        return canalReadout(*nearest);
    for (const core::PlanArea& area : scene.seaRoute->closedAreas)
        for (double offset : {-360.0, 0.0, 360.0})
            if (areaPath(vp, area, offset).contains(screen))
                return QStringLiteral("Closed area: ") + QString::fromStdString(area.name);
    return {};
}

namespace {

/// The lon/lat box of the paths (unwrapped from `reference`), widened by a
/// fifth of its size and at least 3° each way: what counts as beside the voyage.
QRectF nearVoyage(const std::vector<std::vector<LatLon>>& paths, double reference)
{
    double south = 90.0, north = -90.0, west = 1e9, east = -1e9;
    for (const std::vector<LatLon>& path : paths)
        for (const LatLon& p : unwrapPath(path, reference)) {
            south = std::min(south, p.lat_deg);
            north = std::max(north, p.lat_deg);
            west = std::min(west, p.lon_deg);
            east = std::max(east, p.lon_deg);
        }
    const double dLon = std::max(3.0, 0.2 * (east - west));
    const double dLat = std::max(3.0, 0.2 * (north - south));
    return QRectF(QPointF(west - dLon, south - dLat), QPointF(east + dLon, north + dLat));
}

/// What the view of the whole voyage must hold, each path starting near
/// the departure (MapViewport::fitVoyage unwraps them from it).
std::vector<std::vector<LatLon>> voyagePaths(const MapScene& scene)
{
    std::vector<std::vector<LatLon>> paths;
    std::vector<LatLon> spine{scene.departure.position};
    spine.insert(spine.end(), scene.baseRoute.begin(), scene.baseRoute.end());
    spine.push_back(scene.arrival.position);
    paths.push_back(std::move(spine));
    // The routes of a stale plan may belong to other ports: they do not widen the view.
    if (scene.plan && !scene.stale)
        for (const core::StrategyResult& r : scene.plan->results)
            if (r.feasible && !r.legs.empty())
                paths.push_back(MapRenderer::routePoints(r, scene.departure.position.lon_deg));
    // Canals and closed areas beside the voyage (Kiel beside Rotterdam), not
    // those of another ocean the plan also lists.
    if (scene.seaRoute && scene.layers.canalsAndClosedAreas) {
        const QRectF near = nearVoyage(paths, scene.departure.position.lon_deg);
        const auto add = [&](const std::vector<LatLon>& points) {
            const std::vector<LatLon> unwrapped = unwrapPath(points, scene.departure.position.lon_deg);
            if (!unwrapped.empty() && near.contains(QPointF(unwrapped.front().lon_deg, unwrapped.front().lat_deg)))
                paths.push_back(points);
        };
        for (const core::PlanCanal& canal : scene.seaRoute->canals)
            add(canal.path);
        for (const core::PlanArea& area : scene.seaRoute->closedAreas)
            if (!area.rings.empty())
                add(area.rings.front());
    }
    // The corridor's outer nodes, so the routes the search may take are in view.
    if (scene.grid) {
        const core::RouteGrid& grid = *scene.grid;
        std::vector<LatLon> left, right;
        for (int k = 0; k <= grid.stages(); ++k) {
            left.push_back(grid.node(k, grid.minLateral(k)));
            right.push_back(grid.node(k, grid.maxLateral(k)));
        }
        paths.push_back(std::move(left));
        paths.push_back(std::move(right));
    }
    return paths;
}

} // namespace

std::vector<QPolygonF> MapRenderer::voyageOnScreen(const MapScene& scene)
{
    const MapViewport& vp = scene.viewport;
    std::vector<QPolygonF> shown;
    shown.push_back(QPolygonF({vp.toScreen(scene.departure.position)}));
    shown.push_back(QPolygonF({vp.toScreen(scene.arrival.position)}));
    if (scene.layers.baseRoute && scene.baseRoute.size() >= 2)
        shown.push_back(screenPolyline(vp, baseRouteDrawn(scene), 0.0));
    for (DrawnRoute& r : drawnRoutes(scene))
        shown.push_back(std::move(r.screen));
    return shown;
}

MapViewport MapRenderer::voyageView(const MapScene& scene)
{
    const std::vector<std::vector<LatLon>> paths = voyagePaths(scene);
    const QSize size = scene.viewport.size();
    const ProjectionKind kind = scene.viewport.projectionKind();
    const QRectF legend = MapLegend::framingRect(scene);
    if (legend.isEmpty())
        return MapViewport::fitVoyage(paths, size, kind);
    const double gap = 4.0;
    const QRectF above(0.0, 0.0, size.width(), std::max(1.0, legend.top() - gap));
    const QRectF beside(legend.right() + gap, 0.0, std::max(1.0, size.width() - legend.right() - gap), size.height());
    const MapViewport overLegend = MapViewport::fitVoyage(paths, size, kind, above);
    const MapViewport besideLegend = MapViewport::fitVoyage(paths, size, kind, beside);
    return overLegend.pixelsPerDegree() >= besideLegend.pixelsPerDegree() ? overLegend : besideLegend;
}

std::vector<LatLon> MapRenderer::routePoints(const core::StrategyResult& result, double centralMeridian_deg)
{
    std::vector<LatLon> points;
    if (result.legs.empty())
        return points;
    points.reserve(result.legs.size() + 1);
    points.push_back(result.legs.front().from);
    for (const core::Leg& leg : result.legs)
        points.push_back(leg.to);
    return unwrapPath(points, centralMeridian_deg);
}

bool MapRenderer::paint(QPainter& p, const MapScene& scene, const std::atomic<bool>* cancel)
{
    const MapViewport& vp = scene.viewport;
    const QRectF frame(QPointF(0, 0), QSizeF(vp.size()));
    p.save();
    p.setClipRect(frame);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    p.fillRect(frame, MapStyle::sea());

    if (scene.layers.beaufort && scene.environment && !paintBeaufort(p, scene, cancel)) {
        p.restore();
        return false;
    }
    if (cancelled(cancel)) {
        p.restore();
        return false;
    }
    if (scene.layers.land && scene.land) {
        QPen coast(MapStyle::coast(), 1.0);
        coast.setCosmetic(true);
        fillLand(p, scene, MapStyle::land(), coast);
    }
    if (scene.layers.graticule)
        paintGraticule(p, scene);
    if (scene.layers.currents && scene.environment) {
        const QImage mask = landMask(scene);
        if (!paintCurrents(p, scene, mask, cancel)) {
            p.restore();
            return false;
        }
    }
    if (scene.layers.gridNodes && scene.grid)
        paintGridNodes(p, scene);
    // Judged once per picture: the layer draws them and the legend counts them.
    const std::vector<ClosedLeg> closed = scene.layers.closedLegs ? closedLegs(scene) : std::vector<ClosedLeg>();
    paintClosedLegs(p, scene, closed);
    if (scene.layers.canalsAndClosedAreas)
        paintSeaRouteFeatures(p, scene);
    if (scene.layers.baseRoute)
        paintBaseRoute(p, scene);
    if ((scene.layers.routes || scene.layers.importedRoutes) && scene.plan)
        paintRoutes(p, scene);
    if (scene.layers.markers) {
        paintMarker(p, vp, scene.departure, MapStyle::departure(), false);
        paintMarker(p, vp, scene.arrival, MapStyle::arrival(), true);
    }
    if (scene.layers.shipPositions && scene.plan)
        paintShipPositions(p, scene);
    if (scene.layers.graticule)
        MapLegend::paintGraticuleLabels(p, scene);
    if (scene.layers.legend)
        MapLegend::paint(p, scene, closed.size());
    p.restore();
    return !cancelled(cancel);
}

QImage MapRenderer::render(const MapScene& scene, const std::atomic<bool>* cancel)
{
    QImage image(scene.viewport.size(), QImage::Format_ARGB32_Premultiplied);
    // 96 DPI (3780 dots per metre) so text sizes match on every machine.
    image.setDotsPerMeterX(3780);
    image.setDotsPerMeterY(3780);
    image.fill(MapStyle::sea());
    QPainter p(&image);
    if (!paint(p, scene, cancel))
        return {};
    p.end();
    return image;
}

} // namespace passage::ui
