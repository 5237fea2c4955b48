#pragma once

#include <QImage>
#include <QString>

namespace passage::ui::test {

/// Compares a rendered image with a control image, as QGIS's
/// QgsRenderChecker does: per-channel colour tolerance, an allowed count of
/// differing pixels, and on failure `<name>_result.png` and `<name>_diff.png`
/// (differing pixels in red) beside the test's output. With the environment
/// variable PASSAGE_UPDATE_CONTROL_IMAGES=1 the control image is (re)written
/// instead, on purpose only.
class RenderChecker {
public:
    RenderChecker(QString controlDir, QString outputDir);

    struct Outcome {
        bool passed = false;
        bool updated = false;
        long long differingPixels = 0;
        int maxChannelDifference = 0;
        QString report;
    };

    Outcome check(const QString& name, const QImage& rendered, int channelTolerance, long long allowedPixels) const;

    QString controlPath(const QString& name) const;

private:
    QString controlDir_;
    QString outputDir_;
};

} // namespace passage::ui::test
