// passage: the desktop planner. A thin front door: parses arguments and
// hands over to passage_ui (the window, or a headless screenshot).

#include "window/AppFonts.h"
#include "window/MainWindow.h"
#include "window/Screenshot.h"

#include "util/Allocator.h"

#include <QApplication>
#include <QCommandLineParser>

#include <cstdio>
#include <optional>
#include <cstring>

int main(int argc, char** argv)
{
    passage::core::keepFreedMemoryForReuse();
    // A screenshot needs no display: choose the offscreen platform unless
    // the caller picked one.
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--screenshot") == 0 && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");

    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("passage"));
    QApplication::setApplicationName(QStringLiteral("passage"));
    QApplication::setApplicationVersion(QStringLiteral(PASSAGE_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/passage/icons/passage.svg")));
    QString fontError;
    if (!passage::ui::installBundledFonts(&fontError))
        std::fprintf(stderr, "passage: %s\n", qPrintable(fontError));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Weather-routing passage planner for ships"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Render the window off screen into a PNG and exit."),
                                        QStringLiteral("OUT.png"));
    const QCommandLineOption voyage(QStringLiteral("voyage"), QStringLiteral("Voyage file (JSON) to open."),
                                    QStringLiteral("V.json"));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Screenshot size (default 1600x1000)."),
                                  QStringLiteral("WxH"), QStringLiteral("1600x1000"));
    const QCommandLineOption optimise(QStringLiteral("optimise"), QStringLiteral("Optimise before the screenshot."));
    const QCommandLineOption mapOnly(QStringLiteral("map-only"), QStringLiteral("Screenshot only the map."));
    const QCommandLineOption time(QStringLiteral("time"),
                                  QStringLiteral("Time shown on the map, hours after departure (weather and ships)."),
                                  QStringLiteral("HOURS"));
    const QCommandLineOption chart(QStringLiteral("chart"),
                                   QStringLiteral("Chart shown in the screenshot: rpm (default) or eta (fuel against arrival time)."),
                                   QStringLiteral("rpm|eta"), QStringLiteral("rpm"));
    parser.addOptions({screenshot, voyage, size, optimise, mapOnly, time, chart});
    parser.addPositionalArgument(QStringLiteral("files"),
                                 QStringLiteral("Forecasts (.grib2, .nc, ...), a voyage (.json) or routes to open, "
                                                "as if dropped on the window."),
                                 QStringLiteral("[FILES...]"));
    parser.process(app);
    std::optional<double> timeShown;
    if (parser.isSet(time)) {
        bool ok = false;
        const double h = parser.value(time).toDouble(&ok);
        if (!ok || !(h >= 0.0) || h > 10000.0) {
            std::fprintf(stderr, "passage: --time %s: expected hours after departure, 0 to 10000\n",
                         qPrintable(parser.value(time)));
            return 2;
        }
        timeShown = h;
    }

    if (parser.isSet(screenshot)) {
        passage::ui::ScreenshotOptions options;
        options.output = parser.value(screenshot);
        options.voyagePath = parser.value(voyage);
        options.size = passage::ui::parseSize(parser.value(size));
        options.optimise = parser.isSet(optimise);
        options.mapOnly = parser.isSet(mapOnly);
        options.files = parser.positionalArguments();
        options.time_h = timeShown;
        if (parser.value(chart) != QStringLiteral("rpm") && parser.value(chart) != QStringLiteral("eta")) {
            std::fprintf(stderr, "passage: --chart %s: expected rpm or eta\n", qPrintable(parser.value(chart)));
            return 2;
        }
        options.etaChart = parser.value(chart) == QStringLiteral("eta");
        if (!options.size.isValid()) {
            std::fprintf(stderr, "passage: --size %s: expected WIDTHxHEIGHT, each 200 to 8000 pixels\n",
                         qPrintable(parser.value(size)));
            return 2;
        }
        QString message;
        const int status = passage::ui::takeScreenshot(options, &message);
        std::fprintf(status == 0 ? stdout : stderr, "passage: %s\n", qPrintable(message));
        return status;
    }
    if (parser.isSet(optimise) || parser.isSet(mapOnly) || parser.isSet(size) || parser.isSet(chart)) {
        std::fprintf(stderr, "passage: --optimise, --map-only, --size and --chart go with --screenshot\n");
        return 2;
    }

    passage::ui::MainWindow window;
    if (parser.isSet(voyage))
        window.openVoyageFile(parser.value(voyage));
    if (!parser.positionalArguments().isEmpty())
        window.openDroppedFiles(parser.positionalArguments());
    if (timeShown)
        window.timeBar()->setTime_h(*timeShown);
    window.show();
    return app.exec();
}
