// The window laid out on a laptop (1366×768) and a desktop (1600×1000):
// the optimised paper case, and at 1366×768 the paper case on a forecast.
// From the layout, not by eye: the legend covers neither port nor any route,
// the comparison table needs no horizontal scroll, the legs table shows
// rows, long status lines are elided with the whole line as tooltip. Then
// the window is compared with its control image (QgsRenderChecker style).

#include "support/RenderChecker.h"
#include "map/MapLegend.h"
#include "map/MapRenderer.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QPainterPath>
#include <QPainterPathStroker>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QtTest/QTest>
#include <gtest/gtest.h>

using namespace passage;
using namespace passage::ui;

namespace {

void settle()
{
    for (int i = 0; i < 8; ++i)
        QApplication::processEvents();
}

/// The window at `size`, optimised (on the forecast when one is given),
/// the whole voyage in view and the run's timings (which vary) taken off.
bool optimisedAt(MainWindow& w, const QSize& size, const QString& forecast = {})
{
    w.resize(size);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w))
        return false;
    if (!forecast.isEmpty() && !w.openForecastFiles({forecast}))
        return false;
    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    if (!w.startOptimisation() || (done.isEmpty() && !done.wait(180000)) || !done.first().first().toBool())
        return false;
    settle();
    w.map()->resetView();
    w.voyagePanel()->setProgress(1.0, QStringLiteral("done"));
    w.statusBar()->clearMessage();
    w.map()->renderNow();
    settle();
    return true;
}

/// The route as a screen line drawn `width_px` wide, from core's leg end
/// points projected here (not from the renderer's own lines).
QPainterPath strokedRoute(const MapViewport& vp, const std::vector<core::LatLon>& points, double width_px)
{
    QPainterPath path;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const QPointF s = vp.toScreenRaw(points[i].lat_deg, vp.unwrap(points[i].lon_deg));
        i == 0 ? path.moveTo(s) : path.lineTo(s);
    }
    QPainterPathStroker stroker;
    stroker.setWidth(width_px);
    return stroker.createStroke(path);
}

void expectLegendCoversNothingOfTheVoyage(const MainWindow& w)
{
    const MapScene& scene = w.map()->scene();
    const MapViewport& vp = scene.viewport;
    const QRectF legend = MapLegend::boxRect(scene, MapRenderer::closedLegs(scene).size());
    ASSERT_FALSE(legend.isEmpty());
    const QRectF screen(QPointF(0, 0), QSizeF(w.map()->size()));
    EXPECT_TRUE(screen.contains(legend)) << "the legend is on the map";
    for (const core::LatLon& port : {scene.departure.position, scene.arrival.position}) {
        const QPointF s = vp.toScreen(port);
        EXPECT_TRUE(screen.contains(s)) << "port in view at " << s.x() << "," << s.y();
        EXPECT_FALSE(legend.adjusted(-6, -6, 6, 6).contains(s)) << "legend over a port at " << s.x() << "," << s.y();
    }
    EXPECT_FALSE(strokedRoute(vp, scene.baseRoute, 3.0).intersects(legend)) << "legend over the base route";
    ASSERT_NE(scene.plan, nullptr);
    int routes = 0;
    for (const core::StrategyResult& r : scene.plan->results) {
        if (!r.feasible || r.legs.empty())
            continue;
        ++routes;
        EXPECT_FALSE(strokedRoute(vp, MapRenderer::routePoints(r, vp.centralMeridian_deg()), 3.0).intersects(legend))
            << "legend over " << r.name();
    }
    EXPECT_GE(routes, 3);
}

void expectTablesFit(MainWindow& w)
{
    QTableWidget* comparison = w.resultsPanel()->comparisonTable();
    EXPECT_EQ(comparison->horizontalScrollBar()->maximum(), 0) << "the comparison needs no horizontal scroll";
    QTableWidget* legs = w.resultsPanel()->legTable();
    ASSERT_GT(legs->rowCount(), 0);
    EXPECT_GE(legs->viewport()->height(), 3 * legs->rowHeight(0)) << "three legs at least are in view";
    EXPECT_EQ(legs->horizontalScrollBar()->maximum(), 0) << "every column of the legs in view";
    EXPECT_LE(w.minimumSizeHint().width(), w.width()) << "nothing widens the window";
    EXPECT_LE(w.minimumSizeHint().height(), w.height());
}

void expectMatchesControl(const MainWindow& w, const QString& name)
{
    const test::RenderChecker checker(QStringLiteral(PASSAGE_TEST_DATA_DIR "/control_images/window"),
                                      QStringLiteral(PASSAGE_BINARY_DIR "/test_output/window"));
    // Text may move by a shade between machines; a panel moved or a layer
    // missing changes tens of thousands of pixels.
    const auto out = checker.check(name, const_cast<MainWindow&>(w).grab().toImage(), 24, 3000);
    EXPECT_TRUE(out.passed) << out.report.toStdString();
}

} // namespace

TEST(WindowLayout, LaptopPaperCase)
{
    MainWindow w(MainWindowOptions::headless());
    ASSERT_TRUE(optimisedAt(w, QSize(1366, 768))) << w.lastError().toStdString();
    EXPECT_EQ(w.size(), QSize(1366, 768));
    expectLegendCoversNothingOfTheVoyage(w);
    expectTablesFit(w);
    expectMatchesControl(w, QStringLiteral("paper_optimised_1366x768"));
}

TEST(WindowLayout, DesktopPaperCase)
{
    MainWindow w(MainWindowOptions::headless());
    ASSERT_TRUE(optimisedAt(w, QSize(1600, 1000))) << w.lastError().toStdString();
    expectLegendCoversNothingOfTheVoyage(w);
    expectTablesFit(w);
    expectMatchesControl(w, QStringLiteral("paper_optimised_1600x1000"));
}

TEST(WindowLayout, LaptopWithAForecast)
{
    // The README's one-step GFS wind (2.5°, the whole globe), held for the voyage.
    MainWindow w(MainWindowOptions::headless());
    const QString gfs = QStringLiteral(PASSAGE_TEST_DATA_DIR "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2");
    ASSERT_TRUE(optimisedAt(w, QSize(1366, 768), gfs)) << w.lastError().toStdString();
    ASSERT_NE(w.map()->scene().environment, nullptr);
    // The forecast is read along the way, not once per stage as the paper
    // preset the window started from reads its own field: the CLI's
    // `--set environment.source=files` plans the same 1191.6 t.
    EXPECT_EQ(w.plan()->voyage.environment.sampling, core::SeaReading::Distance);
    ASSERT_NE(w.plan()->find("variable-rpm"), nullptr);
    EXPECT_NEAR(w.plan()->find("variable-rpm")->fuel_t, 1191.6, 0.05);
    expectLegendCoversNothingOfTheVoyage(w);
    expectTablesFit(w);
    expectMatchesControl(w, QStringLiteral("forecast_optimised_1366x768"));
}

TEST(WindowLayout, LongStatusLinesAreElidedWithTheWholeLineAsTooltip)
{
    MainWindow w(MainWindowOptions::headless());
    w.resize(1366, 768);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    // A forecast error names the file: a long path makes a long line.
    QString missing;
    for (int i = 0; i < 12; ++i)
        missing += QStringLiteral("/a-long-folder-name-%1").arg(i);
    missing += QStringLiteral("/wind.grib2");
    EXPECT_FALSE(w.openDroppedFiles({missing}));
    const QString shown = w.statusBar()->currentMessage();
    ASSERT_FALSE(shown.isEmpty());
    EXPECT_LE(w.statusBar()->fontMetrics().horizontalAdvance(shown), w.statusBar()->width());
    EXPECT_TRUE(shown.contains(QStringLiteral("…")));
    EXPECT_EQ(w.statusBar()->toolTip(), w.statusText());
    EXPECT_TRUE(w.statusText().contains(missing)) << w.statusText().toStdString();
}
