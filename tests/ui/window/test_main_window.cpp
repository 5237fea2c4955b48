// Drives the real window off screen: set a voyage, press Optimise, wait for
// the worker, compare the tables with core's own results; Cancel a slow run;
// invalid input; stale results; picking on the map; files.

#include "map/MapRenderer.h"
#include "map/MapStyle.h"
#include "plan/Planner.h"
#include "window/MainWindow.h"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest/QTest>
#include <gtest/gtest.h>

using namespace passage;
using namespace passage::ui;

namespace {

void typeInto(QLineEdit* field, const QString& text)
{
    ASSERT_NE(field, nullptr);
    field->selectAll();
    QTest::keyClick(field, Qt::Key_Backspace);
    QTest::keyClicks(field, text);
}

bool optimiseAndWait(MainWindow& w, int timeout_ms = 30000)
{
    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    QTest::mouseClick(w.voyagePanel()->optimiseButton(), Qt::LeftButton);
    if (!w.optimiseJob()->isRunning() && done.isEmpty())
        return false;
    if (done.isEmpty() && !done.wait(timeout_ms))
        return false;
    return done.first().first().toBool();
}

} // namespace

TEST(MainWindow, OpensOnThePaperCaseReadyToRun)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    EXPECT_EQ(w.voyagePanel()->departureEditor()->port()->name, "Tokyo");
    EXPECT_EQ(w.voyagePanel()->arrivalEditor()->port()->name, "San Francisco");
    EXPECT_TRUE(w.voyagePanel()->optimiseButton()->isEnabled());
    EXPECT_FALSE(w.voyagePanel()->cancelButton()->isEnabled());
    EXPECT_FALSE(w.map()->layers().gridNodes) << "grid nodes are off by default";
    EXPECT_DOUBLE_EQ(w.map()->scene().viewport.centralMeridian_deg(), -170.0);
    EXPECT_EQ(w.resultsPanel()->comparisonTable()->rowCount(), 0);
}

TEST(MainWindow, OptimiseFillsTablesWithTheCoresResults)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    // Set the voyage through the panel: a 250 h limit instead of 240 h.
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("250"));
    const auto voyage = w.voyagePanel()->voyage();
    ASSERT_TRUE(voyage.has_value());
    EXPECT_DOUBLE_EQ(voyage->timeLimit_h, 250.0);

    QElapsedTimer t;
    t.start();
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    std::printf("window optimisation of the paper case: %.2f s\n", t.nsecsElapsed() / 1e9);

    const core::Plan expected = core::Planner(*voyage).run();
    QTableWidget* table = w.resultsPanel()->comparisonTable();
    ASSERT_EQ(table->rowCount(), int(expected.results.size()));
    for (int row = 0; row < table->rowCount(); ++row) {
        const core::StrategyResult& r = expected.results[std::size_t(row)];
        for (int c = 0; c < ResultsPanel::ColumnCount; ++c)
            EXPECT_EQ(table->item(row, c)->text(), ResultsPanel::cellText(r, ResultsPanel::Column(c)))
                << r.name() << " column " << c;
        if (r.feasible) {
            EXPECT_NEAR(table->item(row, ResultsPanel::Fuel)->text().toDouble(), r.fuel_t, 0.05 + 1e-9);
            EXPECT_NEAR(table->item(row, ResultsPanel::Eta)->text().toDouble(), r.eta_h, 0.05 + 1e-9);
            EXPECT_LE(r.eta_h, 250.0 + 1e-6);
        }
    }
    // The selected route's legs and chart.
    const std::string selected = w.resultsPanel()->selectedStrategy();
    const core::StrategyResult* sel = expected.find(selected);
    ASSERT_NE(sel, nullptr);
    EXPECT_EQ(w.resultsPanel()->legTable()->rowCount(), int(sel->legs.size()));
    EXPECT_EQ(w.resultsPanel()->chart()->rpmPointCount(), int(2 * sel->legs.size()));
    EXPECT_EQ(w.map()->scene().selectedStrategy, selected);
    EXPECT_FALSE(w.resultsStale());

    // Choosing another row selects that route on the map.
    table->selectRow(1);
    EXPECT_EQ(w.map()->scene().selectedStrategy, expected.results[1].name());

    // Changing the voyage afterwards marks the results stale.
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("260"));
    EXPECT_TRUE(w.resultsStale());
    EXPECT_TRUE(w.resultsPanel()->staleBanner()->isVisibleTo(w.resultsPanel()));
    EXPECT_TRUE(w.map()->scene().stale);
}

TEST(MainWindow, LandAndCoastDistanceFromThePanelReachTheRun)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    VoyagePanel* panel = w.voyagePanel();
    EXPECT_EQ(panel->voyage()->land, "default");
    EXPECT_DOUBLE_EQ(panel->voyage()->landSafetyDistance_nm, 2.0); // the default, Voyage.h
    typeInto(panel->field(QStringLiteral("Distance off the coast")), QStringLiteral("12.5"));
    EXPECT_DOUBLE_EQ(panel->voyage()->landSafetyDistance_nm, 12.5);
    typeInto(panel->field(QStringLiteral("Distance off the coast")), QStringLiteral("0"));

    // Land off: the paper case without land, whose variable rpm the README
    // and model.md §10 give as 82.86 % of the great circle at fixed rpm
    // (85.58 % with land, which closes 21 nodes near the coasts).
    panel->landSource()->setCurrentIndex(panel->landSource()->findData(QStringLiteral("none")));
    ASSERT_EQ(panel->voyage()->land, "none");
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    const core::StrategyResult* variable = w.plan()->find("variable-rpm");
    ASSERT_NE(variable, nullptr);
    // Proven within the default optimality gap of 0.1 % (0.08 points here).
    EXPECT_NEAR(variable->relativeFuel_pct, 82.86, 0.09);
    EXPECT_LE(variable->gap_pct, 0.1);
    for (const std::string& note : w.plan()->notes)
        EXPECT_EQ(note.find("land:"), std::string::npos) << note;
}

TEST(MainWindow, MapCountsTheLegsThePlannerClosed)
{
    // The paper case with max BN 5: the planner leaves legs that cross land
    // out of its graph, so the map must judge that graph, not every leg of
    // the grid (which once drew 291 closed legs against the plan's 289).
    MainWindow w(MainWindowOptions::headless());
    w.show();
    typeInto(w.voyagePanel()->field(QStringLiteral("Max Beaufort")), QStringLiteral("5"));
    ASSERT_TRUE(w.map()->scene().limits.maxBeaufort.has_value());
    // Typing elsewhere keeps the preview's grid and its graph of legs.
    const auto previewGraph = w.map()->scene().limitGraph;
    ASSERT_NE(previewGraph, nullptr);
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("240"));
    EXPECT_EQ(w.map()->scene().limitGraph, previewGraph);
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();

    ASSERT_EQ(w.plan()->limits.size(), 1u);
    const core::LimitReport& report = w.plan()->limits.front();
    EXPECT_EQ(report.limit, "max_beaufort");
    EXPECT_EQ(report.legsClosed, 289);
    const MapScene& scene = w.map()->scene();
    ASSERT_NE(scene.limitGraph, nullptr);
    EXPECT_EQ(scene.limitGraph.get(), w.plan()->graph.get()) << "the map judges the graph the plan was solved on";
    EXPECT_EQ(int(MapRenderer::closedLegs(scene).size()), report.legsClosed);

    // A new time limit sails the same passage: the preview keeps the run's
    // grid and the plan's land-checked legs instead of building its own.
    const core::PreparedPassagePtr& passage = w.planningState().planner()->passage();
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("250"));
    ASSERT_TRUE(w.resultsStale());
    EXPECT_EQ(w.map()->scene().grid, passage->grid());
    EXPECT_EQ(w.map()->scene().limitGraph.get(), w.plan()->graph.get());
    EXPECT_EQ(int(MapRenderer::closedLegs(w.map()->scene()).size()), report.legsClosed);
    // Another grid is another passage: the preview draws its own.
    typeInto(w.voyagePanel()->field(QStringLiteral("Stages")), QStringLiteral("20"));
    EXPECT_NE(w.map()->scene().grid, passage->grid());
    EXPECT_EQ(w.map()->scene().grid->stages(), 20);
}

TEST(MainWindow, CancelStopsASlowRunWithin200ms)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    typeInto(w.voyagePanel()->field(QStringLiteral("Stages")), QStringLiteral("160"));
    typeInto(w.voyagePanel()->field(QStringLiteral("Lateral nodes")), QStringLiteral("30"));
    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    QSignalSpy progress(w.optimiseJob(), &OptimiseJob::progress);
    QTest::mouseClick(w.voyagePanel()->optimiseButton(), Qt::LeftButton);
    ASSERT_TRUE(w.optimiseJob()->isRunning()) << w.lastError().toStdString();
    EXPECT_FALSE(w.voyagePanel()->optimiseButton()->isEnabled());
    EXPECT_TRUE(w.voyagePanel()->cancelButton()->isEnabled());
    // Cancel once the solver is really at work (its first progress report);
    // the GUI keeps answering meanwhile.
    if (progress.isEmpty()) {
        ASSERT_TRUE(progress.wait(10000)) << "no progress from the solver";
    }
    QTest::qWait(50);
    ASSERT_TRUE(w.optimiseJob()->isRunning()) << "the slow case finished before Cancel";
    w.map()->zoomBy(1.25);
    QElapsedTimer t;
    t.start();
    QTest::mouseClick(w.voyagePanel()->cancelButton(), Qt::LeftButton);
    if (done.isEmpty()) {
        ASSERT_TRUE(done.wait(2000));
    }
    const double stopped_ms = t.nsecsElapsed() / 1e6;
    // The worker itself returns at the solver's next progress check.
    QSignalSpy workerStopped(w.optimiseJob(), &OptimiseJob::workerStopped);
    if (w.optimiseJob()->workerBusy()) {
        ASSERT_TRUE(workerStopped.wait(5000));
    }
    std::printf("cancel to finished signal: %.1f ms (worker returned after %.1f ms); last progress before Cancel: %s\n",
                stopped_ms, w.optimiseJob()->lastWorkerCancelLatency_s() * 1000.0,
                progress.isEmpty() ? "none"
                                   : qPrintable(QStringLiteral("%1 %2")
                                                    .arg(progress.last().at(0).toDouble(), 0, 'f', 3)
                                                    .arg(progress.last().at(1).toString())));
    EXPECT_FALSE(done.first().first().toBool());
    EXPECT_TRUE(w.optimiseJob()->lastOutcome().cancelled);
    EXPECT_LT(stopped_ms, 200.0);
    EXPECT_LT(w.optimiseJob()->lastWorkerCancelLatency_s(), 3.0) << "the solver must notice the cancel";
    EXPECT_FALSE(w.optimiseJob()->workerBusy());
    EXPECT_TRUE(w.voyagePanel()->optimiseButton()->isEnabled());
    EXPECT_EQ(w.plan(), nullptr);
}

TEST(MainWindow, InvalidValueIsMarkedAndBlocksTheRun)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    NumberField* lat = w.voyagePanel()->departureEditor()->latitudeField();
    typeInto(lat, QStringLiteral("95"));
    EXPECT_TRUE(lat->hasError());
    EXPECT_NE(lat->styleSheet(), QString());
    EXPECT_FALSE(w.startOptimisation());
    EXPECT_FALSE(w.optimiseJob()->isRunning());
    EXPECT_TRUE(w.lastError().contains(QStringLiteral("Departure latitude"))) << w.lastError().toStdString();
    EXPECT_TRUE(w.voyagePanel()->messageLabel()->text().contains(QStringLiteral("outside")));

    typeInto(lat, QStringLiteral("34.8"));
    EXPECT_FALSE(lat->hasError());
    NumberField* lo = w.voyagePanel()->field(QStringLiteral("rpm min"));
    typeInto(lo, QStringLiteral("95"));
    EXPECT_FALSE(w.voyagePanel()->voyage().has_value());
    EXPECT_TRUE(lo->hasError()) << "rpm min above rpm max is marked";
}

TEST(MainWindow, RpmOutsideTheFittedRangeIsMarkedUntilExtrapolating)
{
    // The paper ship's curves are fitted over 62.76–98.42 rpm; 200 rpm once
    // planned 11 428 t for the great circle without a word.
    MainWindow w(MainWindowOptions::headless());
    w.show();
    VoyagePanel* panel = w.voyagePanel();
    NumberField* rpmMax = panel->field(QStringLiteral("rpm max"));
    typeInto(rpmMax, QStringLiteral("200"));
    EXPECT_TRUE(rpmMax->hasError());
    EXPECT_TRUE(rpmMax->toolTip().contains(QStringLiteral("fitted range 62.76"))) << rpmMax->toolTip().toStdString();
    EXPECT_FALSE(panel->field(QStringLiteral("rpm min"))->hasError()) << "65 rpm is inside the fitted range";
    const QString message = panel->messageLabel()->text();
    EXPECT_TRUE(message.contains(QStringLiteral("rpm max"))) << message.toStdString();
    EXPECT_TRUE(message.contains(QStringLiteral("Extrapolate the ship's curves"))) << message.toStdString();
    EXPECT_FALSE(w.startOptimisation());

    // Extrapolating is the user's choice: the field is no longer refused,
    // the panel says what is extrapolated, and so do the results' notes.
    panel->extrapolateShip()->setChecked(true);
    EXPECT_FALSE(rpmMax->hasError());
    EXPECT_TRUE(panel->messageLabel()->text().contains(QStringLiteral("Extrapolating"))) << panel->messageLabel()->text().toStdString();
    ASSERT_TRUE(panel->voyage().has_value());
    EXPECT_TRUE(panel->voyage()->ship.extrapolate);
    for (const char* name : {"fixed-speed", "fixed-rpm", "variable-rpm", "great-circle-fixed-speed"})
        panel->findChild<QCheckBox*>(QString::fromUtf8(name))->setChecked(false);
    ASSERT_TRUE(optimiseAndWait(w, 120000)) << w.lastError().toStdString();
    bool noted = false;
    for (const std::string& note : w.plan()->notes)
        noted = noted || note.find("outside the ship's fitted range") != std::string::npos;
    EXPECT_TRUE(noted);
    EXPECT_TRUE(w.resultsPanel()->notesLabel()->text().contains(QStringLiteral("results extrapolated")))
        << w.resultsPanel()->notesLabel()->text().toStdString();
}

TEST(MainWindow, HoverShowsPositionBeaufortAndCurrent)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    MapWidget* map = w.map();
    const QPointF s = map->scene().viewport.toScreen({35.0, -160.0});
    QTest::mouseMove(map, s.toPoint());
    const QLabel* label = w.statusBar()->findChild<QLabel*>(QStringLiteral("cursorLabel"));
    ASSERT_NE(label, nullptr);
    EXPECT_TRUE(label->text().contains(QStringLiteral("BN"))) << label->text().toStdString();
    EXPECT_TRUE(label->text().contains(QStringLiteral("m/s"))) << label->text().toStdString();
    EXPECT_TRUE(label->text().contains(QStringLiteral("° W"))) << label->text().toStdString();
}

TEST(MainWindow, HoverOverLandSaysLand)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    QTest::mouseMove(w.map(), w.map()->scene().viewport.toScreen({36.3, 138.6}).toPoint());
    const QLabel* label = w.statusBar()->findChild<QLabel*>(QStringLiteral("cursorLabel"));
    ASSERT_NE(label, nullptr);
    EXPECT_TRUE(label->text().contains(QStringLiteral("land"))) << label->text().toStdString();
}

TEST(MainWindow, RemembersLayoutLayersAndProjection)
{
    QSettings settings;
    settings.clear();
    {
        MainWindowOptions o = MainWindowOptions::headless();
        o.rememberLayout = true;
        MainWindow w(o);
        w.show();
        w.layerPanel()->toggle(QStringLiteral("gridNodes"))->setChecked(true);
        w.layerPanel()->setProjection(ProjectionKind::Equirectangular);
        w.map()->setProjection(ProjectionKind::Equirectangular);
        w.resize(1234, 876);
        w.close();
    }
    MainWindowOptions o = MainWindowOptions::headless();
    o.rememberLayout = true;
    MainWindow again(o);
    EXPECT_TRUE(again.map()->layers().gridNodes);
    EXPECT_EQ(again.map()->scene().viewport.projectionKind(), ProjectionKind::Equirectangular);
    EXPECT_EQ(again.size(), QSize(1234, 876));
    settings.clear();
}

TEST(MainWindow, PickDepartureOnTheMap)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    PositionEditor* dep = w.voyagePanel()->departureEditor();
    dep->findChild<QToolButton*>()->click();
    const QPointF s = w.map()->scene().viewport.toScreen({30.0, 150.0});
    QTest::mouseClick(w.map(), Qt::LeftButton, {}, s.toPoint());
    const auto port = dep->port();
    ASSERT_TRUE(port.has_value());
    EXPECT_NEAR(port->position.lat_deg, 30.0, 0.3);
    EXPECT_NEAR(port->position.lon_deg, 150.0, 0.3);
    EXPECT_FALSE(dep->pickArmed());
}

TEST(MainWindow, SaveOpenAndExportFiles)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    MainWindow w(MainWindowOptions::headless());
    w.show();
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("245"));
    const QString voyagePath = dir.filePath(QStringLiteral("v.json"));
    ASSERT_TRUE(w.saveVoyageFile(voyagePath)) << w.lastError().toStdString();

    MainWindow other(MainWindowOptions::headless());
    ASSERT_TRUE(other.openVoyageFile(voyagePath)) << other.lastError().toStdString();
    EXPECT_DOUBLE_EQ(other.voyagePanel()->voyage()->timeLimit_h, 245.0);

    const QString broken = dir.filePath(QStringLiteral("broken.json"));
    QFile f(broken);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{ \"time_limit_h\": ");
    f.close();
    EXPECT_FALSE(other.openVoyageFile(broken));
    EXPECT_TRUE(other.lastError().contains(broken)) << other.lastError().toStdString();
    EXPECT_FALSE(other.saveVoyageFile(QStringLiteral("/nonexistent-dir/v.json")));
    EXPECT_TRUE(other.lastError().contains(QStringLiteral("/nonexistent-dir/v.json")));

    EXPECT_FALSE(w.exportRoute(dir.filePath(QStringLiteral("r.geojson")))) << "nothing to export before a run";
    ASSERT_TRUE(optimiseAndWait(w));
    EXPECT_FALSE(w.exportRoute(dir.filePath(QStringLiteral("r.docx"))));
    EXPECT_TRUE(w.lastError().contains(QStringLiteral("r.docx")));
    for (const char* name : {"r.rtz", "r.gpx", "r.geojson", "r.kml", "r.csv"}) {
        const QString path = dir.filePath(QString::fromLatin1(name));
        EXPECT_TRUE(w.exportRoute(path)) << w.lastError().toStdString();
        EXPECT_GT(QFileInfo(path).size(), 200);
    }
    const QString png = dir.filePath(QStringLiteral("map.png"));
    const QString svg = dir.filePath(QStringLiteral("map.svg"));
    ASSERT_TRUE(w.exportMapPng(png));
    ASSERT_TRUE(w.exportMapSvg(svg));
    EXPECT_EQ(QImage(png).size(), w.map()->size());
    QFile s(svg);
    ASSERT_TRUE(s.open(QIODevice::ReadOnly));
    EXPECT_TRUE(s.readAll().contains("<svg"));
}
