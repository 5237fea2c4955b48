#include "MapLegend.h"

#include "MapStyle.h"
#include "environment/GriddedEnvironment.h"
#include "environment/PaperEnvironment.h"
#include "util/UtcTime.h"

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
    const auto* gridded = dynamic_cast<const core::GriddedEnvironment*>(scene.environment.get());
    if (gridded && gridded->timeDependent())
        return gridded->departureTime_utc();
    return std::nullopt;
}

bool MapLegend::hasCurrents(const MapScene& scene)
{
    if (!scene.environment || dynamic_cast<const core::CalmEnvironment*>(scene.environment.get()))
        return false;
    const auto* gridded = dynamic_cast<const core::GriddedEnvironment*>(scene.environment.get());
    return !gridded || gridded->field(core::ForecastRole::CurrentU) || gridded->field(core::ForecastRole::CurrentV);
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

void MapLegend::paint(QPainter& p, const MapScene& scene, std::size_t closedLegs)
{
    const QFont font = mapFont(11, false);
    const QFont bold = mapFont(11, true);
    const QFontMetricsF fm(font);
    const double line = 16.0;

    struct Entry {
        QString label;
        QColor colour;
        bool dashed;
        bool dashDot = false;
    };
    std::vector<Entry> lines;
    if (scene.layers.greatCircle && scene.greatCircle.size() >= 2)
        lines.push_back({QStringLiteral("Great circle"), MapStyle::greatCircle(), true});
    if ((scene.layers.routes || scene.layers.importedRoutes) && scene.plan) {
        for (const core::StrategyResult& r : scene.plan->results) {
            if (!r.feasible || r.legs.empty())
                continue;
            const bool imported = MapStyle::isImportedStrategy(r.name());
            if (!(imported ? scene.layers.importedRoutes : scene.layers.routes))
                continue;
            const bool selected = r.name() == scene.selectedStrategy;
            if (MapStyle::isGreatCircleStrategy(r.name()) && !selected)
                continue;
            QString label = MapStyle::strategyLabel(r.name());
            if (std::isfinite(r.fuel_t))
                label += QStringLiteral("  %1 t").arg(r.fuel_t, 0, 'f', 1);
            if (selected)
                label += QStringLiteral(" (selected)");
            lines.push_back({label, selected ? MapStyle::selectedRoute() : MapStyle::strategyColour(r.name()), false,
                             imported});
        }
    }

    if (scene.layers.closedLegs && scene.limits.any()) {
        const std::size_t closed = closedLegs;
        QStringList what;
        if (scene.limits.maxBeaufort)
            what << QStringLiteral("BN > %1").arg(*scene.limits.maxBeaufort, 0, 'f', 1);
        if (scene.limits.maxWaveHeight_m)
            what << QStringLiteral("Hs > %1 m").arg(*scene.limits.maxWaveHeight_m, 0, 'f', 1);
        lines.push_back({QStringLiteral("Closed now (%1): %2 legs").arg(what.join(QStringLiteral(", "))).arg(closed),
                         MapStyle::closedLeg(), false});
    }

    const bool showBeaufort = scene.layers.beaufort && scene.environment;
    const bool showCurrent = scene.layers.currents && hasCurrents(scene);
    // Field time and source only when a field is drawn or ships are shown at a time.
    const bool shipsAtTime = scene.layers.shipPositions && scene.plan && scene.environmentTime_s > 0.0;
    QStringList weather = showBeaufort || showCurrent || shipsAtTime ? weatherLines(scene) : QStringList();
    const double maxTextWidth = 420.0;
    for (QString& w : weather)
        w = fm.elidedText(w, Qt::ElideMiddle, maxTextWidth);
    const double swatch = 16.0;
    double width = showBeaufort ? 13 * swatch + 16 : 120.0;
    for (const Entry& e : lines)
        width = std::max(width, 42.0 + fm.horizontalAdvance(e.label) + 12.0);
    for (int i = 0; i < weather.size(); ++i)
        width = std::max(width, (i == 0 ? QFontMetricsF(bold) : fm).horizontalAdvance(weather[i]) + 16.0);
    double height = 8.0 + weather.size() * line + (weather.isEmpty() ? 0.0 : 4.0);
    if (showBeaufort)
        height += line + swatch + 14.0;
    if (showCurrent)
        height += line + 2;
    height += lines.size() * line + 4.0;
    if (height < 20.0)
        return;

    const QSizeF size = QSizeF(scene.viewport.size());
    const QRectF box(8.0, size.height() - height - 8.0, width, height);
    p.save();
    p.setPen(QPen(QColor(0x60, 0x70, 0x80), 1.0));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(box, 4, 4);
    p.setFont(font);
    const QColor ink(0x20, 0x20, 0x20);
    double y = box.top() + 6.0;
    const double x = box.left() + 8.0;

    for (int i = 0; i < weather.size(); ++i) {
        p.setFont(i == 0 ? bold : font);
        p.setPen(i == 0 ? ink : QColor(0x40, 0x48, 0x50));
        p.drawText(QPointF(x, y + 11), weather[i]);
        y += line;
    }
    if (!weather.isEmpty())
        y += 4.0;
    p.setFont(font);

    if (showBeaufort) {
        p.setFont(bold);
        p.setPen(ink);
        p.drawText(QPointF(x, y + 11), QStringLiteral("Beaufort number (BN)"));
        y += line;
        p.setFont(font);
        for (int bn = 0; bn <= 12; ++bn) {
            const QRectF cell(x + bn * swatch, y, swatch, swatch);
            p.setPen(Qt::NoPen);
            p.setBrush(MapStyle::beaufortColour(bn));
            p.drawRect(cell);
            p.setPen(ink);
            p.drawText(QRectF(cell.left(), cell.bottom(), swatch, 13), Qt::AlignHCenter | Qt::AlignTop,
                       QString::number(bn));
        }
        p.setPen(QPen(QColor(0x60, 0x60, 0x60), 0.8));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(x, y, 13 * swatch, swatch));
        y += swatch + 14.0;
    }
    if (showCurrent) {
        const double len = currentArrowLength_px(0.2);
        const QPointF a(x + 2, y + 8), b(x + 2 + len, y + 8);
        p.setPen(QPen(MapStyle::currentArrow(), 1.3));
        p.setBrush(MapStyle::currentArrow());
        p.drawLine(a, b);
        QPolygonF head;
        head << b << b + QPointF(-6, -3) << b + QPointF(-6, 3);
        p.drawPolygon(head);
        p.setPen(ink);
        p.drawText(QPointF(x + 42, y + 12), QStringLiteral("Current 0.2 m/s"));
        y += line + 2;
    }
    for (const Entry& e : lines) {
        QPen pen(e.colour, e.dashed ? 2.2 : 3.0, e.dashed ? Qt::CustomDashLine : Qt::SolidLine, Qt::FlatCap);
        if (e.dashed)
            pen.setDashPattern({4.0, 2.5});
        if (e.dashDot)
            pen.setDashPattern({5.0, 2.0, 1.0, 2.0});
        p.setPen(pen);
        p.drawLine(QPointF(x, y + 8), QPointF(x + 32, y + 8));
        p.setPen(ink);
        p.drawText(QPointF(x + 42, y + 12), e.label);
        y += line;
    }
    p.restore();

    if (scene.stale && scene.plan)
        paintHaloText(p, QPointF(size.width() / 2 - 170, 32),
                      QStringLiteral("Results are stale: the voyage changed since the run"), QColor(0xb0, 0x10, 0x10),
                      13, true);
}

} // namespace passage::ui
