#include "window/Screenshot.h"

#include "panels/EtaChart.h"
#include "panels/ResultsPanel.h"

#include "window/MainWindow.h"

#include <QApplication>
#include <QImageWriter>
#include <QRegularExpression>
#include <QSaveFile>

namespace passage::ui {

namespace {

void settle()
{
    // Layouts, dock sizes and the chart settle over a few event-loop turns.
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents();
}

} // namespace

QSize parseSize(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("^\\s*(\\d{3,4})\\s*[xX×]\\s*(\\d{3,4})\\s*$"));
    const QRegularExpressionMatch m = re.match(text);
    if (!m.hasMatch())
        return {};
    const QSize s(m.captured(1).toInt(), m.captured(2).toInt());
    if (s.width() < 200 || s.height() < 200 || s.width() > 8000 || s.height() > 8000)
        return {};
    return s;
}

int takeScreenshot(const ScreenshotOptions& options, QString* message)
{
    MainWindow window(MainWindowOptions::headless());
    if (!options.voyagePath.isEmpty() && !window.openVoyageFile(options.voyagePath)) {
        *message = window.lastError();
        return 2;
    }
    if (!options.files.isEmpty() && !window.openDroppedFiles(options.files)) {
        *message = window.lastError();
        return 2;
    }
    if (!options.mapOnly) {
        window.resize(options.size);
        window.show();
        settle();
    }
    if (options.optimise) {
        if (!window.startOptimisation()) {
            *message = window.lastError();
            return 2;
        }
        window.optimiseJob()->waitForFinished();
        const OptimiseOutcome& out = window.optimiseJob()->lastOutcome();
        if (!out.ok()) {
            *message = QStringLiteral("optimisation failed: %1").arg(out.error);
            return 3;
        }
        settle();
    }
    if (!options.files.isEmpty()) {
        // Imported routes are evaluated on the worker: wait for them.
        window.optimiseJob()->waitForFinished();
        settle();
    }
    if (options.time_h)
        window.timeBar()->setTime_h(*options.time_h);
    if (options.etaChart)
        window.resultsPanel()->chartTabs()->setCurrentWidget(window.resultsPanel()->etaChart());
    QImage image;
    if (options.mapOnly) {
        window.map()->resize(options.size);
        window.map()->resetView();
        image = window.map()->renderNow();
    } else {
        window.map()->resetView();
        window.map()->renderNow();
        settle();
        image = window.grab().toImage();
    }
    QSaveFile file(options.output);
    if (!file.open(QIODevice::WriteOnly)) {
        *message = QStringLiteral("%1: cannot write: %2").arg(options.output, file.errorString());
        return 1;
    }
    QImageWriter writer(&file, "png");
    if (!writer.write(image) || !file.commit()) {
        *message = QStringLiteral("%1: could not be saved: %2 %3").arg(options.output, writer.errorString(), file.errorString());
        return 1;
    }
    *message = QStringLiteral("wrote %1 (%2×%3)").arg(options.output).arg(image.width()).arg(image.height());
    return 0;
}

} // namespace passage::ui
