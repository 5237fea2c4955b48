#pragma once

#include "map/MapScene.h"

#include <QPainter>
#include <QPolygonF>
#include <QString>
#include <QStringList>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace passage::ui {

/// The map's annotations: graticule labels and the legend box (Beaufort
/// scale, current arrow, base route, one entry per route, canals and
/// closed areas). They are part
/// of the picture so exported maps and screenshots explain themselves.
class MapLegend {
public:
    /// `closedLegs`: how many legs the limits close at the scene's time
    /// (MapRenderer::closedLegs), counted in the legend when limits are set.
    static void paint(QPainter& p, const MapScene& scene, std::size_t closedLegs);
    static void paintGraticuleLabels(QPainter& p, const MapScene& scene);
    /// How the legend fits beside the voyage.
    enum class Fit {
        Full,       ///< everything: weather lines, scales, every line entry
        Compact,    ///< the first weather line, the Beaufort scale and the line entries
        Collapsed,  ///< a one-line tab; the Layers panel's Legend shows it again
    };
    struct Placement {
        QRectF box;   ///< empty when the legend is off or has nothing to say
        Fit fit = Fit::Full;
    };
    /// Where paint() puts the legend, on the screen of scene.viewport: the
    /// first corner (bottom left, bottom right, top left, top right) where
    /// the full legend covers nothing of MapRenderer::voyageOnScreen (the
    /// ports with a margin, the base route and the routes), else the first
    /// where the compact one does, else the collapsed tab in the corner
    /// that covers least. The full legend is not used when it would take
    /// more than 45 % of the map's height or width (a laptop's map).
    static Placement placement(const MapScene& scene, std::size_t closedLegs);
    static QRectF boxRect(const MapScene& scene, std::size_t closedLegs) { return placement(scene, closedLegs).box; }
    /// The full legend at the bottom left, whatever it covers: the box the
    /// whole-voyage view is framed beside (MapRenderer::voyageView).
    static QRectF framingRect(const MapScene& scene);
    /// Whether `box` (grown by `margin_px`) covers a point or crosses a
    /// line of `shown` (MapRenderer::voyageOnScreen).
    static bool covers(const QRectF& box, const std::vector<QPolygonF>& shown, double margin_px = 6.0);
    /// The labels of the legend's line entries, top to bottom: the base
    /// route, the routes, the canals and closed areas, the closed legs.
    static QStringList lineLabels(const MapScene& scene, std::size_t closedLegs);

    /// Text with a white halo, readable over any colour.
    static void paintHaloText(QPainter& p, const QPointF& baseline, const QString& text, const QColor& colour,
                              int pixelSize, bool bold = false);

    static double textWidth(const QString& text, int pixelSize, bool bold = false);

    /// The legend's account of the weather shown: the time the fields are
    /// sampled at ("Weather at T+36.0 h · 2026-06-02 12:00 UTC", or that the
    /// field is steady) and where they come from (the files and what each
    /// gives, or the analytic field). Empty without an environment.
    static QStringList weatherLines(const MapScene& scene);
    /// The departure time of what is shown, POSIX seconds: the voyage's, or
    /// the one a forecast that varies in time chose; nothing when neither
    /// says (a steady field without a departure_time).
    static std::optional<std::int64_t> departureUtc(const MapScene& scene);
    /// "T+36.0 h · 2026-06-02 12:00 UTC" (without a departure, "T+36.0 h"):
    /// the time bar's and the legend's one wording of a time.
    static QString timeShown(double time_h, std::optional<std::int64_t> departure_utc);
    /// Whether the scene's environment has currents at all (the paper's gyre,
    /// a current file): without, the legend shows no current scale.
    static bool hasCurrents(const MapScene& scene);

    /// Graticule spacing that keeps lines roughly 60–150 px apart.
    static double graticuleStep_deg(const MapViewport& viewport);
    /// "40°N", "170°W", "180°".
    static QString latitudeLabel(double lat_deg);
    static QString longitudeLabel(double lon_deg);

    static constexpr double kCurrentArrowSpacing_px = 48.0;
    /// Arrow length for a current speed: 0.2 m/s (the paper's gyre) is 22 px.
    static double currentArrowLength_px(double speed_mps) { return 110.0 * speed_mps; }
};

} // namespace passage::ui
