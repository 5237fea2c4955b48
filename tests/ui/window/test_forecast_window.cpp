// Forecast files in the window: opened from the menu's code path, dropped
// on the window and named by a voyage file; the time bar moving the fields
// and the ships; the legend's field time and source; bad files refused.
//
// The forecast is written here through GDAL (SyntheticForecast) with a
// field whose Beaufort number is known by hand: 10 m wind from the west at
// 3 m/s until 21 h after 2026-06-01T00Z and 20 m/s from 24 h on. WMO bands:
// 3 m/s is BN 2 (1.6–3.3 m/s), 20 m/s is BN 8 (17.2–20.7 m/s).

#include "support/SyntheticForecast.h"
#include "environment/GriddedEnvironment.h"
#include "geo/Geodesy.h"
#include "map/MapLegend.h"
#include "map/MapRenderer.h"
#include "map/MapStyle.h"
#include "plan/ShipPosition.h"
#include "search/RouteGraph.h"
#include "window/MainWindow.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QSignalSpy>
#include <QUrl>
#include <QtTest/QTest>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

using namespace passage;
using namespace passage::ui;
using passage::test::SyntheticGrid;

namespace {

double windSpeed_mps(double t_h) { return t_h < 22.5 ? 3.0 : 20.0; }

/// u10.nc and v10.nc over 20N..40N, 170W..140W every 1°, every 3 h for 48 h.
std::string writeStormForecast(const std::string& test)
{
    const std::string dir = passage::test::scratchDirectory("ui_" + test);
    const SyntheticGrid grid{-170.0, 1.0, 31, 40.0, -1.0, 21};
    std::vector<double> hours;
    for (double h = 0.0; h <= 48.0 + 1e-9; h += 3.0)
        hours.push_back(h);
    passage::test::writeNetcdf(dir + "/u10.nc", grid, hours, "2026-06-01T00:00:00",
                               {"u10", "eastward_wind", "m s-1",
                                [&](double, double, int step) { return windSpeed_mps(hours[std::size_t(step)]); }});
    passage::test::writeNetcdf(dir + "/v10.nc", grid, hours, "2026-06-01T00:00:00",
                               {"v10", "northward_wind", "m s-1", [](double, double, int) { return 0.0; }});
    return dir;
}

/// u10.nc and v10.nc as writeStormForecast's, calm (3 m/s) and for 24 h only.
std::string writeDayForecast(const std::string& test)
{
    const std::string dir = passage::test::scratchDirectory("ui_" + test);
    const SyntheticGrid grid{-170.0, 1.0, 31, 40.0, -1.0, 21};
    const std::vector<double> hours = {0.0, 6.0, 12.0, 18.0, 24.0};
    passage::test::writeNetcdf(dir + "/u10.nc", grid, hours, "2026-06-01T00:00:00",
                               {"u10", "eastward_wind", "m s-1", [](double, double, int) { return 3.0; }});
    passage::test::writeNetcdf(dir + "/v10.nc", grid, hours, "2026-06-01T00:00:00",
                               {"v10", "northward_wind", "m s-1", [](double, double, int) { return 0.0; }});
    return dir;
}

/// 30N 160W to 30N 150W (about 520 nm), forecast files named relative to the voyage file.
std::string writeStormVoyage(const std::string& dir, double timeLimit_h = 36.0)
{
    const nlohmann::json v = {
        {"departure", {{"name", "west"}, {"lat", 30.0}, {"lon", -160.0}}},
        {"arrival", {{"name", "east"}, {"lat", 30.0}, {"lon", -150.0}}},
        {"time_limit_h", timeLimit_h},
        {"strategies", {"variable-rpm"}},
        {"rpm", {{"min", 65.0}, {"max", 90.0}, {"step", 1.0}}},
        {"grid", {{"stages", 10}, {"lateral_nodes", 2}, {"lateral_spacing_nm", 10.0}, {"max_lateral_step", 1}}},
        {"environment", {{"source", "files"}, {"files", {"u10.nc", "v10.nc"}}, {"bn_from", "wind"}}},
        {"departure_time", "2026-06-01T00:00:00Z"}};
    const std::string path = dir + "/storm.json";
    std::ofstream(path) << v.dump(2);
    return path;
}

int channelDistance(QRgb a, const QColor& b)
{
    return std::max({std::abs(qRed(a) - b.red()), std::abs(qGreen(a) - b.green()), std::abs(qBlue(a) - b.blue())});
}

/// True when a pixel within 3 px of the position shows the sea under `bn`.
bool seaUnderBeaufortNear(const QImage& image, const MapViewport& v, const core::LatLon& p, int bn)
{
    const QPointF s = v.toScreen(p);
    for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
            const QPoint q(int(s.x()) + dx, int(s.y()) + dy);
            if (image.valid(q) && channelDistance(image.pixel(q), MapStyle::seaUnderBeaufort(bn)) <= 3)
                return true;
        }
    return false;
}

bool sendDrop(MainWindow& w, const QStringList& paths)
{
    QMimeData mime;
    QList<QUrl> urls;
    for (const QString& p : paths)
        urls << QUrl::fromLocalFile(p);
    mime.setUrls(urls);
    const QPoint at(w.width() / 2, w.height() / 2);
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    if (!enter.isAccepted())
        return false;
    QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &drop);
    return drop.isAccepted();
}

} // namespace

TEST(ForecastWindow, OpenedFilesBecomeTheVoyagesEnvironment)
{
    const std::string dir = writeStormForecast("open");
    MainWindow w(MainWindowOptions::headless());
    w.show();
    const QStringList files = {QString::fromStdString(dir + "/u10.nc"), QString::fromStdString(dir + "/v10.nc")};
    ASSERT_TRUE(w.openForecastFiles(files)) << w.lastError().toStdString();

    VoyagePanel* panel = w.voyagePanel();
    EXPECT_EQ(panel->environmentSource()->currentData().toString(), QStringLiteral("files"));
    ASSERT_EQ(panel->forecastList()->count(), 2);
    EXPECT_EQ(panel->forecastList()->item(0)->text(), QStringLiteral("u10.nc"));
    const auto v = panel->voyage();
    ASSERT_TRUE(v.has_value());
    ASSERT_NE(v->environment.files(), nullptr);
    EXPECT_EQ(v->environment.files()->files.size(), 2u);

    // The map now samples the files: BN 2 at departure time in the file's box.
    const auto* env = dynamic_cast<const core::GriddedEnvironment*>(w.map()->scene().environment.get());
    ASSERT_NE(env, nullptr);
    EXPECT_DOUBLE_EQ(env->at({30.0, -155.0}, 0.0).beaufort, 2.0);
    // The paper case's corridor (Tokyo to San Francisco) lies outside the
    // files: the window says so at once instead of at Optimise.
    EXPECT_TRUE(panel->messageLabel()->text().contains(QStringLiteral("does not cover"))) << panel->messageLabel()->text().toStdString();

    // Forecasts give the weather direction (model.md §3): the panel follows,
    // and goes back to the presets' head seas for the paper field.
    EXPECT_EQ(v->speedLoss.weatherDirection, core::WeatherDirection::Data);
    panel->environmentSource()->setCurrentIndex(panel->environmentSource()->findData(QStringLiteral("paper")));
    EXPECT_EQ(panel->voyage()->speedLoss.weatherDirection, core::WeatherDirection::Head);
    panel->environmentSource()->setCurrentIndex(panel->environmentSource()->findData(QStringLiteral("files")));
    EXPECT_EQ(panel->voyage()->speedLoss.weatherDirection, core::WeatherDirection::Data);

    // Wind files have no current: the legend drops its current scale, which
    // the paper's gyre has.
    EXPECT_FALSE(MapLegend::hasCurrents(w.map()->scene()));

    // Opening the same file again does not list it twice.
    ASSERT_TRUE(w.openForecastFiles({files[0]}));
    EXPECT_EQ(panel->forecastList()->count(), 2);
}

TEST(ForecastWindow, TimeBarMovesTheFieldAndTheLegendSaysWhen)
{
    const std::string dir = writeStormForecast("time");
    MainWindow w(MainWindowOptions::headless());
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(w.openVoyageFile(QString::fromStdString(writeStormVoyage(dir)))) << w.lastError().toStdString();
    // Relative names were found beside the voyage file.
    ASSERT_EQ(w.voyagePanel()->forecastList()->count(), 2);
    EXPECT_EQ(w.voyagePanel()->forecastList()->item(1)->data(Qt::UserRole).toString(),
              QString::fromStdString(dir + "/v10.nc"));

    const core::LatLon probe{32.0, -152.5};   // in the files' box and the view, off the route and the legend
    QImage before = w.map()->renderNow();
    if (qEnvironmentVariableIsSet("PASSAGE_TEST_SAVE_IMAGES"))
        before.save(QStringLiteral("/tmp/forecast_before.png"));
    EXPECT_TRUE(seaUnderBeaufortNear(before, w.map()->scene().viewport, probe, 2));
    QStringList lines = MapLegend::weatherLines(w.map()->scene());
    ASSERT_GE(lines.size(), 2);
    EXPECT_EQ(lines[0], QStringLiteral("Weather at T+0.0 h · 2026-06-01 00:00 UTC"));
    EXPECT_EQ(lines[1], QStringLiteral("Source: u10.nc (u10)"));
    EXPECT_EQ(lines[2], QStringLiteral("Source: v10.nc (v10)"));
    ASSERT_EQ(lines.size(), 4) << "one line of times for files that agree";
    EXPECT_TRUE(lines.join(QLatin1Char('\n')).contains(QStringLiteral("valid 2026-06-01 00:00 to 2026-06-03 00:00 UTC")))
        << lines.join(QLatin1Char('\n')).toStdString();

    // 36 h later the wind is 20 m/s: BN 8 on the map, the legend and the bar say when.
    w.timeBar()->setTime_h(36.0);
    EXPECT_DOUBLE_EQ(w.map()->scene().environmentTime_s, 36.0 * 3600.0);
    QImage after = w.map()->renderNow();
    EXPECT_TRUE(seaUnderBeaufortNear(after, w.map()->scene().viewport, probe, 8));
    EXPECT_FALSE(seaUnderBeaufortNear(after, w.map()->scene().viewport, probe, 2));
    lines = MapLegend::weatherLines(w.map()->scene());
    EXPECT_EQ(lines[0], QStringLiteral("Weather at T+36.0 h · 2026-06-02 12:00 UTC"));
    EXPECT_EQ(w.timeBar()->label()->text(), QStringLiteral("T+36.0 h · 2026-06-02 12:00 UTC"));

    // Before the run the bar spans the time limit (36 h): it cannot go beyond.
    w.timeBar()->setTime_h(100.0);
    EXPECT_DOUBLE_EQ(w.timeBar()->time_h(), 36.0);

    // A later departure over the same files: the fields already read are
    // reused (the same field objects), seen from 12Z.
    const auto* before12 = dynamic_cast<const core::GriddedEnvironment*>(w.map()->scene().environment.get());
    ASSERT_NE(before12, nullptr);
    const core::GriddedField* windU = before12->field(core::ForecastRole::WindU);
    w.voyagePanel()->departureTimeEdit()->setDateTime(QDateTime(QDate(2026, 6, 1), QTime(12, 0), Qt::UTC));
    const auto* at12 = dynamic_cast<const core::GriddedEnvironment*>(w.map()->scene().environment.get());
    ASSERT_NE(at12, nullptr);
    EXPECT_NE(at12, before12);
    EXPECT_EQ(at12->field(core::ForecastRole::WindU), windU) << "the files were read again";
    EXPECT_DOUBLE_EQ(at12->at({30.0, -155.0}, 0.0).beaufort, 2.0);            // 12Z: breeze
    EXPECT_DOUBLE_EQ(at12->at({30.0, -155.0}, 12.0 * 3600.0).beaufort, 8.0);  // 24Z: gale
    w.timeBar()->setTime_h(0.0);
    EXPECT_EQ(MapLegend::weatherLines(w.map()->scene()).first(), QStringLiteral("Weather at T+0.0 h · 2026-06-01 12:00 UTC"));
}

TEST(ForecastWindow, ShipMarkerSitsWhereTheRouteHasTheShipAtThatTime)
{
    const std::string dir = writeStormForecast("ships");
    MainWindow w(MainWindowOptions::headless());
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(w.openVoyageFile(QString::fromStdString(writeStormVoyage(dir)))) << w.lastError().toStdString();
    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    ASSERT_TRUE(w.startOptimisation()) << w.lastError().toStdString();
    ASSERT_TRUE(done.wait(60000));
    ASSERT_TRUE(done.first().first().toBool()) << w.lastError().toStdString();

    const core::StrategyResult* route = w.plan()->find("variable-rpm");
    ASSERT_NE(route, nullptr);
    ASSERT_TRUE(route->feasible) << route->infeasibleReason;
    // The bar now reaches the later of the limit and the last ETA.
    EXPECT_GE(w.timeBar()->span_h(), route->eta_h - 1e-9);

    w.map()->setSelectedStrategy("variable-rpm");
    w.timeBar()->setTime_h(12.0);
    const auto ship = core::shipPositionAt(*route, 12.0);
    ASSERT_TRUE(ship && !ship->arrived);
    QImage image = w.map()->renderNow();
    if (qEnvironmentVariableIsSet("PASSAGE_TEST_SAVE_IMAGES"))
        image.save(QStringLiteral("/tmp/forecast_ships.png"));
    const MapViewport& vp = w.map()->scene().viewport;
    // At the ship: the marker's white centre on the (blue) route line, and
    // its ring 6 px to the side, out on the sea beyond the line's casing.
    const QPointF at = vp.toScreen(ship->position);
    const core::LatLon ahead = core::geodesicDirect(ship->position, ship->course_deg, 10000.0);
    QPointF d = vp.toScreen(ahead) - at;
    d /= std::hypot(d.x(), d.y());
    const QPoint centre = at.toPoint();
    const QPoint ring = (at + QPointF(-d.y(), d.x()) * MapRenderer::kShipMarkerRadius_px).toPoint();
    const QPoint heading = (at + d * (MapRenderer::kShipMarkerRadius_px + 8.0)).toPoint();
    EXPECT_LE(channelDistance(image.pixel(centre), QColor(Qt::white)), 30)
        << "no ship marker at " << ship->position.lat_deg << ", " << ship->position.lon_deg;
    EXPECT_LE(channelDistance(image.pixel(ring), MapStyle::selectedRoute()), 40);
    const QColor headingColour = MapRenderer::shipHeadingColour(MapStyle::selectedRoute());
    ASSERT_GT(channelDistance(headingColour.rgb(), MapStyle::selectedRoute()), 60) << "heading must differ from its line";
    EXPECT_LE(channelDistance(image.pixel(heading), headingColour), 40);

    // The results follow the time: the ship's leg is selected in the legs
    // table and the chart has its time line at 12 h.
    w.resultsPanel()->selectStrategy("variable-rpm");
    ResultsPanel* results = w.resultsPanel();
    ASSERT_EQ(results->legTable()->selectionModel()->selectedRows().size(), 1);
    EXPECT_EQ(results->legTable()->selectionModel()->selectedRows().front().row(), ship->leg);
    EXPECT_DOUBLE_EQ(results->chart()->timeLine_h(), 12.0);
    // Clicking a leg moves the time to its start (the bar's first quarter hour on it).
    const int pick = int(route->legs.size()) - 2;
    results->legTable()->scrollToItem(results->legTable()->item(pick, 0));
    QTest::mouseClick(results->legTable()->viewport(), Qt::LeftButton, Qt::NoModifier,
                      results->legTable()->visualItemRect(results->legTable()->item(pick, 0)).center());
    const double start = route->legs[std::size_t(pick)].start_h;
    EXPECT_GE(w.timeBar()->time_h(), start - 1e-9);
    EXPECT_LT(w.timeBar()->time_h(), start + 0.25 + 1e-9);
    EXPECT_EQ(core::shipPositionAt(*route, w.timeBar()->time_h())->leg, pick);
    EXPECT_EQ(results->legTable()->selectionModel()->selectedRows().front().row(), pick);
    w.timeBar()->setTime_h(12.0);

    // Without the layer the same pixels are the route line and the sea.
    MapLayers layers = w.map()->layers();
    layers.shipPositions = false;
    w.map()->setLayers(layers);
    image = w.map()->renderNow();
    EXPECT_GT(channelDistance(image.pixel(centre), QColor(Qt::white)), 80);
    EXPECT_GT(channelDistance(image.pixel(ring), MapStyle::selectedRoute()), 80);
    EXPECT_GT(channelDistance(image.pixel(heading), headingColour), 60);

    // After the ETA the ship waits at the arrival: a ring there.
    layers.shipPositions = true;
    w.map()->setLayers(layers);
    w.timeBar()->setTime_h(w.timeBar()->span_h());
    const auto arrived = core::shipPositionAt(*route, w.timeBar()->time_h());
    ASSERT_TRUE(arrived && arrived->arrived);
    image = w.map()->renderNow();
    EXPECT_LE(channelDistance(image.pixel(vp.toScreen(arrived->position).toPoint()), QColor(Qt::white)), 30);
}

TEST(ForecastWindow, DroppedFilesOpenByTheirKind)
{
    const std::string dir = writeStormForecast("drop");
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(sendDrop(w, {QString::fromStdString(dir + "/u10.nc"), QString::fromStdString(dir + "/v10.nc")}));
    EXPECT_EQ(w.voyagePanel()->forecastList()->count(), 2);
    EXPECT_NE(dynamic_cast<const core::GriddedEnvironment*>(w.map()->scene().environment.get()), nullptr);

    // A voyage file dropped opens as a voyage.
    ASSERT_TRUE(sendDrop(w, {QString::fromStdString(writeStormVoyage(dir))}));
    EXPECT_EQ(w.voyagePanel()->departureEditor()->port()->name, "west");

    // Something else is refused, naming the file and what was expected.
    const QString odd = QString::fromStdString(dir + "/notes.xyz");
    std::ofstream(odd.toStdString()) << "hello";
    EXPECT_FALSE(w.openDroppedFiles({odd}));
    EXPECT_TRUE(w.lastError().contains(odd)) << w.lastError().toStdString();
    EXPECT_TRUE(w.lastError().contains(QStringLiteral("expected a forecast"))) << w.lastError().toStdString();
}

TEST(ForecastWindow, UnreadableOrMissingFilesAreRefusedAndChangeNothing)
{
    const std::string dir = passage::test::scratchDirectory("ui_bad_forecast");
    const QString bad = QString::fromStdString(dir + "/broken.grib2");
    std::ofstream(bad.toStdString()) << "this is not a GRIB message\n";
    MainWindow w(MainWindowOptions::headless());
    w.show();
    const auto before = w.map()->scene().environment;

    EXPECT_FALSE(w.openForecastFiles({bad}));
    EXPECT_TRUE(w.lastError().contains(QStringLiteral("broken.grib2"))) << w.lastError().toStdString();
    EXPECT_EQ(w.voyagePanel()->forecastList()->count(), 0);
    EXPECT_EQ(w.voyagePanel()->environmentSource()->currentData().toString(), QStringLiteral("paper"));
    EXPECT_EQ(w.map()->scene().environment, before);

    const QString missing = QString::fromStdString(dir + "/nowhere.nc");
    EXPECT_FALSE(w.openForecastFiles({missing}));
    EXPECT_TRUE(w.lastError().contains(missing)) << w.lastError().toStdString();
    EXPECT_TRUE(w.lastError().contains(QStringLiteral("no such file")));
    EXPECT_EQ(w.voyagePanel()->forecastList()->count(), 0);

    // "Forecast files" chosen with none listed: the run is refused with why.
    w.voyagePanel()->environmentSource()->setCurrentIndex(
        w.voyagePanel()->environmentSource()->findData(QStringLiteral("files")));
    EXPECT_FALSE(w.startOptimisation());
    EXPECT_TRUE(w.lastError().contains(QStringLiteral("Forecast files: none listed"))) << w.lastError().toStdString();
}

TEST(ForecastWindow, PaperFieldLegendSaysItIsSteady)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    const QStringList lines = MapLegend::weatherLines(w.map()->scene());
    ASSERT_EQ(lines.size(), 2);
    EXPECT_EQ(lines[0], QStringLiteral("Weather: steady field · ships at T+0.0 h"));
    EXPECT_EQ(lines[1], QStringLiteral("Source: paper analytic field"));
    EXPECT_TRUE(MapLegend::hasCurrents(w.map()->scene()));
    EXPECT_TRUE(w.timeBar()->label()->text().endsWith(QStringLiteral("steady field")));
    EXPECT_DOUBLE_EQ(w.timeBar()->span_h(), 240.0);
}

TEST(ForecastWindow, LimitsAndDepartureTimeFromThePanel)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    VoyagePanel* panel = w.voyagePanel();
    NumberField* maxBn = panel->field(QStringLiteral("Max Beaufort"));
    NumberField* maxHs = panel->field(QStringLiteral("Max wave height"));
    ASSERT_NE(maxBn, nullptr);
    ASSERT_NE(maxHs, nullptr);
    // Empty: no limit (the paper case has none).
    auto v = panel->voyage();
    ASSERT_TRUE(v);
    EXPECT_FALSE(v->limits.maxBeaufort.has_value());
    EXPECT_FALSE(v->limits.maxWaveHeight_m.has_value());

    maxBn->setText(QStringLiteral("7"));
    maxHs->setText(QStringLiteral("4.5"));
    panel->departureTimeSet()->setChecked(true);
    panel->departureTimeEdit()->setDateTime(QDateTime(QDate(2026, 6, 1), QTime(6, 30), Qt::UTC));
    v = panel->voyage();
    ASSERT_TRUE(v);
    EXPECT_DOUBLE_EQ(*v->limits.maxBeaufort, 7.0);
    EXPECT_DOUBLE_EQ(*v->limits.maxWaveHeight_m, 4.5);
    EXPECT_EQ(v->departureTimeText(), "2026-06-01T06:30:00Z");
    // The paper field is steady; the time bar and legend count from that departure
    // (2026-06-01T06:30Z is 1 780 295 400 s after 1970, `date -u -d ... +%s`).
    EXPECT_EQ(MapLegend::departureUtc(w.map()->scene()), std::optional<std::int64_t>(1780295400));
    w.timeBar()->setTime_h(30.0);
    EXPECT_EQ(MapLegend::weatherLines(w.map()->scene()).first(),
              QStringLiteral("Weather: steady field · ships at T+30.0 h · 2026-06-02 12:30 UTC"));

    // Out of range: the run is refused naming the field and its range.
    maxBn->setText(QStringLiteral("13"));
    QStringList problems;
    EXPECT_FALSE(panel->voyage(&problems));
    ASSERT_FALSE(problems.isEmpty());
    EXPECT_TRUE(problems.first().contains(QStringLiteral("Max Beaufort"))) << problems.first().toStdString();
    EXPECT_TRUE(problems.first().contains(QStringLiteral("0 to 12 BN"))) << problems.first().toStdString();
}

TEST(ForecastWindow, LimitsShowTheLegsTheyCloseAtTheTimeShown)
{
    const std::string dir = writeStormForecast("closed");
    MainWindow w(MainWindowOptions::headless());
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(w.openVoyageFile(QString::fromStdString(writeStormVoyage(dir)))) << w.lastError().toStdString();
    NumberField* maxBn = w.voyagePanel()->field(QStringLiteral("Max Beaufort"));
    maxBn->setText(QStringLiteral("5"));
    emit maxBn->textEdited(maxBn->text());   // as typing does: the map takes the limit
    ASSERT_TRUE(w.map()->scene().limits.maxBeaufort.has_value());

    // BN 2 everywhere at departure: nothing closed.
    EXPECT_TRUE(MapRenderer::closedLegs(w.map()->scene()).empty());
    // BN 8 everywhere from 24 h: every leg of the grid is closed by BN > 5.
    w.timeBar()->setTime_h(36.0);
    const MapScene& scene = w.map()->scene();
    const core::RouteGraph graph(*scene.grid, w.voyagePanel()->voyage()->environment.samplesPerLeg);
    const auto closed = MapRenderer::closedLegs(scene);
    EXPECT_EQ(int(closed.size()), graph.edgeCount());
    for (const auto& leg : closed)
        EXPECT_EQ(leg.broken, 1) << "only the BN limit is set";

    // Drawn: the outermost leg north of the track at the middle stage.
    const int k = scene.grid->stages() / 2;
    const int i = scene.grid->maxLateral(k);
    const QPointF mid = scene.viewport.toScreen(core::geodesicInterpolate(scene.grid->node(k, i), scene.grid->node(k + 1, i), 0.5));
    const QRgb with = w.map()->renderNow().pixel(mid.toPoint());
    MapLayers layers = w.map()->layers();
    layers.closedLegs = false;
    w.map()->setLayers(layers);
    const QRgb without = w.map()->renderNow().pixel(mid.toPoint());
    EXPECT_LT(channelDistance(with, MapStyle::closedLeg()), channelDistance(without, MapStyle::closedLeg()) - 40);
}

namespace {

bool planNotesContain(const core::Plan& plan, const std::string& text)
{
    return std::any_of(plan.notes.begin(), plan.notes.end(),
                       [&](const std::string& note) { return note.find(text) != std::string::npos; });
}

} // namespace

TEST(ForecastWindow, OneStepForecastIsHeldForTheWholeVoyageAndPlans)
{
    // The README's `passage gfs….grib2`: one forecast step, valid at one
    // time, which no voyage fits in; the window holds it and says so.
    MainWindow w(MainWindowOptions::headless());
    w.show();
    const QString gfs = QStringLiteral(PASSAGE_TEST_DATA_DIR "/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2");
    ASSERT_TRUE(w.openForecastFiles({gfs})) << w.lastError().toStdString();
    VoyagePanel* panel = w.voyagePanel();
    EXPECT_TRUE(panel->holdForecast()->isChecked());
    const QString message = panel->messageLabel()->text();
    EXPECT_TRUE(message.contains(
        QStringLiteral("One-step forecast (valid 2011-01-15 12:00 UTC only): held for the whole voyage")))
        << message.toStdString();
    EXPECT_TRUE(message.contains(QStringLiteral("only; held"))) << "the coverage's note: " << message.toStdString();
    ASSERT_TRUE(panel->voyage().has_value());
    EXPECT_EQ(panel->voyage()->environment.files()->outsideForecast, core::OutsideForecast::Hold);

    // Unticked, the window says why the voyage cannot be sailed and how to.
    panel->holdForecast()->setChecked(false);
    EXPECT_TRUE(panel->messageLabel()->text().contains(QStringLiteral("does not cover")));
    EXPECT_TRUE(panel->messageLabel()->text().contains(QStringLiteral("“Hold the forecast outside its valid times”")))
        << panel->messageLabel()->text().toStdString();
    panel->holdForecast()->setChecked(true);

    for (const char* name : {"fixed-speed", "fixed-rpm", "great-circle-fixed-speed", "great-circle-fixed-rpm"})
        panel->findChild<QCheckBox*>(QString::fromUtf8(name))->setChecked(false);
    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    ASSERT_TRUE(w.startOptimisation()) << w.lastError().toStdString();
    ASSERT_TRUE(done.wait(120000));
    ASSERT_TRUE(done.first().first().toBool()) << w.lastError().toStdString();
    EXPECT_TRUE(planNotesContain(*w.plan(), "only; held"));
    EXPECT_TRUE(w.resultsPanel()->notesLabel()->text().contains(QStringLiteral("only; held")));
}

TEST(ForecastWindow, ForecastShorterThanTheLimitSaysWhyAndHoldMendsIt)
{
    // 24 h of forecast, a 48 h limit: refused, with the reason and the way out.
    const std::string dir = writeDayForecast("short");
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(w.openVoyageFile(QString::fromStdString(writeStormVoyage(dir, 48.0)))) << w.lastError().toStdString();
    VoyagePanel* panel = w.voyagePanel();
    EXPECT_FALSE(panel->holdForecast()->isChecked()) << "a forecast of several steps is not held for the user";
    const QString refused = panel->messageLabel()->text();
    EXPECT_TRUE(refused.contains(QStringLiteral("does not cover"))) << refused.toStdString();
    EXPECT_TRUE(refused.contains(QStringLiteral("“Hold the forecast outside its valid times”"))) << refused.toStdString();

    panel->holdForecast()->setChecked(true);   // as a click does: the panel reports an edit
    const QString held = panel->messageLabel()->text();
    EXPECT_FALSE(held.contains(QStringLiteral("does not cover"))) << held.toStdString();
    EXPECT_TRUE(held.contains(QStringLiteral("held at its nearest valid time"))) << held.toStdString();

    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    ASSERT_TRUE(w.startOptimisation()) << w.lastError().toStdString();
    ASSERT_TRUE(done.wait(60000));
    ASSERT_TRUE(done.first().first().toBool()) << w.lastError().toStdString();
    EXPECT_TRUE(planNotesContain(*w.plan(), "held at its nearest valid time"));

    // Saved with the voyage, and read back.
    const QString saved = QString::fromStdString(dir + "/held.json");
    ASSERT_TRUE(w.saveVoyageFile(saved)) << w.lastError().toStdString();
    std::ifstream in(saved.toStdString());
    EXPECT_EQ(nlohmann::json::parse(in)["environment"]["outside_forecast"], "hold");
    panel->holdForecast()->setChecked(false);
    ASSERT_TRUE(w.openVoyageFile(saved)) << w.lastError().toStdString();
    EXPECT_TRUE(panel->holdForecast()->isChecked());
}
