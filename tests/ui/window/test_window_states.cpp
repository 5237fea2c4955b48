// Every state of the window is true (issue 13): a failed run leaves nothing
// of the run before on screen, the reason is read in the table in the
// panel's words, a forecast can be added after the list was emptied,
// relative fuel has a baseline and imports follow their voyage, typed dates
// and chart-style positions are taken, the map frames new ports, the Preset
// box says "custom", and numbers that cannot be right are flagged.

#include "support/SyntheticForecast.h"
#include "map/MapRenderer.h"
#include "map/MapStyle.h"
#include "panels/PanelWords.h"
#include "plan/RouteEvaluation.h"
#include "routefiles/RouteReader.h"
#include "routefiles/RouteWriter.h"
#include "window/MainWindow.h"
#include "WindowRuns.h"

#include <QLineEdit>
#include <QMenuBar>
#include <QSignalSpy>
#include <QtTest/QTest>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace passage;
using namespace passage::ui;

namespace {

/// Types `text` as a keyboard does, one key event per character, "°" and
/// "′" too (QTest::keyClicks takes ASCII only).
void typeInto(QLineEdit* field, const QString& text)
{
    ASSERT_NE(field, nullptr);
    field->selectAll();
    QTest::keyClick(field, Qt::Key_Backspace);
    for (const QChar c : text)
        QTest::sendKeyEvent(QTest::Click, field, Qt::Key_unknown, QString(c), Qt::NoModifier);
}

bool optimiseAndWait(MainWindow& w, int timeout_ms = 120000)
{
    return passage::ui::test::optimiseAndWait(w, timeout_ms);
}

bool importAndWait(MainWindow& w, const QString& path)
{
    QSignalSpy done(&w, &MainWindow::routeImported);
    if (!w.importRoute(path))
        return false;
    if (done.isEmpty() && !done.wait(60000))
        return false;
    return done.first().first().toBool();
}

/// 24 h of calm westerly (3 m/s) from 2026-06-01T00Z over 20N..40N, 170W..140W,
/// and a voyage across it (30N 160W to 30N 150W, about 520 nm) with a 48 h
/// limit: the forecast is 24 h short unless held.
QString writeShortForecastVoyage(const std::string& test)
{
    const std::string dir = passage::test::scratchDirectory("ui_states_" + test);
    passage::test::writeWesterly(dir, {-170.0, 1.0, 31, 40.0, -1.0, 21}, 24.0, [](double, double) { return 3.0; });
    const nlohmann::json v = {
        {"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
        {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
        {"time_limit_h", 48.0},
        {"strategies", {"variable-rpm", "fixed-rpm"}},
        {"rpm", {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}}},
        {"grid", {{"stages", 10}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}}},
        {"environment", {{"source", "files"}, {"files", {"u10.nc", "v10.nc"}}, {"bn_from", "wind"}, {"outside_forecast", "hold"}}},
        {"departure_time", "2026-06-01T00:00:00Z"}};
    const std::string path = dir + "/short.json";
    std::ofstream(path) << v.dump(2);
    return QString::fromStdString(path);
}

const QString kGfs = QStringLiteral(PASSAGE_TEST_DATA_DIR "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2");

} // namespace

TEST(WindowStates, AFailedRunLeavesNothingOfTheRunBeforeAndSaysWhy)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(w.openVoyageFile(writeShortForecastVoyage("failed"))) << w.lastError().toStdString();
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    ResultsPanel* results = w.resultsPanel();
    ASSERT_GT(results->legTable()->rowCount(), 0);
    ASSERT_GT(results->chart()->rpmPointCount(), 0);
    ASSERT_FALSE(MapRenderer::drawnRoutes(w.map()->scene()).empty());

    // Unheld, the 24 h forecast cannot cover a 48 h limit: the run fails.
    w.voyagePanel()->holdForecast()->setChecked(false);
    EXPECT_FALSE(optimiseAndWait(w));
    ASSERT_FALSE(w.optimiseJob()->lastOutcome().error.isEmpty());
    EXPECT_EQ(w.plan(), nullptr);
    EXPECT_EQ(results->comparisonTable()->rowCount(), 0);
    EXPECT_EQ(results->legTable()->rowCount(), 0) << "the legs of the run before";
    EXPECT_EQ(results->chart()->rpmPointCount(), 0) << "the rpm chart of the run before";
    EXPECT_FALSE(results->etaChart()->showsCurves()) << "the ETA chart of the run before";
    EXPECT_TRUE(MapRenderer::drawnRoutes(w.map()->scene()).empty()) << "the routes of the run before";
    EXPECT_FALSE(w.resultsStale()) << "nothing left to be stale";
    // The reason is on the panel, in its words, naming the checkbox to tick.
    QLabel* banner = results->failureBanner();
    EXPECT_TRUE(banner->isVisibleTo(results));
    EXPECT_TRUE(banner->text().contains(QStringLiteral("do not cover the voyage's time"))) << banner->text().toStdString();
    EXPECT_TRUE(banner->text().contains(QStringLiteral("“Hold the forecast outside its valid times” in the Weather and limits box")))
        << banner->text().toStdString();
    EXPECT_FALSE(banner->text().contains(QStringLiteral("outside_forecast"))) << banner->text().toStdString();

    // A run that succeeds again takes the banner away.
    w.voyagePanel()->holdForecast()->setChecked(true);
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    EXPECT_FALSE(banner->isVisibleTo(results));
}

TEST(WindowStates, EveryRowInfeasibleClearsTheLegsAndChartAndSaysWhyInTheRow)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    ResultsPanel* results = w.resultsPanel();
    ASSERT_GT(results->legTable()->rowCount(), 0);

    // 100 h for the paper case's 4 500 nm needs 45 kn: every strategy is
    // infeasible, and no route of the run before may stay.
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("100"));
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    QTableWidget* table = results->comparisonTable();
    ASSERT_EQ(table->rowCount(), 5);
    EXPECT_EQ(results->selectedStrategy(), "");
    EXPECT_EQ(results->legTable()->rowCount(), 0);
    EXPECT_EQ(results->chart()->rpmPointCount(), 0);
    EXPECT_TRUE(MapRenderer::drawnRoutes(w.map()->scene()).empty());
    for (int row = 0; row < table->rowCount(); ++row) {
        const core::StrategyResult& r = w.plan()->results[std::size_t(row)];
        ASSERT_FALSE(r.feasible);
        const QString shown = table->item(row, ResultsPanel::Fuel)->text();
        EXPECT_TRUE(shown.startsWith(QStringLiteral("infeasible: "))) << shown.toStdString();
        EXPECT_EQ(shown, QStringLiteral("infeasible: ") + inPanelWords(r.infeasibleReason, w.plan()->baseRouteIsGreatCircle));
        // No voyage-file key: the field's label and its box instead.
        for (const PanelField& f : panelFields())
            if (QString::fromUtf8(f.key.data(), qsizetype(f.key.size())).contains(QLatin1Char('_')))
                EXPECT_FALSE(shown.contains(QString::fromUtf8(f.key.data(), qsizetype(f.key.size()))))
                    << shown.toStdString();
        // "time limit 100.0 h cannot be met" names the field to change.
        EXPECT_TRUE(shown.contains(QStringLiteral("Time limit 100.0 h in the Voyage box"))) << shown.toStdString();
        EXPECT_EQ(table->columnSpan(row, ResultsPanel::Fuel), ResultsPanel::ColumnCount - ResultsPanel::Fuel)
            << "read across the row, not only in a tooltip";
    }
}

TEST(WindowStates, NewPortsDropTheResultsAndImportsAndFrameTheNewVoyage)
{
    const std::string dir = passage::test::scratchDirectory("ui_states_ports");
    MainWindow w(MainWindowOptions::headless());
    w.resize(1366, 768);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    const QString route = QString::fromStdString(dir + "/fixed.geojson");
    w.resultsPanel()->selectStrategy("fixed-rpm");
    ASSERT_TRUE(w.exportRoute(route)) << w.lastError().toStdString();
    ASSERT_TRUE(importAndWait(w, route)) << w.lastError().toStdString();
    ASSERT_EQ(w.importedResults().size(), 1u);

    // Shanghai → Los Angeles instead of Tokyo → San Francisco.
    PositionEditor* dep = w.voyagePanel()->departureEditor();
    PositionEditor* arr = w.voyagePanel()->arrivalEditor();
    typeInto(dep->latitudeField(), QStringLiteral("30°50′ N"));
    typeInto(dep->longitudeField(), QStringLiteral("122°40′ E"));
    typeInto(arr->latitudeField(), QStringLiteral("33.5 N"));
    typeInto(arr->longitudeField(), QStringLiteral("118.5 W"));
    EXPECT_EQ(w.plan(), nullptr) << "the plan of the old ports no longer applies";
    EXPECT_TRUE(w.importedResults().empty()) << "nor the route imported for them";
    EXPECT_EQ(w.resultsPanel()->comparisonTable()->rowCount(), 0);
    EXPECT_EQ(w.resultsPanel()->legTable()->rowCount(), 0);
    EXPECT_TRUE(MapRenderer::drawnRoutes(w.map()->scene()).empty());
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("cleared"))) << w.statusText().toStdString();

    // The map frames the new voyage: both ports well inside the map, and
    // far enough apart to be the voyage, not a corner of the world.
    const MapViewport& vp = w.map()->scene().viewport;
    const QPointF from = vp.toScreen({30.0 + 50.0 / 60.0, 122.0 + 40.0 / 60.0});
    const QPointF to = vp.toScreen({33.5, -118.5});
    const QRectF inside = QRectF(QPointF(0, 0), QSizeF(w.map()->size())).adjusted(10, 10, -10, -10);
    EXPECT_TRUE(inside.contains(from)) << from.x() << "," << from.y();
    EXPECT_TRUE(inside.contains(to)) << to.x() << "," << to.y();
    EXPECT_GT(std::abs(to.x() - from.x()), 0.5 * w.map()->width());
}

TEST(WindowStates, AForecastIsAddedAgainAfterRemoveEmptiedTheList)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(w.openForecastFiles({kGfs})) << w.lastError().toStdString();
    VoyagePanel* panel = w.voyagePanel();
    ASSERT_EQ(panel->forecastList()->count(), 1);
    panel->forecastList()->item(0)->setSelected(true);
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("removeForecast")), Qt::LeftButton);
    ASSERT_EQ(panel->forecastList()->count(), 0);
    EXPECT_FALSE(panel->voyage().has_value()) << "files chosen but none listed";

    ASSERT_TRUE(w.openForecastFiles({kGfs})) << w.lastError().toStdString();
    EXPECT_EQ(panel->forecastList()->count(), 1);
    ASSERT_TRUE(panel->voyage().has_value());
    EXPECT_EQ(panel->voyage()->environment.files()->files.size(), 1u);

    // A file that cannot be read with the list empty puts the list back as it was.
    panel->forecastList()->item(0)->setSelected(true);
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("removeForecast")), Qt::LeftButton);
    const QString notForecast = QStringLiteral(PASSAGE_TEST_DATA_DIR "/forecast/SOURCE.md");
    EXPECT_FALSE(w.openForecastFiles({notForecast}));
    EXPECT_EQ(panel->forecastList()->count(), 0);
    EXPECT_EQ(panel->environmentSource()->currentData().toString(), QStringLiteral("files"));
}

TEST(WindowStates, ImportsAreEvaluatedAgainForTheRunsVoyage)
{
    const std::string dir = passage::test::scratchDirectory("ui_states_reimport");
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    w.resultsPanel()->selectStrategy("fixed-rpm");
    const QString route = QString::fromStdString(dir + "/fixed.geojson");
    ASSERT_TRUE(w.exportRoute(route)) << w.lastError().toStdString();
    ASSERT_TRUE(importAndWait(w, route)) << w.lastError().toStdString();

    // A longer limit is another voyage: the run's import is evaluated
    // again with it, and then compared with the new run's baseline.
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("260"));
    const auto v = w.voyagePanel()->voyage();
    ASSERT_TRUE(v.has_value());
    QSignalSpy imported(&w, &MainWindow::routeImported);
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    if (imported.isEmpty()) {
        ASSERT_TRUE(imported.wait(60000));
    }
    ASSERT_EQ(w.importedResults().size(), 1u);
    const core::Route read = core::readRoute(route.toStdString());
    std::vector<core::LatLon> track;
    for (const auto& wp : read.waypoints)
        track.push_back(wp.position);
    const double expected_t =
        core::evaluateRoute(*v, track, core::Strategy::VariableRpm, core::makeEnvironment(*v)).fuel_t;
    EXPECT_NEAR(w.importedResults().front()->fuel_t, expected_t, 1e-6 * expected_t);
    const core::StrategyResult* shown = w.shownPlan()->find(w.importedResults().front()->name());
    ASSERT_NE(shown, nullptr);
    EXPECT_NEAR(shown->relativeFuel_pct, 100.0 * expected_t / w.plan()->referenceFuel_t, 1e-9);
}

// The symptom: variable rpm (1002.9 t) exported to RTZ from the
// window and imported again showed 1100.2 t. The window reduces bridge
// formats only as far as the evaluation (which an import runs, variable rpm
// within the limit) keeps to the plan's fuel.
TEST(WindowStates, AnExportedBridgeRouteImportedAgainBurnsWhatThePlanSaid)
{
    const std::string dir = passage::test::scratchDirectory("ui_states_bridge");
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    w.resultsPanel()->selectStrategy("variable-rpm");
    const core::StrategyResult* planned = w.plan()->find("variable-rpm");
    ASSERT_NE(planned, nullptr);
    for (const char* name : {"/variable.rtz", "/variable.gpx"}) {
        SCOPED_TRACE(name);
        const QString route = QString::fromStdString(dir + name);
        ASSERT_TRUE(w.exportRoute(route)) << w.lastError().toStdString();
        const size_t before = w.importedResults().size();
        ASSERT_TRUE(importAndWait(w, route)) << w.lastError().toStdString();
        ASSERT_EQ(w.importedResults().size(), before + 1);
        const core::StrategyResult& back = *w.importedResults().back();
        ASSERT_TRUE(back.feasible) << back.infeasibleReason;
        EXPECT_NEAR(back.fuel_t, planned->fuel_t, 0.001 * planned->fuel_t);
        EXPECT_LE(back.eta_h, w.plan()->voyage.timeLimit_h + 1e-9);
        EXPECT_LT(core::readRoute(route.toStdString()).waypoints.size(), planned->legs.size() + 1)
            << "reduced for the bridge, not every grid leg";
    }
}

TEST(WindowStates, TypedDatesAndTheForecastStartInTheDepartureField)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    VoyagePanel* panel = w.voyagePanel();
    ASSERT_TRUE(w.openForecastFiles({kGfs})) << w.lastError().toStdString();
    // Unticked: the field shows the departure the run will take, the
    // forecast's only valid time (2011-01-15 12:00 UTC).
    ASSERT_FALSE(panel->departureTimeSet()->isChecked());
    EXPECT_EQ(panel->departureTimeEdit()->dateTime().toUTC(), QDateTime(QDate(2011, 1, 15), QTime(12, 0), Qt::UTC));

    panel->departureTimeSet()->setChecked(true);
    QDateTimeEdit* edit = panel->departureTimeEdit();
    edit->setFocus();
    edit->setSelectedSection(QDateTimeEdit::YearSection);
    QTest::keyClicks(edit, QStringLiteral("2012"));
    QTest::keyClick(edit, Qt::Key_Enter);
    ASSERT_TRUE(panel->voyage().has_value());
    ASSERT_TRUE(panel->voyage()->departureTime.has_value());
    EXPECT_EQ(panel->voyage()->departureTimeText(), "2012-01-15T12:00:00Z");

    // The whole text typed over, as a user selecting all does.
    edit->findChild<QLineEdit*>()->selectAll();
    QTest::keyClicks(edit, QStringLiteral("2011-01-16 06:30"));
    QTest::keyClick(edit, Qt::Key_Enter);
    EXPECT_EQ(panel->voyage()->departureTimeText(), "2011-01-16T06:30:00Z");
}

TEST(WindowStates, PositionsAreShownAndTakenAsOnAChart)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    PositionEditor* arr = w.voyagePanel()->arrivalEditor();
    NumberField* lon = arr->longitudeField();
    NumberField* lat = arr->latitudeField();
    EXPECT_TRUE(lon->text().endsWith(QStringLiteral("° W"))) << "San Francisco: " << lon->text().toStdString();
    for (const QString& typed : {QStringLiteral("146°10.2′ W"), QStringLiteral("146.17 W"), QStringLiteral("-146.17"),
                                 QStringLiteral("146 10 12 W")}) {
        typeInto(lon, typed);
        EXPECT_FALSE(lon->hasError()) << typed.toStdString() << ": " << lon->toolTip().toStdString();
        ASSERT_TRUE(arr->port().has_value()) << typed.toStdString();
        EXPECT_NEAR(arr->port()->position.lon_deg, -146.17, 1e-9) << typed.toStdString();
    }
    typeInto(lat, QStringLiteral("37°48′ S"));
    EXPECT_DOUBLE_EQ(arr->port()->position.lat_deg, -37.8);
    // Shown back with the hemisphere, and read back to the same place.
    arr->setPicked({-37.8, -146.17});
    EXPECT_EQ(lon->text(), QStringLiteral("146.17° W"));
    EXPECT_EQ(lat->text(), QStringLiteral("37.80° S"));
    EXPECT_NEAR(arr->port()->position.lon_deg, -146.17, 1e-12);
    typeInto(lat, QStringLiteral("37.8 E"));
    EXPECT_TRUE(lat->hasError());
    EXPECT_TRUE(lat->toolTip().contains(QStringLiteral("not a hemisphere of a latitude"))) << lat->toolTip().toStdString();
}

TEST(WindowStates, PresetSaysCustomOnceTheVoyageDiffersAndHelpIsLast)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    QComboBox* preset = w.voyagePanel()->presetBox();
    EXPECT_EQ(preset->currentText(), QStringLiteral("paper"));
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("250"));
    EXPECT_EQ(preset->currentText(), VoyagePanel::kCustomPreset);
    typeInto(w.voyagePanel()->field(QStringLiteral("Time limit")), QStringLiteral("240"));
    EXPECT_EQ(preset->currentText(), QStringLiteral("paper")) << "the paper case again";
    ASSERT_TRUE(w.loadPreset(QStringLiteral("paper-smooth")));
    EXPECT_EQ(preset->currentText(), QStringLiteral("paper-smooth"));
    EXPECT_EQ(preset->findText(VoyagePanel::kCustomPreset), -1);

    EXPECT_EQ(w.menuBar()->actions().last()->text(), QStringLiteral("&Help"));
}

TEST(WindowStates, LandIsToldApartFromTheCalmSeaColours)
{
    // A channel of the land differs by at least 40 of 255 from the sea
    // under BN 0 to 5 (the pale tints; the old beige was 10 from BN 0),
    // and land is darker than all of them.
    const QColor land = MapStyle::land();
    for (int bn = 0; bn <= 5; ++bn) {
        const QColor sea = MapStyle::seaUnderBeaufort(bn);
        const int distance = std::max({std::abs(land.red() - sea.red()), std::abs(land.green() - sea.green()),
                                       std::abs(land.blue() - sea.blue())});
        EXPECT_GE(distance, 40) << "BN " << bn;
        EXPECT_LT(land.lightness(), sea.lightness()) << "BN " << bn;
    }
}

TEST(WindowStates, AForecastOfAnotherYearThanTheDepartureIsFlagged)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    VoyagePanel* panel = w.voyagePanel();
    ASSERT_TRUE(w.openForecastFiles({kGfs})) << w.lastError().toStdString();   // valid 2011-01-15 12:00, held
    QDateTimeEdit* edit = panel->departureTimeEdit();
    EXPECT_TRUE(edit->property("warning").toString().isEmpty()) << "departing at the forecast's start";
    panel->departureTimeSet()->setChecked(true);
    edit->setDateTime(QDateTime(QDate(2026, 1, 15), QTime(12, 0), Qt::UTC));
    const QString warning = edit->property("warning").toString();
    EXPECT_TRUE(warning.contains(QStringLiteral("another year"))) << warning.toStdString();
    EXPECT_TRUE(panel->messageLabel()->text().contains(QStringLiteral("weather of 2011 would be sailed in 2026")))
        << panel->messageLabel()->text().toStdString();
    edit->setDateTime(QDateTime(QDate(2011, 1, 15), QTime(18, 0), Qt::UTC));
    EXPECT_TRUE(edit->property("warning").toString().isEmpty());
}

TEST(WindowStates, RelativeFuelHasABaselineWhenTheGreatCircleCannotBeSailed)
{
    // On the README's GFS wind (held), both great-circle baselines of the
    // paper case are infeasible: relative fuel is against the least-fuel
    // row, Variable rpm, instead of "—" in every row.
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(w.openForecastFiles({kGfs})) << w.lastError().toStdString();
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    const core::StrategyResult* gc = w.plan()->find("great-circle-fixed-rpm");
    ASSERT_NE(gc, nullptr);
    ASSERT_FALSE(gc->feasible) << "the case this test is for";
    ASSERT_FALSE(std::isfinite(w.plan()->referenceFuel_t));
    EXPECT_EQ(w.planningState().relativeFuelBaseline(), "variable-rpm");
    const core::StrategyResult* variable = w.plan()->find("variable-rpm");
    QTableWidget* table = w.resultsPanel()->comparisonTable();
    for (int row = 0; row < table->rowCount(); ++row) {
        const core::StrategyResult& r = w.plan()->results[std::size_t(row)];
        if (!r.feasible)
            continue;
        EXPECT_EQ(table->item(row, ResultsPanel::RelativeFuel)->text(),
                  QString::number(100.0 * r.fuel_t / variable->fuel_t, 'f', 2))
            << r.name();
    }
    EXPECT_EQ(table->horizontalHeaderItem(ResultsPanel::RelativeFuel)->toolTip(),
              QStringLiteral("Fuel as a percentage of Variable rpm"));
    EXPECT_TRUE(w.resultsPanel()->notesLabel()->text().contains(QStringLiteral("relative fuel is against Variable rpm")))
        << w.resultsPanel()->notesLabel()->text().toStdString();
}
