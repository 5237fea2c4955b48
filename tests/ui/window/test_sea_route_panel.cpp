// The voyage panel's Sea route box: via-points and closed canals and straits
// set through its widgets reach the panel's voyage, a voyage file's "via" and
// "sea_route.closed" show in it and are saved again, a strait closed from its
// checkbox sends the plan round it, and the baselines' checkboxes are named
// after the last plan's base route.

#include "support/SyntheticForecast.h"
#include "geo/Geodesy.h"
#include "window/MainWindow.h"

#include <QSignalSpy>
#include <QtTest/QTest>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

using namespace passage;
using namespace passage::ui;

namespace {

bool optimiseAndWait(MainWindow& w, int timeout_ms = 120000)
{
    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    QTest::mouseClick(w.voyagePanel()->optimiseButton(), Qt::LeftButton);
    if (!w.optimiseJob()->isRunning() && done.isEmpty())
        return false;
    if (done.isEmpty() && !done.wait(timeout_ms))
        return false;
    return done.first().first().toBool();
}

double lengthOf_nm(const std::vector<core::LatLon>& route)
{
    double m = 0.0;
    for (std::size_t i = 1; i < route.size(); ++i)
        m += core::geodesicInverse(route[i - 1], route[i]).distance_m;
    return m / core::kMetresPerNauticalMile;
}

/// Rotterdam to Le Havre in calm water, one strategy: a short voyage whose
/// open route is the Strait of Dover.
std::string writeChannelVoyage(const std::string& dir, const nlohmann::json& extra)
{
    nlohmann::json v = {{"departure", {{"port", "NLRTM"}}},
                        {"arrival", {{"port", "FRLEH"}}},
                        {"time_limit_h", 120.0},
                        {"strategies", {"great-circle-fixed-speed"}},
                        {"environment", {{"source", "calm"}}}};
    v.update(extra);
    const std::string path = dir + "/channel.json";
    std::ofstream(path) << v.dump(2);
    return path;
}

} // namespace

TEST(SeaRoutePanel, ViaAndClosuresFromTheWidgetsReachTheVoyage)
{
    MainWindow w(MainWindowOptions::headless());
    w.show();
    SeaRouteBox* box = w.voyagePanel()->seaRouteBox();
    EXPECT_FALSE(box->expanded()) << "starts collapsed";
    EXPECT_TRUE(w.voyagePanel()->voyage()->via.empty());

    // By UN/LOCODE typed in the box, then a named point by id.
    box->viaInput()->setEditText(QStringLiteral("zadur"));
    QTest::mouseClick(box->addButton(), Qt::LeftButton);
    box->viaInput()->setEditText(QStringLiteral("cape-horn"));
    QTest::mouseClick(box->addButton(), Qt::LeftButton);
    EXPECT_FALSE(box->addVia(QStringLiteral("no such place xyz")));
    ASSERT_EQ(box->viaList()->count(), 2);
    ASSERT_NE(box->closure("suez"), nullptr);
    box->closure("suez")->click();
    box->closure("dover")->click();

    const auto v = w.voyagePanel()->voyage();
    ASSERT_TRUE(v);
    ASSERT_EQ(v->via.size(), 2u);
    EXPECT_EQ(v->via[0].code, "ZADUR");
    EXPECT_EQ(v->via[1].code, "cape-horn");
    EXPECT_LT(v->via[1].position.lat_deg, -55.0);   // south of the Horn (55°59' S)
    EXPECT_EQ(v->seaRoute.closed, (std::vector<std::string>{"suez", "dover"}));

    box->viaList()->setCurrentRow(0);
    QTest::mouseClick(box->removeButton(), Qt::LeftButton);
    const auto after = w.voyagePanel()->voyage();
    ASSERT_EQ(after->via.size(), 1u);
    EXPECT_EQ(after->via[0].code, "cape-horn");
}

TEST(SeaRoutePanel, AVoyageFilesViaAndClosedShowAndAreSavedAgain)
{
    const std::string dir = passage::test::scratchDirectory("ui_sea_route_panel_file");
    const std::string path = writeChannelVoyage(
        dir, {{"via", {{{"point", "ushant"}}, {{"port", "GBSOU"}}}}, {"sea_route", {{"closed", {"kiel", "gibraltar"}}}}});
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(w.openVoyageFile(QString::fromStdString(path))) << w.lastError().toStdString();
    SeaRouteBox* box = w.voyagePanel()->seaRouteBox();
    EXPECT_TRUE(box->expanded());
    ASSERT_EQ(box->viaList()->count(), 2);
    EXPECT_TRUE(box->viaList()->item(0)->text().contains(QStringLiteral("ushant")));
    EXPECT_TRUE(box->viaList()->item(1)->text().contains(QStringLiteral("GBSOU")));
    EXPECT_TRUE(box->closure("kiel")->isChecked());
    EXPECT_TRUE(box->closure("gibraltar")->isChecked());
    EXPECT_FALSE(box->closure("suez")->isChecked());
    EXPECT_EQ(box->summary(), QStringLiteral("Via 2 · 2 closed"));

    const QString saved = QString::fromStdString(dir + "/saved.json");
    ASSERT_TRUE(w.saveVoyageFile(saved)) << w.lastError().toStdString();
    std::ifstream in(saved.toStdString());
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j.at("via").size(), 2u);
    EXPECT_EQ(j.at("via")[0].at("point"), "ushant");
    EXPECT_EQ(j.at("via")[1].at("port"), "GBSOU");
    EXPECT_EQ(j.at("sea_route").at("closed"), (nlohmann::json{"kiel", "gibraltar"}));
}

TEST(SeaRoutePanel, DoverClosedFromItsCheckboxSendsTheRouteRoundAndRenamesTheBaselines)
{
    const std::string dir = passage::test::scratchDirectory("ui_sea_route_panel_dover");
    MainWindow w(MainWindowOptions::headless());
    w.show();
    ASSERT_TRUE(w.openVoyageFile(QString::fromStdString(writeChannelVoyage(dir, nlohmann::json::object()))))
        << w.lastError().toStdString();
    QCheckBox* fixedSpeed = w.voyagePanel()->strategyCheck("great-circle-fixed-speed");
    ASSERT_NE(fixedSpeed, nullptr);
    EXPECT_EQ(fixedSpeed->text(), QStringLiteral("Great circle, fixed speed"));

    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    // Through the Strait of Dover: no shorter than the geodesic between the
    // two approach points, and not much longer (the Channel bends little).
    const core::Voyage& planned = w.plan()->voyage;
    const double geodesic_nm = core::geodesicInverse(planned.departure.position, planned.arrival.position).distance_m /
                               core::kMetresPerNauticalMile;
    const double open_nm = lengthOf_nm(w.plan()->baseRoute);
    EXPECT_GE(open_nm, geodesic_nm - 0.5);
    EXPECT_LT(open_nm, 1.3 * geodesic_nm);

    w.voyagePanel()->seaRouteBox()->closure("dover")->click();
    ASSERT_TRUE(optimiseAndWait(w)) << w.lastError().toStdString();
    EXPECT_EQ(w.plan()->voyage.seaRoute.closed, std::vector<std::string>{"dover"});
    EXPECT_FALSE(w.plan()->baseRouteIsGreatCircle);
    // Round the north of Scotland instead: more than three times as far.
    EXPECT_GT(lengthOf_nm(w.plan()->baseRoute), 3.0 * open_nm);
    EXPECT_EQ(fixedSpeed->text(), QStringLiteral("Base route, fixed speed"));
    EXPECT_EQ(w.voyagePanel()->strategyCheck("great-circle-fixed-rpm")->text(),
              QStringLiteral("Base route, fixed rpm"));
    EXPECT_EQ(w.voyagePanel()->strategyCheck("variable-rpm")->text(), QStringLiteral("Variable rpm"));

    // Back on the paper's voyage, whose base route is the great circle.
    ASSERT_TRUE(w.loadPreset(QStringLiteral("paper")));
    EXPECT_EQ(fixedSpeed->text(), QStringLiteral("Great circle, fixed speed"));
}
