// The window and the sea route: infeasible reasons in the table row in the
// panel's words, the baselines named after the plan's base route, the map
// framing new ports and a new plan across 180°, and the base route, canals
// and closed areas of a plan reaching the map, the layer panel and the
// legend. The plan whose base route is not the great circle is made here
// (the paper case's run with its base route and areas replaced): the core
// does not yet plan one.

#include "map/MapLegend.h"
#include "map/MapRenderer.h"
#include "map/MapStyle.h"
#include "panels/PanelWords.h"
#include "plan/Planner.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QtTest/QTest>
#include <gtest/gtest.h>

#include <memory>

using namespace passage;
using namespace passage::ui;
using core::LatLon;

namespace {

const char* kGridReason = "no sea route within ±300 nm of the great circle; widen grid.lateral_nodes or "
                          "grid.lateral_spacing_nm";

core::StrategyResult infeasible(core::Strategy s, const std::string& reason)
{
    core::StrategyResult r;
    r.strategy = s;
    r.feasible = false;
    r.infeasibleReason = reason;
    return r;
}

core::StrategyResult feasible(core::Strategy s, double fuel_t)
{
    core::StrategyResult r;
    r.strategy = s;
    r.feasible = true;
    r.fuel_t = fuel_t;
    r.co2_t = 3.2 * fuel_t;
    r.eta_h = 230.0;
    r.distance_nm = 4500.0;
    r.relativeFuel_pct = 100.0;
    r.rpm = 80.0;
    return r;
}

std::shared_ptr<const core::Plan> tablePlan(bool baseRouteIsGreatCircle)
{
    auto plan = std::make_shared<core::Plan>();
    plan->baseRouteIsGreatCircle = baseRouteIsGreatCircle;
    plan->results = {infeasible(core::Strategy::FixedSpeed, kGridReason),
                     infeasible(core::Strategy::VariableRpm,
                                "no route can be sailed at 90.0 rpm with the sea met on the way within the limits "
                                "(max_beaufort 5.0, max_wave_height_m 4.0)"),
                     feasible(core::Strategy::GreatCircleFixedSpeed, 1180.0),
                     feasible(core::Strategy::GreatCircleFixedRpm, 1170.0)};
    plan->notes = {"limit max_beaufort 5.0: excludes 289 of 3010 legs of the grid"};
    return plan;
}

/// The labels (form rows, checkboxes) inside a group box of the panel.
QStringList labelsIn(const QGroupBox* box)
{
    QStringList labels;
    for (const QLabel* l : box->findChildren<QLabel*>())
        labels << l->text();
    for (const QAbstractButton* b : box->findChildren<QAbstractButton*>())
        labels << b->text();
    return labels;
}

/// The paper case's run, solved once for the tests that need a planner.
const OptimiseOutcome& paperOutcome()
{
    static const OptimiseOutcome out = [] {
        OptimiseOutcome o;
        const core::Voyage v = core::voyageFromJson(core::voyagePresetJson("paper"), "paper preset");
        o.planner = std::make_shared<const core::Planner>(v);
        o.plan = std::make_shared<const core::Plan>(o.planner->run());
        return o;
    }();
    return out;
}

/// The paper run as if its great circle were closed: the base route bent
/// south round a closed area on the great circle, with a canal closed to
/// the ship, the baselines named after the base route.
OptimiseOutcome bentPaperOutcome()
{
    OptimiseOutcome out = paperOutcome();
    auto plan = std::make_shared<core::Plan>(*out.plan);
    plan->baseRouteIsGreatCircle = false;
    std::vector<LatLon> bent;
    const std::size_t n = plan->baseRoute.size();
    for (std::size_t i = 0; i < n; ++i) {
        const double f = double(i) / double(n - 1);
        LatLon p = plan->baseRoute[i];
        p.lat_deg -= 7.0 * std::sin(f * core::kPi);
        bent.push_back(p);
    }
    plan->baseRoute = bent;
    plan->closedAreas = {{"Exercise area (test)", {{{44.0, 165.0}, {44.0, -175.0}, {50.0, -175.0}, {50.0, 165.0}}}}};
    plan->canals = {{"test", "Test Canal", {{52.0, -176.5}, {51.6, -175.8}}, false,
                     "Test Canal closed: the ship does not fit (draught 12.0 m exceeds 9.5 m)", false}};
    out.plan = plan;
    out.elapsed_s = 1.0;
    return out;
}

void settle()
{
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents();
}

/// The departure, the arrival and the base route are on the map, inside
/// the margin and not under the legend box.
void expectFramed(const MapWidget& map)
{
    const MapScene& s = map.scene();
    const QRectF legend = MapLegend::boxRect(s, 0);
    const double margin = 0.5 * MapViewport::voyageMargin_px(QRectF(QPointF(0, 0), QSizeF(s.viewport.size())));
    std::vector<LatLon> points = s.baseRoute;
    points.push_back(s.departure.position);
    points.push_back(s.arrival.position);
    for (const LatLon& p : points) {
        const QPointF q = s.viewport.toScreen(p);
        EXPECT_GE(q.x(), margin) << p.lat_deg << ", " << p.lon_deg;
        EXPECT_LE(q.x(), s.viewport.size().width() - margin) << p.lat_deg << ", " << p.lon_deg;
        EXPECT_GE(q.y(), margin) << p.lat_deg << ", " << p.lon_deg;
        EXPECT_LE(q.y(), s.viewport.size().height() - margin) << p.lat_deg << ", " << p.lon_deg;
        EXPECT_FALSE(legend.contains(q)) << "under the legend: " << p.lat_deg << ", " << p.lon_deg;
    }
}

} // namespace

TEST(PanelWords, CoreKeysBecomeThePanelsLabelsAndBoxes)
{
    EXPECT_EQ(inPanelWords(kGridReason),
              QStringLiteral("no sea route within ±300 nm of the great circle; widen Lateral nodes or Lateral spacing "
                             "in the Grid box"));
    EXPECT_EQ(inPanelWords("no route can be sailed at 25.0 kn with the sea met on the way within the limits "
                           "(max_beaufort 5.0, max_wave_height_m 4.0)"),
              QStringLiteral("no route can be sailed at 25.0 kn with the sea met on the way within the limits "
                             "(Max Beaufort 5.0, Max wave height 4.0 in the Weather and limits box)"));
    EXPECT_EQ(inPanelWords("limit max_wave_height_m 4.0: excludes 12 of 3010 legs"),
              QStringLiteral("limit Max wave height 4.0 in the Weather and limits box: excludes 12 of 3010 legs"));
    // Keys of different boxes each name their own.
    EXPECT_EQ(inPanelWords("raise time_limit_h or grid.stages"),
              QStringLiteral("raise Time limit in the Voyage box or Stages in the Grid box"));
    // A strategy's file name becomes its name in the table.
    EXPECT_EQ(inPanelWords("great-circle-fixed-rpm is infeasible, so relative fuel is not reported", false),
              QStringLiteral("Base route, fixed rpm is infeasible, so relative fuel is not reported"));
    EXPECT_EQ(inPanelWords("great-circle-fixed-rpm is infeasible", true),
              QStringLiteral("Great circle, fixed rpm is infeasible"));
    // Words that merely look like keys stay.
    EXPECT_EQ(inPanelWords("the grid has no land"), QStringLiteral("the grid has no land"));
}

TEST(PanelWords, EveryLabelIsInThePanelInItsBox)
{
    MainWindow w(MainWindowOptions::headless());
    const QList<QGroupBox*> boxes = w.voyagePanel()->findChildren<QGroupBox*>();
    for (const PanelField& f : panelFields()) {
        const QString box = QString::fromUtf8(f.box.data(), qsizetype(f.box.size()));
        const QString label = QString::fromUtf8(f.label.data(), qsizetype(f.label.size()));
        const QGroupBox* found = nullptr;
        for (const QGroupBox* b : boxes)
            if (b->title() == box || b->title().startsWith(box + QLatin1Char(' ')))
                found = b;
        ASSERT_NE(found, nullptr) << "no box " << box.toStdString() << " for " << f.key;
        EXPECT_TRUE(labelsIn(found).contains(label))
            << f.key << ": no “" << label.toStdString() << "” in the " << box.toStdString() << " box";
    }
}

TEST(SeaRouteWindow, InfeasibleRowShowsItsReasonInThePanelsWords)
{
    ResultsPanel panel;
    panel.resize(1000, 300);
    panel.show();
    panel.setPlan(tablePlan(true));
    QTableWidget* table = panel.comparisonTable();
    ASSERT_EQ(table->rowCount(), 4);
    const QString reason = table->item(0, ResultsPanel::Fuel)->text();
    EXPECT_EQ(reason, QStringLiteral("infeasible: no sea route within ±300 nm of the great circle; widen Lateral "
                                     "nodes or Lateral spacing in the Grid box"));
    EXPECT_FALSE(reason.contains(QStringLiteral("grid.")));
    EXPECT_TRUE(table->item(1, ResultsPanel::Fuel)->text().contains(QStringLiteral("Max Beaufort 5.0")));
    // The reason spans the row after the name; the full text is the tooltip.
    EXPECT_EQ(table->columnSpan(0, ResultsPanel::Fuel), ResultsPanel::ColumnCount - ResultsPanel::Fuel);
    EXPECT_EQ(table->item(0, ResultsPanel::Fuel)->toolTip(), reason);
    EXPECT_EQ(table->columnSpan(2, ResultsPanel::Fuel), 1) << "a feasible row keeps its columns";
    // The long reason does not widen the Fuel column: it is elided in its span.
    EXPECT_LT(table->columnWidth(ResultsPanel::Fuel), 140);
    EXPECT_GT(table->visualRect(table->model()->index(0, ResultsPanel::Fuel)).width(),
              2 * table->columnWidth(ResultsPanel::Fuel));
    // The notes under the tables too.
    EXPECT_EQ(panel.notesLabel()->text(),
              QStringLiteral("limit Max Beaufort 5.0 in the Weather and limits box: excludes 289 of 3010 legs of the grid"));
    // A new plan without infeasible rows clears the spans.
    panel.setPlan(paperOutcome().plan);
    for (int row = 0; row < table->rowCount(); ++row)
        EXPECT_EQ(table->columnSpan(row, ResultsPanel::Fuel), 1);
}

TEST(SeaRouteWindow, BaselinesAreNamedAfterTheBaseRoute)
{
    ResultsPanel panel;
    panel.setPlan(tablePlan(false));
    QTableWidget* table = panel.comparisonTable();
    EXPECT_EQ(table->item(2, ResultsPanel::Strategy)->text(), QStringLiteral("Base route, fixed speed"));
    EXPECT_EQ(table->item(3, ResultsPanel::Strategy)->text(), QStringLiteral("Base route, fixed rpm"));
    EXPECT_EQ(table->horizontalHeaderItem(ResultsPanel::RelativeFuel)->toolTip(),
              QStringLiteral("Fuel as a percentage of Base route, fixed rpm"));
    panel.setPlan(tablePlan(true));
    EXPECT_EQ(table->item(2, ResultsPanel::Strategy)->text(), QStringLiteral("Great circle, fixed speed"));
    EXPECT_EQ(table->item(3, ResultsPanel::Strategy)->text(), QStringLiteral("Great circle, fixed rpm"));
    EXPECT_EQ(MapStyle::strategyLabel("variable-rpm", false), QStringLiteral("Variable rpm"));
}

TEST(SeaRouteWindow, RealLimitReasonReadsInThePanelsWords)
{
    // Max BN 2 on the paper case: no strategy can sail; the core's reason
    // names the limit by its key, the table by its label.
    MainWindow w(MainWindowOptions::headless());
    core::Voyage v = core::voyageFromJson(core::voyagePresetJson("paper"), "paper preset");
    v.limits.maxBeaufort = 2.0;
    OptimiseOutcome out;
    out.planner = std::make_shared<const core::Planner>(v);
    out.plan = std::make_shared<const core::Plan>(out.planner->run());
    emit w.optimiseJob()->finished(out);
    QTableWidget* table = w.resultsPanel()->comparisonTable();
    int infeasibleRows = 0;
    for (int row = 0; row < table->rowCount(); ++row) {
        const core::StrategyResult& r = out.plan->results[std::size_t(row)];
        if (r.feasible)
            continue;
        ++infeasibleRows;
        const QString text = table->item(row, ResultsPanel::Fuel)->text();
        EXPECT_FALSE(text.contains(QStringLiteral("max_beaufort"))) << text.toStdString();
        if (r.infeasibleReason.find("max_beaufort") != std::string::npos) {
            EXPECT_TRUE(text.contains(QStringLiteral("Max Beaufort 2.0 in the Weather and limits box")))
                << text.toStdString();
        }
    }
    EXPECT_GT(infeasibleRows, 0);
}

TEST(SeaRouteWindow, NewPortsInThePanelAreFramed)
{
    MainWindow w(MainWindowOptions::headless());
    w.resize(1366, 768);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    settle();
    core::Voyage v = *w.voyagePanel()->voyage();
    // Lisbon → New York: the Atlantic, far from the paper case's Pacific.
    v.departure = {"Lisbon approach", {38.6, -9.5}, "", false};
    v.arrival = {"New York approach", {40.4, -73.8}, "", false};
    w.voyagePanel()->setVoyage(v);
    emit w.voyagePanel()->edited();
    EXPECT_DOUBLE_EQ(w.map()->scene().viewport.centralMeridian_deg(), -40.0);
    expectFramed(*w.map());
    // Across 180°: Yokohama → Juan de Fuca, centred on the Pacific.
    v.departure = {"Yokohama approach", {35.2, 139.8}, "", false};
    v.arrival = {"Juan de Fuca approach", {48.4, -124.9}, "", false};
    w.voyagePanel()->setVoyage(v);
    emit w.voyagePanel()->edited();
    const double central = w.map()->scene().viewport.centralMeridian_deg();
    EXPECT_TRUE(central >= 170.0 || central <= -160.0) << central;
    expectFramed(*w.map());
}

TEST(SeaRouteWindow, APlanWithABaseRouteReachesTheMapLayersLegendAndTable)
{
    MainWindow w(MainWindowOptions::headless());
    w.resize(1366, 768);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    w.map()->zoomBy(3.0);   // the user looked closer: a new plan frames the voyage again
    const OptimiseOutcome out = bentPaperOutcome();
    emit w.optimiseJob()->finished(out);
    settle();
    const MapScene& s = w.map()->scene();
    EXPECT_FALSE(s.baseRouteIsGreatCircle);
    EXPECT_EQ(s.baseRoute.size(), out.plan->baseRoute.size());
    ASSERT_NE(s.seaRoute, nullptr);
    EXPECT_EQ(s.seaRoute->closedAreas.size(), 1u);
    EXPECT_EQ(w.layerPanel()->toggle(QStringLiteral("baseRoute"))->text(),
              QStringLiteral("Base route (shortest sea route)"));
    EXPECT_TRUE(w.layerPanel()->toggle(QStringLiteral("canalsAndClosedAreas"))->isChecked());
    const QStringList legend = MapLegend::lineLabels(s, 0);
    EXPECT_EQ(legend.first(), QStringLiteral("Base route (shortest sea route)"));
    EXPECT_TRUE(legend.contains(QStringLiteral("Canal closed: Test Canal")));
    EXPECT_TRUE(legend.contains(QStringLiteral("Closed area: Exercise area (test)")));
    QTableWidget* table = w.resultsPanel()->comparisonTable();
    QStringList names;
    for (int row = 0; row < table->rowCount(); ++row)
        names << table->item(row, ResultsPanel::Strategy)->text();
    EXPECT_TRUE(names.contains(QStringLiteral("Base route, fixed rpm")));
    EXPECT_FALSE(names.join(QLatin1Char('|')).contains(QStringLiteral("Great circle")));
    const double central = s.viewport.centralMeridian_deg();
    EXPECT_TRUE(central >= 170.0 || central <= -160.0) << central;
    expectFramed(*w.map());
    // The hover read-out says why the canal is closed.
    w.map()->cursorMoved(s.viewport.toGeo(s.viewport.toScreen({51.8, -176.1})));
    const QLabel* cursor = w.findChild<QLabel*>(QStringLiteral("cursorLabel"));
    ASSERT_NE(cursor, nullptr);
    EXPECT_TRUE(cursor->text().contains(QStringLiteral("Test Canal closed: the ship does not fit")))
        << cursor->text().toStdString();

    // Ports changed afterwards: the great circle of the new voyage, under its name, no canals.
    core::Voyage v = *w.voyagePanel()->voyage();
    v.arrival = {"Honolulu approach", {21.2, -157.9}, "", false};
    w.voyagePanel()->setVoyage(v);
    emit w.voyagePanel()->edited();
    EXPECT_TRUE(w.map()->scene().baseRouteIsGreatCircle);
    EXPECT_EQ(w.map()->scene().seaRoute, nullptr);
    EXPECT_EQ(w.layerPanel()->toggle(QStringLiteral("baseRoute"))->text(), QStringLiteral("Great circle"));
    // The results of the old ports are dropped (issue 13), and the map is
    // framed on the new voyage, not on the routes to San Francisco.
    EXPECT_EQ(w.plan(), nullptr);
    EXPECT_EQ(w.map()->scene().plan, nullptr);
    expectFramed(*w.map());
    const MapViewport& view = w.map()->scene().viewport;
    EXPECT_LT(view.eastEdge_deg(), view.unwrap(-122.7)) << "the old arrival, San Francisco, is not framed";
}

TEST(SeaRouteWindow, ScreenshotsAtLaptopAndDesktopSizesKeepTheVoyageClearOfTheLegend)
{
    for (const QSize size : {QSize(1366, 768), QSize(1600, 1000)}) {
        MainWindow w(MainWindowOptions::headless());
        w.resize(size);
        w.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
        settle();
        // One row infeasible, to see its reason in the table.
        OptimiseOutcome out = bentPaperOutcome();
        auto plan = std::make_shared<core::Plan>(*out.plan);
        plan->results.front() = infeasible(plan->results.front().strategy, kGridReason);
        out.plan = plan;
        emit w.optimiseJob()->finished(out);
        settle();
        w.map()->resetView();
        w.map()->renderNow();
        settle();
        expectFramed(*w.map());
        if (qEnvironmentVariableIsSet("PASSAGE_TEST_SAVE_IMAGES"))
            w.grab().toImage().save(QStringLiteral(PASSAGE_BINARY_DIR "/test_output/sea_route_window_%1x%2.png")
                                        .arg(size.width())
                                        .arg(size.height()));
    }
}
