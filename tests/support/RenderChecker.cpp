#include "support/RenderChecker.h"

#include <QDir>

#include <algorithm>
#include <cstdlib>

namespace passage::ui::test {

RenderChecker::RenderChecker(QString controlDir, QString outputDir)
    : controlDir_(std::move(controlDir))
    , outputDir_(std::move(outputDir))
{
    QDir().mkpath(outputDir_);
}

QString RenderChecker::controlPath(const QString& name) const
{
    return controlDir_ + QLatin1Char('/') + name + QStringLiteral(".png");
}

RenderChecker::Outcome RenderChecker::check(const QString& name, const QImage& renderedIn, int tolerance,
                                            long long allowedPixels) const
{
    Outcome out;
    const QImage rendered = renderedIn.convertToFormat(QImage::Format_ARGB32);
    const QString control = controlPath(name);
    if (qEnvironmentVariable("PASSAGE_UPDATE_CONTROL_IMAGES") == QLatin1String("1")) {
        QDir().mkpath(controlDir_);
        out.updated = rendered.save(control, "PNG");
        out.passed = out.updated;
        out.report = out.updated ? QStringLiteral("control image updated: %1").arg(control)
                                 : QStringLiteral("cannot write control image %1").arg(control);
        return out;
    }
    const QString resultPath = outputDir_ + QLatin1Char('/') + name + QStringLiteral("_result.png");
    const QString diffPath = outputDir_ + QLatin1Char('/') + name + QStringLiteral("_diff.png");
    QImage expected(control);
    if (expected.isNull()) {
        rendered.save(resultPath, "PNG");
        out.report = QStringLiteral("no control image %1 (result written to %2; set PASSAGE_UPDATE_CONTROL_IMAGES=1 to "
                                    "create it)")
                         .arg(control, resultPath);
        return out;
    }
    expected = expected.convertToFormat(QImage::Format_ARGB32);
    if (expected.size() != rendered.size()) {
        rendered.save(resultPath, "PNG");
        out.report = QStringLiteral("size %1×%2 differs from the control's %3×%4 (%5)")
                         .arg(rendered.width())
                         .arg(rendered.height())
                         .arg(expected.width())
                         .arg(expected.height())
                         .arg(control);
        return out;
    }
    QImage diff(rendered.size(), QImage::Format_ARGB32);
    diff.fill(QColor(255, 255, 255));
    for (int y = 0; y < rendered.height(); ++y) {
        const auto* a = reinterpret_cast<const QRgb*>(rendered.constScanLine(y));
        const auto* b = reinterpret_cast<const QRgb*>(expected.constScanLine(y));
        auto* d = reinterpret_cast<QRgb*>(diff.scanLine(y));
        for (int x = 0; x < rendered.width(); ++x) {
            const int m = std::max({std::abs(qRed(a[x]) - qRed(b[x])), std::abs(qGreen(a[x]) - qGreen(b[x])),
                                    std::abs(qBlue(a[x]) - qBlue(b[x])), std::abs(qAlpha(a[x]) - qAlpha(b[x]))});
            out.maxChannelDifference = std::max(out.maxChannelDifference, m);
            if (m > tolerance) {
                ++out.differingPixels;
                d[x] = qRgb(255, 0, 0);
            } else {
                // A faint copy of the picture, so the red shows where things moved.
                const int g = 200 + qGray(b[x]) / 5;
                d[x] = qRgb(g, g, g);
            }
        }
    }
    out.passed = out.differingPixels <= allowedPixels;
    out.report = QStringLiteral("%1: %2 pixels differ by more than %3 per channel (allowed %4), largest difference %5")
                     .arg(name)
                     .arg(out.differingPixels)
                     .arg(tolerance)
                     .arg(allowedPixels)
                     .arg(out.maxChannelDifference);
    if (!out.passed) {
        rendered.save(resultPath, "PNG");
        diff.save(diffPath, "PNG");
        out.report += QStringLiteral("; wrote %1 and %2").arg(resultPath, diffPath);
    }
    return out;
}

} // namespace passage::ui::test
