#pragma once

#include "map/MapScene.h"
#include "plan/DerivedResults.h"

#include <QBrush>
#include <QImage>
#include <QList>
#include <QPainter>
#include <QPolygonF>

#include <atomic>
#include <functional>

namespace passage::ui {

/// Paints a MapScene. The one drawing path used by the window, the PNG and
/// SVG export, the headless screenshot and the screenshot tests; it needs
/// no widget and runs on any thread.
class MapRenderer {
public:
    /// Paints the whole map onto `painter` (an image or an SVG generator),
    /// sized as scene.viewport.size(). Returns false when cancelled, which is
    /// checked between layers and between raster rows.
    static bool paint(QPainter& painter, const MapScene& scene, const std::atomic<bool>* cancel = nullptr);

    /// Renders into a new ARGB32 image of the viewport's size at 96 DPI.
    /// A null image when cancelled.
    static QImage render(const MapScene& scene, const std::atomic<bool>* cancel = nullptr);

    /// A route as painted: screen polyline (at the central copy of the
    /// world), colour, and whether it is the selected one (drawn last).
    struct DrawnRoute {
        std::string strategy;
        QPolygonF screen;
        QColor colour;
        bool selected = false;
        bool imported = false;   ///< an imported route: drawn dash-dot
    };
    /// The ship marker of the time bar: a ring around this radius (white
    /// inside 2 px less, the route's colour out to 2.5 px more) and a heading
    /// line this long beyond it, in shipHeadingColour().
    static constexpr double kShipMarkerRadius_px = 6.0;
    static constexpr double kShipHeadingLine_px = 14.0;
    static QColor shipHeadingColour(const QColor& route) { return route.darker(170); }
    /// How far a route is moved aside where it shares waypoints with another.
    static constexpr double kSharedRouteOffset_px = 5.0;
    /// The routes of the scene's plan in painting order (the great-circle
    /// baselines are left out unless selected; the selected route comes last).
    static std::vector<DrawnRoute> drawnRoutes(const MapScene& scene);

    /// Canals: open ones a solid canalOpen() line this wide, closed ones
    /// dashed canalClosed(); each with a white casing 2 px wider. One the
    /// base route uses is a band wider than a route with its casing, so it
    /// shows on both sides of the routes that sail through it. A canal shorter on screen than
    /// kCanalMarkMinLength_px gets a mark at its middle (a dot, or a no-entry
    /// ring when closed) so it shows at any scale.
    static constexpr double kCanalWidth_px = 4.5;
    static constexpr double kCanalUsedWidth_px = 9.0;
    static constexpr double kCanalMarkMinLength_px = 14.0;
    static constexpr double kCanalMarkRadius_px = 6.0;
    static QList<qreal> closedCanalDashes() { return {2.0, 1.4}; }
    /// A closed area: this translucent fill, then a hatch, then an outline.
    static QBrush closedAreaFill(const QColor& colour);
    static QBrush closedAreaHatch(const QColor& colour);

    /// The text the hover read-out gives for what is under a screen point:
    /// the nearest canal within `radius_px` ("Kiel Canal closed: the ship
    /// does not fit (…)", "Suez Canal: open, on the base route"), else the
    /// closed area the point lies in ("Closed area: …"); empty for neither
    /// or when the layer is off.
    static QString seaRouteFeatureAt(const MapScene& scene, const QPointF& screen, double radius_px = 8.0);

    /// The view that shows the scene's whole voyage: the departure, the
    /// arrival, the base route, the routes drawn and the corridor's edges,
    /// fitted (MapViewport::fitVoyage) beside or above the legend box,
    /// whichever shows it larger, so the legend covers none of it.
    static MapViewport voyageView(const MapScene& scene);

    /// What of the voyage is on the screen of scene.viewport, as the map
    /// draws it (the world copy at offset 0): the departure and the arrival
    /// (one point each, first and second), the base route and every route
    /// drawn. The legend is placed so it covers none of it.
    static std::vector<QPolygonF> voyageOnScreen(const MapScene& scene);

    /// The legs of the scene's limit graph that its limits close at the
    /// time shown, judged by core (plan/DerivedResults closedLegs); after a
    /// run the graph is the one the plan was solved on, so the map draws
    /// and counts the legs the planner closed.
    using ClosedLeg = core::ClosedLeg;
    static std::vector<ClosedLeg> closedLegs(const MapScene& scene);

    /// The route of a result as drawn: leg end points with longitudes
    /// unwrapped around the central meridian.
    static std::vector<core::LatLon> routePoints(const core::StrategyResult& result, double centralMeridian_deg);

    /// Calls `draw(offset)` for each whole-turn offset (…, −360, 0, 360, …)
    /// at which the longitude span [west, east] is visible.
    static void forEachWorldCopy(const MapViewport& viewport, double west_deg, double east_deg,
                                 const std::function<void(double offset_deg)>& draw);
};

} // namespace passage::ui
