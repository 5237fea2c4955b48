// File → Import route in the real window, off screen: a route exported
// through core comes back as a map layer and a row of the comparison table,
// evaluated on the worker exactly as core evaluates it; bad files end in an
// error that names them.

#include "map/MapStyle.h"
#include "plan/Planner.h"
#include "plan/RouteEvaluation.h"
#include "plan/TrackAtSea.h"
#include "routefiles/RouteReader.h"
#include "routefiles/RouteWriter.h"
#include "util/Error.h"
#include "window/MainWindow.h"
#include "WindowRuns.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest/QTest>
#include <gtest/gtest.h>

#include <cmath>

using namespace passage;
using namespace passage::ui;

namespace {

bool optimiseAndWait(MainWindow& w, int timeout_ms = 60000)
{
    return passage::ui::test::optimiseAndWait(w, timeout_ms);
}

/// Imports through the menu's slot and waits for the worker; the signal's ok flag.
bool importAndWait(MainWindow& w, const QString& path)
{
    QSignalSpy done(&w, &MainWindow::routeImported);
    if (!w.importRoute(path))
        return false;
    EXPECT_TRUE(w.optimiseJob()->isEvaluating() || !done.isEmpty()) << "evaluated on the worker, not inline";
    if (done.isEmpty() && !done.wait(60000))
        return false;
    return done.first().first().toBool();
}

int rowOf(QTableWidget* table, const QString& label)
{
    for (int row = 0; row < table->rowCount(); ++row)
        if (table->item(row, ResultsPanel::Strategy)->text() == label)
            return row;
    return -1;
}

double coreEvaluation_t(const core::Voyage& voyage, const QString& path)
{
    const core::Route route = core::readRoute(path.toStdString());
    std::vector<core::LatLon> track;
    for (const auto& wp : route.waypoints)
        track.push_back(wp.position);
    return core::evaluateRoute(voyage, track, core::Strategy::VariableRpm, core::makeEnvironment(voyage)).fuel_t;
}

/// Pixels close to the imported routes' orange.
int orangePixels(const QImage& image)
{
    const QColor orange = MapStyle::importedRoute();
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - orange.red()) < 20 && std::abs(c.green() - orange.green()) < 20
                && std::abs(c.blue() - orange.blue()) < 20)
                ++n;
        }
    return n;
}

} // namespace

TEST(RouteImport, PlansOwnFixedRpmRouteComesBackAsARowAndALayer)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    const auto plan = w.plan();
    ASSERT_NE(plan, nullptr);
    const core::StrategyResult* fixed = plan->find("fixed-rpm");
    const core::StrategyResult* reference = plan->find("great-circle-fixed-rpm");
    ASSERT_TRUE(fixed && fixed->feasible);
    ASSERT_TRUE(reference && reference->feasible);
    const int planRows = w.resultsPanel()->comparisonTable()->rowCount();
    EXPECT_EQ(orangePixels(w.map()->renderNow()), 0) << "no imported layer before an import";

    // Export the plan's own fixed-rpm route through core, as GeoJSON (every leg kept).
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("fixed-rpm.geojson"));
    core::writeRoute(core::routeFromResult(*fixed, "fixed-rpm", plan->voyage.departureTimeText()), core::RouteFormat::GeoJson,
                     path.toStdString());

    ASSERT_TRUE(importAndWait(w, path)) << w.lastError().toStdString();
    ASSERT_EQ(w.importedResults().size(), 1U);
    const core::StrategyResult& imported = *w.importedResults().front();
    const QString label = QStringLiteral("imported: fixed-rpm.geojson");
    EXPECT_EQ(QString::fromStdString(imported.name()), label);
    ASSERT_TRUE(imported.feasible) << imported.infeasibleReason;

    // The table row: core's own evaluation of the same track.
    QTableWidget* table = w.resultsPanel()->comparisonTable();
    ASSERT_EQ(table->rowCount(), planRows + 1);
    const int row = rowOf(table, label);
    ASSERT_GE(row, 0);
    const auto voyage = w.voyagePanel()->voyage();
    ASSERT_TRUE(voyage.has_value());
    const double expected_t = coreEvaluation_t(*voyage, path);
    EXPECT_NEAR(imported.fuel_t, expected_t, 1e-6 * expected_t);
    const core::StrategyResult& shownRow = w.shownPlan()->results[std::size_t(row)];
    for (int c = 0; c < ResultsPanel::ColumnCount; ++c)
        EXPECT_EQ(table->item(row, c)->text(), ResultsPanel::cellText(shownRow, ResultsPanel::Column(c))) << "column " << c;
    EXPECT_NEAR(table->item(row, ResultsPanel::Fuel)->text().toDouble(), expected_t, 0.05 + 1e-9);
    EXPECT_NEAR(shownRow.relativeFuel_pct, 100.0 * imported.fuel_t / reference->fuel_t, 1e-9);
    EXPECT_LE(imported.eta_h, voyage->timeLimit_h + 1e-6);
    // Least fuel along the fixed-rpm route can only do better than fixed rpm on it.
    EXPECT_LE(imported.fuel_t, fixed->fuel_t * (1.0 + 1e-9));
    std::printf("fixed-rpm %.3f t, the same route imported at least fuel %.3f t (core %.3f t)\n", fixed->fuel_t,
                imported.fuel_t, expected_t);

    // Selected at once: legs, chart and map show it.
    EXPECT_EQ(w.resultsPanel()->selectedStrategy(), label.toStdString());
    EXPECT_EQ(w.resultsPanel()->legTable()->rowCount(), int(imported.legs.size()));
    EXPECT_EQ(w.map()->scene().selectedStrategy, label.toStdString());
    EXPECT_EQ(w.plan(), plan) << "the optimised plan itself is untouched";

    // Another route selected: the imported one is drawn orange, dash-dot.
    w.resultsPanel()->selectStrategy("variable-rpm");
    const QImage withLayer = w.map()->renderNow();
    withLayer.save(QStringLiteral("/tmp/passage_import_map.png"));
    const int orange = orangePixels(withLayer);
    EXPECT_GT(orange, 100) << "the imported layer (and its legend entry) is drawn";

    // Its layer toggle hides it, and the legend entry with it.
    QCheckBox* toggle = w.layerPanel()->toggle(QStringLiteral("importedRoutes"));
    ASSERT_NE(toggle, nullptr);
    toggle->setChecked(false);
    EXPECT_FALSE(w.map()->layers().importedRoutes);
    EXPECT_LT(orangePixels(w.map()->renderNow()), orange / 10);
    toggle->setChecked(true);

    // Optimising again keeps the imported row, after the plan's.
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    EXPECT_EQ(table->rowCount(), int(w.plan()->results.size()) + 1);
    EXPECT_GE(rowOf(table, label), 0);
}

TEST(RouteImport, HandWrittenGpxWithoutAPlanAcross180)
{
    MainWindow w(MainWindowOptions::headless());
    const auto voyage = w.voyagePanel()->voyage();
    ASSERT_TRUE(voyage.has_value());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("across.gpx"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QStringLiteral("<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"test\" "
                           "xmlns=\"http://www.topografix.com/GPX/1/1\"><rte>"
                           "<rtept lat=\"%1\" lon=\"%2\"/><rtept lat=\"44\" lon=\"179.5\"/>"
                           "<rtept lat=\"44\" lon=\"-179.5\"/><rtept lat=\"%3\" lon=\"%4\"/></rte></gpx>\n")
                .arg(voyage->departure.position.lat_deg, 0, 'f', 4)
                .arg(voyage->departure.position.lon_deg, 0, 'f', 4)
                .arg(voyage->arrival.position.lat_deg, 0, 'f', 4)
                .arg(voyage->arrival.position.lon_deg, 0, 'f', 4)
                .toUtf8());
    f.close();
    ASSERT_TRUE(importAndWait(w, path)) << w.lastError().toStdString();
    QTableWidget* table = w.resultsPanel()->comparisonTable();
    ASSERT_EQ(table->rowCount(), 1);
    const core::StrategyResult& imported = *w.importedResults().front();
    const double expected_t = coreEvaluation_t(*voyage, path);
    if (imported.feasible)
        EXPECT_NEAR(imported.fuel_t, expected_t, 1e-6 * expected_t);
    EXPECT_EQ(table->item(0, ResultsPanel::RelativeFuel)->text(), QStringLiteral("—")) << "no plan to compare with";
    EXPECT_EQ(w.plan(), nullptr);
}

TEST(RouteImport, BadFilesEndInAnErrorNamingThem)
{
    MainWindow w(MainWindowOptions::headless());
    QTemporaryDir dir;
    auto write = [&](const QString& name, const QByteArray& text) {
        const QString path = dir.filePath(name);
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
        return path;
    };
    const QString malformed = write(QStringLiteral("broken.gpx"), "<gpx><rte><rtept lat=\"1\"");
    const QString oneWaypoint = write(QStringLiteral("one.csv"), "lat,lon\n35,140\n");
    const QString empty = write(QStringLiteral("empty.geojson"), "");
    for (const QString& path : {malformed, oneWaypoint, empty, dir.filePath(QStringLiteral("missing.rtz"))}) {
        QSignalSpy done(&w, &MainWindow::routeImported);
        EXPECT_FALSE(w.importRoute(path)) << path.toStdString();
        EXPECT_TRUE(w.lastError().contains(path)) << w.lastError().toStdString();
        EXPECT_FALSE(w.optimiseJob()->isEvaluating());
        std::printf("%s\n", w.lastError().toStdString().c_str());
    }
    EXPECT_TRUE(w.importedResults().empty());
    EXPECT_EQ(w.resultsPanel()->comparisonTable()->rowCount(), 0);
}

TEST(RouteImport, ARouteOverLandIsRefusedWithTheCliMessage)
{
    MainWindow w(MainWindowOptions::headless());
    const auto voyage = w.voyagePanel()->voyage();
    ASSERT_TRUE(voyage.has_value());
    ASSERT_EQ(voyage->land, "default") << "the window's voyage checks the shipped land";
    QTemporaryDir dir;
    // Off San Francisco to Denver (39.7N 105.0W) and back out to sea: leg 0
    // runs about 850 nm over the United States.
    const QString path = dir.filePath(QStringLiteral("denver.csv"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("lat_deg,lon_deg\n37.5,-124\n39.7,-105\n30,-130\n");
    f.close();
    // What passage-cli evaluate says of it (EvaluateCommand.cpp).
    std::string cli;
    try {
        core::requireTrackAtSea(*voyage, {{37.5, -124.0}, {39.7, -105.0}, {30.0, -130.0}},
                                "route file '" + path.toStdString() + "'");
    } catch (const core::InputError& e) {
        cli = e.what();
    }
    ASSERT_NE(cli.find("leg 0 (waypoint 0 to 1) crosses land"), std::string::npos) << cli;

    EXPECT_FALSE(importAndWait(w, path));
    EXPECT_EQ(w.lastError().toStdString(), cli);
    EXPECT_EQ(w.statusText().toStdString(), cli) << "shown in the status bar, where import errors go";
    EXPECT_TRUE(w.importedResults().empty());
    EXPECT_EQ(w.resultsPanel()->comparisonTable()->rowCount(), 0);
}
