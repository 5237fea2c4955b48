#include "map/MapLegend.h"

#include "util/UtcTime.h"
#include "map/MapRenderer.h"
#include "map/MapStyle.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPainterPath>

#include <array>
#include <cmath>
#include <optional>

namespace passage::ui {

namespace {

QFont mapFont(int pixelSize, bool bold)
{
    QFont f(MapStyle::fontFamily());
    f.setPixelSize(pixelSize);
    f.setBold(bold);
    f.setHintingPreference(QFont::PreferNoHinting);
    return f;
}

} // namespace

void MapLegend::paintHaloText(QPainter& p, const QPointF& baseline, const QString& text, const QColor& colour,
                              int pixelSize, bool bold)
{
    QPainterPath path;
    path.addText(baseline, mapFont(pixelSize, bold), text);
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(QPen(QColor(255, 255, 255, 225), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    p.drawPath(path);
    p.restore();
}

double MapLegend::textWidth(const QString& text, int pixelSize, bool bold)
{
    return QFontMetricsF(mapFont(pixelSize, bold)).horizontalAdvance(text);
}

double MapLegend::graticuleStep_deg(const MapViewport& viewport)
{
    static const std::array<double, 9> steps = {1, 2, 5, 10, 15, 20, 30, 45, 90};
    for (double s : steps)
        if (s * viewport.pixelsPerDegree() >= 60.0)
            return s;
    return 90.0;
}

QString MapLegend::latitudeLabel(double lat_deg)
{
    const long v = std::lround(lat_deg);
    if (v == 0)
        return QStringLiteral("0°");
    return QStringLiteral("%1°%2").arg(std::labs(v)).arg(v > 0 ? QLatin1Char('N') : QLatin1Char('S'));
}

QString MapLegend::longitudeLabel(double lon_deg)
{
    const long v = std::lround(core::normaliseLongitude(lon_deg));
    if (v == 0 || v == -180)
        return QStringLiteral("%1°").arg(std::labs(v));
    return QStringLiteral("%1°%2").arg(std::labs(v)).arg(v > 0 ? QLatin1Char('E') : QLatin1Char('W'));
}

void MapLegend::paintGraticuleLabels(QPainter& p, const MapScene& scene)
{
    const MapViewport& vp = scene.viewport;
    const double step = graticuleStep_deg(vp);
    const double w = vp.size().width();
    const double h = vp.size().height();
    const QColor ink(0x26, 0x33, 0x40);
    const QFontMetricsF fm(mapFont(11, false));
    for (double lon = std::floor(vp.westEdge_deg() / step) * step; lon <= vp.eastEdge_deg(); lon += step) {
        const double x = vp.toScreenRaw(0.0, lon).x();
        const QString label = longitudeLabel(lon);
        const double tw = fm.horizontalAdvance(label);
        if (x - tw / 2 < 30 || x + tw / 2 > w - 2)
            continue;
        paintHaloText(p, QPointF(x - tw / 2, 13), label, ink, 11);
    }
    const double maxLat = vp.projection().maxLatitude_deg();
    for (double lat = std::floor(vp.toGeo({0, h}).lat_deg / step) * step; lat <= vp.toGeo({0, 0}).lat_deg;
         lat += step) {
        if (std::abs(lat) > maxLat)
            continue;
        const double y = vp.toScreenRaw(lat, 0.0).y();
        if (y < 22 || y > h - 4)
            continue;
        paintHaloText(p, QPointF(4, y + 4), latitudeLabel(lat), ink, 11);
    }
}

std::optional<std::int64_t> MapLegend::departureUtc(const MapScene& scene)
{
    if (!scene.departureTime.empty())
        if (const auto t = core::parseIsoUtc(scene.departureTime))
            return *t;
    if (scene.environment && scene.environment->timeDependent())
        return scene.environment->departureTime_utc();
    return std::nullopt;
}

bool MapLegend::hasCurrents(const MapScene& scene)
{
    return scene.environment && scene.environment->hasCurrents();
}

namespace {

/// "2026-06-02T12:00:00Z" → "2026-06-02 12:00"
QString shortTime(const std::string& iso)
{
    const QString t = QString::fromStdString(iso);
    return t.left(10) + QLatin1Char(' ') + t.mid(11, 5);
}

} // namespace

QString MapLegend::timeShown(double time_h, std::optional<std::int64_t> departure_utc)
{
    QString when = QStringLiteral("T+%1 h").arg(time_h, 0, 'f', 1);
    if (departure_utc)
        when += QStringLiteral(" · %1 UTC")
                    .arg(shortTime(core::formatIsoUtc(*departure_utc + std::int64_t(std::llround(time_h * 3600.0)))));
    return when;
}

QStringList MapLegend::weatherLines(const MapScene& scene)
{
    if (!scene.environment)
        return {};
    const QString when = timeShown(scene.environmentTime_s / 3600.0, departureUtc(scene));
    QStringList lines;
    lines << (scene.environment->timeDependent() ? QStringLiteral("Weather at ") + when
                                                 : QStringLiteral("Weather: steady field · ships at ") + when);
    const std::vector<core::DataSource> sources = scene.environment->sources();
    if (sources.empty()) {
        // "paper analytic field: BN = ..." → "paper analytic field"
        const std::string d = scene.environment->describe();
        lines << QStringLiteral("Source: ") + QString::fromStdString(d.substr(0, d.find(':')));
    }
    // A line per file with what it gives; its run and valid times once when
    // the files agree (wind u and v from one model run), else per file.
    QStringList times;
    for (const core::DataSource& src : sources) {
        const QString name = QString::fromStdString(src.path.substr(src.path.find_last_of("/\\") + 1));
        lines << QStringLiteral("Source: %1").arg(name) +
                     (src.variables.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(src.variables)));
        QStringList detail;
        if (!src.referenceTime.empty())
            detail << QStringLiteral("run %1").arg(shortTime(src.referenceTime));
        if (!src.firstValidTime.empty()) {
            QString valid = QStringLiteral("valid %1").arg(shortTime(src.firstValidTime));
            if (!src.lastValidTime.empty() && src.lastValidTime != src.firstValidTime)
                valid += QStringLiteral(" to %1").arg(shortTime(src.lastValidTime));
            detail << valid + QStringLiteral(" UTC");
        }
        times << (detail.isEmpty() ? QString() : name + QStringLiteral(": ") + detail.join(QStringLiteral(" · ")));
    }
    QStringList distinct;
    for (const QString& t : times) {
        const QString what = t.section(QStringLiteral(": "), 1);
        if (!what.isEmpty() && !distinct.contains(what))
            distinct << what;
    }
    if (distinct.size() == 1)
        lines << QStringLiteral("    ") + distinct.first();
    else
        for (const QString& t : times)
            if (!t.isEmpty())
                lines << QStringLiteral("    ") + t;
    return lines;
}

namespace {

constexpr double kLegendLine_px = 16.0;
constexpr double kSwatch_px = 16.0;
constexpr double kMaxWeatherWidth_px = 420.0;
const QColor kLegendInk(0x20, 0x20, 0x20);

/// A line of the legend: a stroke (or, for an area, a filled swatch)
/// beside its label.
struct StrokeEntry {
    QString label;
    QColor colour;
    bool dashed;
    bool dashDot = false;
    double width = 0.0;            ///< 0: the default for dashed or solid
    QList<qreal> dashPattern = {}; ///< overrides dashed/dashDot when set
    bool area = false;             ///< a hatched fill swatch
};

/// What the legend box holds, top to bottom: the weather lines, the
/// Beaufort scale, the current arrow, then the strokes.
struct LegendContent {
    QStringList weather;
    bool showBeaufort = false;
    bool showCurrent = false;
    std::vector<StrokeEntry> strokes;
};

/// The base route and one entry per route drawn (the baselines only when
/// selected), with the route's fuel.
std::vector<StrokeEntry> routeEntries(const MapScene& scene)
{
    std::vector<StrokeEntry> entries;
    if (scene.layers.baseRoute && scene.baseRoute.size() >= 2)
        entries.push_back({MapStyle::baseRouteLabel(scene.baseRouteIsGreatCircle), MapStyle::baseRoute(), true});
    if (!(scene.layers.routes || scene.layers.importedRoutes) || !scene.plan)
        return entries;
    for (const core::StrategyResult& r : scene.plan->results) {
        if (!r.feasible || r.legs.empty())
            continue;
        const bool imported = MapStyle::isImportedStrategy(r.name());
        if (!(imported ? scene.layers.importedRoutes : scene.layers.routes))
            continue;
        const bool selected = r.name() == scene.selectedStrategy;
        if (MapStyle::isGreatCircleStrategy(r.name()) && !selected)
            continue;
        QString label = MapStyle::strategyLabel(r.name(), scene.plan->baseRouteIsGreatCircle);
        if (std::isfinite(r.fuel_t))
            label += QStringLiteral("  %1 t").arg(r.fuel_t, 0, 'f', 1);
        if (selected)
            label += QStringLiteral(" (selected)");
        entries.push_back({label, selected ? MapStyle::selectedRoute() : MapStyle::strategyColour(r.name()), false,
                           imported});
    }
    return entries;
}

/// Names joined with commas, elided to what a legend line holds.
QString namesLine(const QString& what, const QStringList& names, const QFontMetricsF& fm)
{
    return fm.elidedText(what + names.join(QStringLiteral(", ")), Qt::ElideRight, kMaxWeatherWidth_px);
}

/// One entry per kind of canal and closed area the scene draws: "Canal on
/// the route: Suez Canal", "Canal open: …", "Canal closed: Kiel Canal",
/// "Closed area: …".
std::vector<StrokeEntry> seaRouteEntries(const MapScene& scene, const QFontMetricsF& fm)
{
    std::vector<StrokeEntry> entries;
    if (!scene.layers.canalsAndClosedAreas || !scene.seaRoute)
        return entries;
    QStringList used, open, closed, areas;
    for (const core::PlanCanal& c : scene.seaRoute->canals) {
        if (c.path.empty())
            continue;
        (!c.open ? closed : c.used ? used : open) << QString::fromStdString(c.name);
    }
    for (const core::PlanArea& a : scene.seaRoute->closedAreas)
        if (!a.rings.empty())
            areas << QString::fromStdString(a.name);
    if (!used.isEmpty())
        entries.push_back({namesLine(QStringLiteral("Canal on the route: "), used, fm), MapStyle::canalOpen(), false,
                           false, MapRenderer::kCanalUsedWidth_px});
    if (!open.isEmpty())
        entries.push_back({namesLine(QStringLiteral("Canal open: "), open, fm), MapStyle::canalOpen(), false, false,
                           MapRenderer::kCanalWidth_px});
    if (!closed.isEmpty())
        entries.push_back({namesLine(QStringLiteral("Canal closed: "), closed, fm), MapStyle::canalClosed(), true,
                           false, MapRenderer::kCanalWidth_px, MapRenderer::closedCanalDashes()});
    if (!areas.isEmpty()) {
        StrokeEntry e{namesLine(QStringLiteral("Closed area: "), areas, fm), MapStyle::closedArea(), false};
        e.area = true;
        entries.push_back(e);
    }
    return entries;
}

/// "Closed now (BN > 5.0): 289 legs", when the layer is on and limits are set.
std::optional<StrokeEntry> closedLegsEntry(const MapScene& scene, std::size_t closedLegs)
{
    if (!scene.layers.closedLegs || !scene.limits.any())
        return std::nullopt;
    QStringList what;
    if (scene.limits.maxBeaufort)
        what << QStringLiteral("BN > %1").arg(*scene.limits.maxBeaufort, 0, 'f', 1);
    if (scene.limits.maxWaveHeight_m)
        what << QStringLiteral("Hs > %1 m").arg(*scene.limits.maxWaveHeight_m, 0, 'f', 1);
    return StrokeEntry{QStringLiteral("Closed now (%1): %2 legs").arg(what.join(QStringLiteral(", "))).arg(closedLegs),
                       MapStyle::closedLeg(), false};
}

LegendContent legendContent(const MapScene& scene, std::size_t closedLegs, const QFontMetricsF& fm,
                            MapLegend::Fit fit = MapLegend::Fit::Full)
{
    LegendContent c;
    if (fit == MapLegend::Fit::Collapsed) {
        c.weather = {QStringLiteral("Legend hidden: it would cover the voyage")};
        return c;
    }
    c.strokes = routeEntries(scene);
    for (StrokeEntry& e : seaRouteEntries(scene, fm))
        c.strokes.push_back(std::move(e));
    if (auto closed = closedLegsEntry(scene, closedLegs))
        c.strokes.push_back(std::move(*closed));
    c.showBeaufort = scene.layers.beaufort && scene.environment;
    c.showCurrent = scene.layers.currents && MapLegend::hasCurrents(scene);
    // Field time and source only when a field is drawn or ships are shown at a time.
    const bool shipsAtTime = scene.layers.shipPositions && scene.plan && scene.environmentTime_s > 0.0;
    if (c.showBeaufort || c.showCurrent || shipsAtTime)
        c.weather = MapLegend::weatherLines(scene);
    if (fit == MapLegend::Fit::Compact) {
        c.showCurrent = false;
        if (c.weather.size() > 1)
            c.weather = c.weather.mid(0, 1);
    }
    for (QString& w : c.weather)
        w = fm.elidedText(w, Qt::ElideMiddle, kMaxWeatherWidth_px);
    return c;
}

QSizeF legendSize(const LegendContent& c, const QFontMetricsF& fm, const QFontMetricsF& boldFm)
{
    double width = c.showBeaufort ? 13 * kSwatch_px + 16 : 120.0;
    for (const StrokeEntry& e : c.strokes)
        width = std::max(width, 42.0 + fm.horizontalAdvance(e.label) + 12.0);
    for (int i = 0; i < c.weather.size(); ++i)
        width = std::max(width, (i == 0 ? boldFm : fm).horizontalAdvance(c.weather[i]) + 16.0);
    double height = 8.0 + c.weather.size() * kLegendLine_px + (c.weather.isEmpty() ? 0.0 : 4.0);
    if (c.showBeaufort)
        height += kLegendLine_px + kSwatch_px + 14.0;
    if (c.showCurrent)
        height += kLegendLine_px + 2;
    height += c.strokes.size() * kLegendLine_px + 4.0;
    return {width, height};
}

/// The weather lines, the first in bold; returns the y below them.
double paintWeatherLines(QPainter& p, const QStringList& weather, double x, double y, const QFont& font,
                         const QFont& bold)
{
    for (int i = 0; i < weather.size(); ++i) {
        p.setFont(i == 0 ? bold : font);
        p.setPen(i == 0 ? kLegendInk : QColor(0x40, 0x48, 0x50));
        p.drawText(QPointF(x, y + 11), weather[i]);
        y += kLegendLine_px;
    }
    if (!weather.isEmpty())
        y += 4.0;
    p.setFont(font);
    return y;
}

/// The title and the 13 swatches BN 0–12 with their numbers; returns the y below.
double paintBeaufortScale(QPainter& p, double x, double y, const QFont& font, const QFont& bold)
{
    p.setFont(bold);
    p.setPen(kLegendInk);
    p.drawText(QPointF(x, y + 11), QStringLiteral("Beaufort number (BN)"));
    y += kLegendLine_px;
    p.setFont(font);
    for (int bn = 0; bn <= 12; ++bn) {
        const QRectF cell(x + bn * kSwatch_px, y, kSwatch_px, kSwatch_px);
        p.setPen(Qt::NoPen);
        p.setBrush(MapStyle::beaufortColour(bn));
        p.drawRect(cell);
        p.setPen(kLegendInk);
        p.drawText(QRectF(cell.left(), cell.bottom(), kSwatch_px, 13), Qt::AlignHCenter | Qt::AlignTop,
                   QString::number(bn));
    }
    p.setPen(QPen(QColor(0x60, 0x60, 0x60), 0.8));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(x, y, 13 * kSwatch_px, kSwatch_px));
    return y + kSwatch_px + 14.0;
}

/// The arrow of a 0.2 m/s current at the map's scale; returns the y below.
double paintCurrentScale(QPainter& p, double x, double y)
{
    const double len = MapLegend::currentArrowLength_px(0.2);
    const QPointF a(x + 2, y + 8), b(x + 2 + len, y + 8);
    p.setPen(QPen(MapStyle::currentArrow(), 1.3));
    p.setBrush(MapStyle::currentArrow());
    p.drawLine(a, b);
    QPolygonF head;
    head << b << b + QPointF(-6, -3) << b + QPointF(-6, 3);
    p.drawPolygon(head);
    p.setPen(kLegendInk);
    p.drawText(QPointF(x + 42, y + 12), QStringLiteral("Current 0.2 m/s"));
    return y + kLegendLine_px + 2;
}

void paintAreaSwatch(QPainter& p, const QRectF& swatch, const QColor& colour)
{
    p.setPen(QPen(colour, 1.2));
    p.setBrush(MapRenderer::closedAreaFill(colour));
    p.drawRect(swatch);
    p.setBrush(MapRenderer::closedAreaHatch(colour));
    p.drawRect(swatch);
}

void paintStrokeEntries(QPainter& p, const std::vector<StrokeEntry>& strokes, double x, double y)
{
    for (const StrokeEntry& e : strokes) {
        if (e.area) {
            paintAreaSwatch(p, QRectF(x + 1, y + 2, 30, 12), e.colour);
        } else {
            const double width = e.width > 0.0 ? e.width : (e.dashed ? 2.2 : 3.0);
            QPen pen(e.colour, width, e.dashed ? Qt::CustomDashLine : Qt::SolidLine, Qt::FlatCap);
            if (e.dashed)
                pen.setDashPattern({4.0, 2.5});
            if (e.dashDot)
                pen.setDashPattern({5.0, 2.0, 1.0, 2.0});
            if (!e.dashPattern.isEmpty())
                pen.setDashPattern(e.dashPattern);
            p.setPen(pen);
            p.drawLine(QPointF(x, y + 8), QPointF(x + 32, y + 8));
        }
        p.setPen(kLegendInk);
        p.drawText(QPointF(x + 42, y + 12), e.label);
        y += kLegendLine_px;
    }
}

void paintLegendBox(QPainter& p, const QRectF& box, const LegendContent& c, const QFont& font, const QFont& bold)
{
    p.save();
    p.setPen(QPen(QColor(0x60, 0x70, 0x80), 1.0));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(box, 4, 4);
    p.setFont(font);
    const double x = box.left() + 8.0;
    double y = paintWeatherLines(p, c.weather, x, box.top() + 6.0, font, bold);
    if (c.showBeaufort)
        y = paintBeaufortScale(p, x, y, font, bold);
    if (c.showCurrent)
        y = paintCurrentScale(p, x, y);
    paintStrokeEntries(p, c.strokes, x, y);
    p.restore();
}

} // namespace

namespace {

constexpr double kLegendMargin_px = 8.0;

QSizeF legendBoxSize(const MapScene& scene, std::size_t closedLegs, MapLegend::Fit fit)
{
    const QFontMetricsF fm(mapFont(11, false));
    return legendSize(legendContent(scene, closedLegs, fm, fit), fm, QFontMetricsF(mapFont(11, true)));
}

/// The legend's box in each corner, in order of preference: bottom left
/// (where the whole-voyage view leaves room), bottom right, top left, top
/// right; the top ones below the graticule labels and the stale notice.
std::array<QRectF, 4> cornerBoxes(const QSizeF& screen, const QSizeF& legend)
{
    const double m = kLegendMargin_px;
    const double top = 40.0;
    const double left = m, right = screen.width() - legend.width() - m;
    const double bottom = screen.height() - legend.height() - m;
    return {QRectF(QPointF(left, bottom), legend), QRectF(QPointF(right, bottom), legend),
            QRectF(QPointF(left, top), legend), QRectF(QPointF(right, top), legend)};
}

/// How many points and line samples of `shown` the box covers.
int coveredCount(const QRectF& box, const std::vector<QPolygonF>& shown, double margin_px)
{
    const QRectF grown = box.adjusted(-margin_px, -margin_px, margin_px, margin_px);
    int n = 0;
    for (const QPolygonF& line : shown) {
        if (line.size() == 1) {
            n += grown.contains(line.front()) ? 1 : 0;
            continue;
        }
        for (qsizetype i = 0; i + 1 < line.size(); ++i) {
            const QPointF a = line[i], b = line[i + 1];
            const int steps = std::max(1, int(std::ceil(std::hypot(b.x() - a.x(), b.y() - a.y()) / 3.0)));
            for (int k = 0; k <= steps; ++k)
                if (grown.contains(a + (b - a) * (double(k) / steps))) {
                    ++n;
                    break;
                }
        }
    }
    return n;
}

} // namespace

bool MapLegend::covers(const QRectF& box, const std::vector<QPolygonF>& shown, double margin_px)
{
    return coveredCount(box, shown, margin_px) > 0;
}

QRectF MapLegend::framingRect(const MapScene& scene)
{
    if (!scene.layers.legend)
        return {};
    const QSizeF legend = legendBoxSize(scene, 0, Fit::Full);
    if (legend.height() < 20.0)
        return {};
    return cornerBoxes(QSizeF(scene.viewport.size()), legend)[0];
}

MapLegend::Placement MapLegend::placement(const MapScene& scene, std::size_t closedLegs)
{
    if (!scene.layers.legend)
        return {};
    const QSizeF screen = QSizeF(scene.viewport.size());
    const std::vector<QPolygonF> shown = MapRenderer::voyageOnScreen(scene);
    for (Fit fit : {Fit::Full, Fit::Compact}) {
        const QSizeF legend = legendBoxSize(scene, closedLegs, fit);
        if (legend.height() < 20.0)
            return {};
        // On a small map (a laptop's) the full legend would take half of it.
        const bool tooBig = fit == Fit::Full && (legend.height() > 0.45 * screen.height()
                                                 || legend.width() > 0.45 * screen.width());
        if (tooBig || legend.width() > screen.width() - 2 * kLegendMargin_px || legend.height() > screen.height() - 48.0)
            continue;
        for (const QRectF& box : cornerBoxes(screen, legend))
            if (!covers(box, shown))
                return {box, fit};
    }
    const std::array<QRectF, 4> tabs = cornerBoxes(screen, legendBoxSize(scene, closedLegs, Fit::Collapsed));
    const QRectF* least = &tabs[0];
    for (const QRectF& tab : tabs)
        if (coveredCount(tab, shown, 6.0) < coveredCount(*least, shown, 6.0))
            least = &tab;
    return {*least, Fit::Collapsed};
}

QStringList MapLegend::lineLabels(const MapScene& scene, std::size_t closedLegs)
{
    QStringList labels;
    for (const StrokeEntry& e : legendContent(scene, closedLegs, QFontMetricsF(mapFont(11, false))).strokes)
        labels << e.label;
    return labels;
}

void MapLegend::paint(QPainter& p, const MapScene& scene, std::size_t closedLegs)
{
    const QFont font = mapFont(11, false);
    const QFont bold = mapFont(11, true);
    const QFontMetricsF fm(font);
    const Placement placed = placement(scene, closedLegs);
    if (!placed.box.isEmpty())
        paintLegendBox(p, placed.box, legendContent(scene, closedLegs, fm, placed.fit), font, bold);

    const QSizeF size = QSizeF(scene.viewport.size());
    if (scene.stale && scene.plan)
        paintHaloText(p, QPointF(size.width() / 2 - 170, 32),
                      QStringLiteral("Results are stale: the voyage changed since the run"), QColor(0xb0, 0x10, 0x10),
                      13, true);
}

} // namespace passage::ui
