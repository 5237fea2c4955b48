#include "map/MapStyle.h"

#include "strategy/Strategy.h"

#include <optional>

#include <algorithm>
#include <array>
#include <cmath>

namespace passage::ui::MapStyle {

QColor beaufortColour(double beaufort)
{
    static const std::array<QRgb, 13> scale = {
        0xffeef7fb, // 0 calm
        0xffcbe7f3, // 1
        0xffa4d8e6, // 2
        0xff9fd6a9, // 3
        0xffc7e38a, // 4
        0xfff3e27a, // 5
        0xfff8bb5a, // 6
        0xfff08c42, // 7
        0xffe35a33, // 8
        0xffc73131, // 9
        0xffa3264f, // 10
        0xff80296f, // 11
        0xff58287a, // 12 hurricane
    };
    if (!std::isfinite(beaufort))
        return sea();
    const int i = std::clamp(int(std::lround(beaufort)), 0, 12);
    return QColor::fromRgba(scale[std::size_t(i)]);
}

QColor seaUnderBeaufort(double beaufort)
{
    const QColor s = sea();
    const QColor b = beaufortColour(beaufort);
    const double a = kBeaufortAlpha / 255.0;
    auto mix = [a](int under, int over) { return int(std::lround(over * a + under * (1.0 - a))); };
    return QColor(mix(s.red(), b.red()), mix(s.green(), b.green()), mix(s.blue(), b.blue()));
}

QColor sea() { return QColor(0xd6, 0xe6, 0xf2); }
// Land darker and greyer than any Beaufort tint over the sea (BN 0–1 are
// near white, BN 4–5 pale yellow), so it is told apart at a glance.
QColor land() { return QColor(0xc4, 0xb8, 0x9c); }
QColor coast() { return QColor(0x5e, 0x52, 0x3c); }
QColor graticule() { return QColor(0x55, 0x66, 0x77, 110); }
QColor baseRoute() { return QColor(0xe0, 0x10, 0x10); }
QColor canalOpen() { return QColor(0x14, 0x2d, 0x6e); }
QColor canalClosed() { return QColor(0xa8, 0x00, 0x20); }
QColor closedArea() { return QColor(0xc8, 0x14, 0x1e); }

QString baseRouteLabel(bool isGreatCircle)
{
    return isGreatCircle ? QStringLiteral("Great circle") : QStringLiteral("Base route (shortest sea route)");
}
QColor closedLeg() { return QColor(0x90, 0x00, 0x30); }
QColor currentArrow() { return QColor(0x1d, 0x3c, 0x5a); }
QColor gridNode() { return QColor(0x40, 0x40, 0x40); }
QColor selectedRoute() { return QColor(0x00, 0x3d, 0xe6); }
QColor departure() { return QColor(0x10, 0x8a, 0x3c); }
QColor arrival() { return QColor(0x9c, 0x12, 0x30); }

bool isImportedStrategy(const std::string& strategy)
{
    return strategy.rfind("imported: ", 0) == 0;
}

QColor importedRoute()
{
    return QColor(0xf0, 0x6c, 0x00);
}

QColor strategyColour(const std::string& strategy)
{
    if (isImportedStrategy(strategy))
        return importedRoute();
    const std::optional<core::Strategy> s = core::strategyFromName(strategy);
    if (!s)
        return QColor(0x66, 0x66, 0x66);
    switch (*s) {
    case core::Strategy::FixedSpeed: return QColor(0xd0, 0x1c, 0x8b);
    case core::Strategy::FixedRpm: return QColor(0x1a, 0x1a, 0x1a);
    case core::Strategy::VariableRpm: return QColor(0x0a, 0x8f, 0x8f);
    case core::Strategy::GreatCircleFixedSpeed: return QColor(0xff, 0x8c, 0x00);
    case core::Strategy::GreatCircleFixedRpm: return QColor(0xb0, 0x30, 0x30);
    }
    return QColor(0x66, 0x66, 0x66);
}

QString strategyLabel(const std::string& strategy, bool baseRouteIsGreatCircle)
{
    if (const std::optional<core::Strategy> s = core::strategyFromName(strategy)) {
        if (!baseRouteIsGreatCircle && core::isGreatCircle(*s))
            return core::heldLevel(*s) == core::HeldLevel::Speed ? QStringLiteral("Base route, fixed speed")
                                                                 : QStringLiteral("Base route, fixed rpm");
        const std::string_view label = core::strategyInfo(*s).label;
        return QString::fromUtf8(label.data(), qsizetype(label.size()));
    }
    return QString::fromStdString(strategy);
}

bool isGreatCircleStrategy(const std::string& strategy)
{
    const std::optional<core::Strategy> s = core::strategyFromName(strategy);
    return s && core::isGreatCircle(*s);
}

QString fontFamily() { return QStringLiteral("DejaVu Sans"); }

} // namespace passage::ui::MapStyle
