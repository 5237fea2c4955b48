// The fuel against arrival-time chart, fed hand-made curves: its series are
// the curves' numbers, the voyage's limit is marked where it is, a plan
// without curves says how to ask for one, and in the window at 1366×768 the
// chart is drawn where its series say.

#include "map/MapStyle.h"
#include "panels/EtaChart.h"
#include "panels/ResultsPanel.h"
#include "window/MainWindow.h"

#include <QApplication>
#include <QDir>
#include <QSignalSpy>
#include <QToolTip>
#include <QtCharts/QChart>
#include <QtTest/QTest>
#include <gtest/gtest.h>

#include <cmath>

using namespace passage;
using namespace passage::ui;

namespace {

core::StrategyResult resultWith(core::Strategy strategy, double fuel_t, double eta_h,
                                std::vector<core::EtaPoint> curve)
{
    core::StrategyResult r;
    r.strategy = strategy;
    r.feasible = true;
    r.fuel_t = fuel_t;
    r.eta_h = eta_h;
    r.etaCurve = std::move(curve);
    return r;
}

/// Two strategies with curves and one without, planned for 240 h.
std::vector<core::StrategyResult> twoCurves()
{
    return {
        resultWith(core::Strategy::VariableRpm, 1002.9, 239.6,
                   {{200.0, 1090.0, 199.8}, {220.0, 1040.0, 219.5}, {240.0, 1002.9, 239.6},
                    {260.0, 975.0, 259.9}, {280.0, 961.0, 279.0}}),
        resultWith(core::Strategy::FixedSpeed, 1165.3, 240.0, {}),
        resultWith(core::Strategy::FixedRpm, 1010.9, 238.2,
                   {{220.0, 1055.0, 219.9}, {240.0, 1010.9, 238.2}, {260.0, 984.0, 258.1}}),
    };
}

void settle()
{
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents();
}

QString pngPath(const char* name)
{
    const QString dir = QStringLiteral(PASSAGE_BINARY_DIR "/tests/ui/panels");
    QDir().mkpath(dir);
    return dir + QStringLiteral("/%1.png").arg(QString::fromLatin1(name));
}

} // namespace

TEST(EtaChart, DrawsOneLinePerCurveWithItsNumbers)
{
    EtaChart chart;
    chart.setResults(twoCurves(), 240.0);
    ASSERT_TRUE(chart.showsCurves());
    ASSERT_EQ(chart.curves().size(), 2) << "fixed-speed has no curve and is left out";
    EXPECT_EQ(chart.strategies(), (std::vector<std::string>{"variable-rpm", "fixed-rpm"}));

    const QLineSeries* variable = chart.curves()[0];
    EXPECT_EQ(variable->name(), MapStyle::strategyLabel("variable-rpm"));
    EXPECT_EQ(variable->pen().color(), MapStyle::strategyColour("variable-rpm"));
    ASSERT_EQ(variable->count(), 5);
    EXPECT_EQ(variable->at(0), QPointF(200.0, 1090.0));
    EXPECT_EQ(variable->at(3), QPointF(260.0, 975.0));
    EXPECT_EQ(variable->at(4), QPointF(280.0, 961.0));
    const QLineSeries* fixedRpm = chart.curves()[1];
    EXPECT_EQ(fixedRpm->name(), MapStyle::strategyLabel("fixed-rpm"));
    EXPECT_EQ(fixedRpm->pen().color(), MapStyle::strategyColour("fixed-rpm"));
    ASSERT_EQ(fixedRpm->count(), 3);
    EXPECT_EQ(fixedRpm->at(0), QPointF(220.0, 1055.0));
    EXPECT_EQ(fixedRpm->at(2), QPointF(260.0, 984.0));

    // Axes: time 200…280 h in 10 h ticks (80 h in at most 8 parts); fuel
    // 961…1090 t padded by 5 % of 129 t (6.45 t) is 954.55…1096.45, 141.9 t
    // in at most 5 parts is 50 t ticks: 950…1100.
    EXPECT_EQ(chart.timeAxis()->titleText(), QStringLiteral("time limit (h)"));
    EXPECT_EQ(chart.fuelAxis()->titleText(), QStringLiteral("fuel (t)"));
    EXPECT_DOUBLE_EQ(chart.timeAxis()->min(), 200.0);
    EXPECT_DOUBLE_EQ(chart.timeAxis()->max(), 280.0);
    EXPECT_DOUBLE_EQ(chart.timeAxis()->tickInterval(), 10.0);
    EXPECT_DOUBLE_EQ(chart.fuelAxis()->min(), 950.0);
    EXPECT_DOUBLE_EQ(chart.fuelAxis()->max(), 1100.0);
    EXPECT_DOUBLE_EQ(chart.fuelAxis()->tickInterval(), 50.0);

    // The legend names the two strategies drawn, in their colours, and no other.
    const QString legend = chart.legendLabel()->text();
    EXPECT_TRUE(legend.contains(QStringLiteral("Variable&nbsp;rpm"))) << legend.toStdString();
    EXPECT_TRUE(legend.contains(QStringLiteral("Fixed&nbsp;rpm"))) << legend.toStdString();
    EXPECT_FALSE(legend.contains(QStringLiteral("Fixed&nbsp;speed"))) << legend.toStdString();
    EXPECT_TRUE(legend.contains(MapStyle::strategyColour("variable-rpm").name()));
    EXPECT_TRUE(legend.contains(MapStyle::strategyColour("fixed-rpm").name()));
}

TEST(EtaChart, MarksTheVoyagesLimitAndEachAnswerAtIt)
{
    EtaChart chart;
    chart.setResults(twoCurves(), 240.0);
    EXPECT_DOUBLE_EQ(chart.limitLine_h(), 240.0);
    ASSERT_EQ(chart.limitLine()->count(), 2);
    EXPECT_DOUBLE_EQ(chart.limitLine()->at(0).y(), 950.0) << "from the bottom of the fuel axis";
    EXPECT_DOUBLE_EQ(chart.limitLine()->at(1).y(), 1100.0) << "to its top";
    EXPECT_EQ(chart.limitLabelText(), QStringLiteral("limit 240 h"));
    ASSERT_EQ(chart.limitPoints().size(), 2);
    ASSERT_EQ(chart.limitPoints()[0]->count(), 1);
    EXPECT_EQ(chart.limitPoints()[0]->at(0), QPointF(240.0, 1002.9));
    EXPECT_EQ(chart.limitPoints()[0]->color(), MapStyle::strategyColour("variable-rpm"));
    ASSERT_EQ(chart.limitPoints()[1]->count(), 1);
    EXPECT_EQ(chart.limitPoints()[1]->at(0), QPointF(240.0, 1010.9));

    // A limit between samples and outside a curve's range: the time axis
    // reaches it (195 h: 195…280 in 85 h / 8 → 20 h ticks, 180…280).
    chart.setResults(twoCurves(), 195.5);
    EXPECT_DOUBLE_EQ(chart.limitLine_h(), 195.5);
    EXPECT_EQ(chart.limitLabelText(), QStringLiteral("limit 195.5 h"));
    EXPECT_DOUBLE_EQ(chart.timeAxis()->min(), 180.0);
    EXPECT_DOUBLE_EQ(chart.timeAxis()->max(), 280.0);
}

TEST(EtaChart, TheSelectedStrategysCurveIsThicker)
{
    EtaChart chart;
    chart.setSelectedStrategy("fixed-rpm");
    chart.setResults(twoCurves(), 240.0);
    ASSERT_EQ(chart.curves().size(), 2);
    EXPECT_GT(chart.curves()[1]->pen().widthF(), chart.curves()[0]->pen().widthF()) << "kept from before the results";
    chart.setSelectedStrategy("variable-rpm");
    EXPECT_GT(chart.curves()[0]->pen().widthF(), chart.curves()[1]->pen().widthF());
    EXPECT_EQ(chart.curves()[0]->pen().style(), Qt::SolidLine);
}

TEST(EtaChart, HoveringNamesTheNearestSampleOrTheAnswer)
{
    EtaChart chart;
    chart.resize(500, 300);
    chart.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&chart));
    chart.setResults(twoCurves(), 240.0);
    // 258 h lies between the samples at 240 and 260 h, nearer 260.
    emit chart.curves()[0]->hovered(QPointF(258.0, 980.0), true);
    EXPECT_EQ(QToolTip::text(), QStringLiteral("Variable rpm within 260 h: 975.0 t, arrives at 259.9 h"));
    emit chart.limitPoints()[1]->hovered(QPointF(240.0, 1010.9), true);
    EXPECT_EQ(QToolTip::text(), QStringLiteral("Fixed rpm at the voyage's limit 240 h: 1010.9 t, arrives at 238.2 h"));
    emit chart.limitPoints()[1]->hovered(QPointF(240.0, 1010.9), false);
    // Qt hides a tooltip after a short delay.
    EXPECT_TRUE(QTest::qWaitFor([] { return !QToolTip::isVisible(); }, 2000)) << "leaving the point hides it";
}

TEST(EtaChart, AnInfeasibleAnswerHasNoPointButKeepsItsCurve)
{
    std::vector<core::StrategyResult> results = twoCurves();
    results[2].feasible = false;
    results[2].fuel_t = core::kNaN;
    EtaChart chart;
    chart.setResults(results, 240.0);
    ASSERT_EQ(chart.curves().size(), 2);
    EXPECT_EQ(chart.curves()[1]->count(), 3);
    EXPECT_EQ(chart.limitPoints()[0]->count(), 1);
    EXPECT_EQ(chart.limitPoints()[1]->count(), 0);
}

TEST(EtaChart, SamplesThatAreNotNumbersAreLeftOut)
{
    std::vector<core::StrategyResult> results = twoCurves();
    results[0].etaCurve[1].fuel_t = core::kNaN;
    for (core::EtaPoint& p : results[2].etaCurve)
        p.timeLimit_h = core::kNaN;
    EtaChart chart;
    chart.setResults(results, 240.0);
    ASSERT_EQ(chart.curves().size(), 1) << "fixed-rpm has no sample left";
    EXPECT_EQ(chart.strategies(), std::vector<std::string>{"variable-rpm"});
    ASSERT_EQ(chart.curves()[0]->count(), 4);
    EXPECT_EQ(chart.curves()[0]->at(1), QPointF(240.0, 1002.9));
    EXPECT_EQ(chart.limitPoints().size(), 1);
}

TEST(EtaChart, WithoutCurvesSaysHowToAskForOne)
{
    EtaChart chart;
    EXPECT_FALSE(chart.showsCurves()) << "a new chart has nothing to draw";
    std::vector<core::StrategyResult> results = twoCurves();
    for (core::StrategyResult& r : results)
        r.etaCurve.clear();
    chart.setResults(results, 240.0);
    EXPECT_FALSE(chart.showsCurves());
    EXPECT_EQ(chart.currentWidget(), chart.noCurveLabel());
    EXPECT_EQ(chart.noCurveLabel()->text(), EtaChart::noCurveText());
    EXPECT_TRUE(EtaChart::noCurveText().contains(QStringLiteral("\"eta_curve\"")));
    EXPECT_TRUE(EtaChart::noCurveText().contains(QStringLiteral("--eta-curve 200:280:1")));
    EXPECT_TRUE(chart.curves().isEmpty());
    EXPECT_TRUE(std::isnan(chart.limitLine_h()));

    // Curves, then none again: the old lines go.
    chart.setResults(twoCurves(), 240.0);
    EXPECT_TRUE(chart.showsCurves());
    chart.setResults(results, 240.0);
    EXPECT_FALSE(chart.showsCurves());
    EXPECT_EQ(chart.chartView()->chart()->series().size(), 1) << "only the (empty) limit line is left";
}

TEST(EtaChart, TheResultsPanelFeedsItThePlansCurvesAndLimit)
{
    ResultsPanel panel;
    auto plan = std::make_shared<core::Plan>();
    plan->voyage.timeLimit_h = 250.0;
    plan->results = twoCurves();
    panel.setPlan(plan);
    EtaChart* chart = panel.etaChart();
    ASSERT_NE(chart, nullptr);
    EXPECT_EQ(panel.chartTabs()->indexOf(chart), 1) << "a tab beside the rpm chart";
    EXPECT_EQ(panel.chartTabs()->indexOf(panel.chart()), 0);
    EXPECT_TRUE(chart->showsCurves());
    EXPECT_EQ(chart->curves().size(), 2);
    EXPECT_DOUBLE_EQ(chart->limitLine_h(), 250.0);
    EXPECT_EQ(chart->limitLabelText(), QStringLiteral("limit 250 h"));
    // Choosing a row in the table picks the curve out.
    panel.selectStrategy("fixed-rpm");
    EXPECT_GT(chart->curves()[1]->pen().widthF(), chart->curves()[0]->pen().widthF());
    panel.setPlan(nullptr);
    EXPECT_FALSE(chart->showsCurves());
}

namespace {

/// A hand-made curve shaped as fuel grows with speed squared per mile:
/// fuel(T) = fuelAtLimit × (limit / T)², one point an hour from `from_h`.
std::vector<core::EtaPoint> squareLawCurve(double fuelAtLimit_t, double limit_h, double from_h, double to_h)
{
    std::vector<core::EtaPoint> curve;
    for (double t = from_h; t <= to_h + 1e-9; t += 1.0)
        curve.push_back({t, fuelAtLimit_t * (limit_h / t) * (limit_h / t), t - 0.4});
    return curve;
}

/// The plan the window made, with hand-made curves added (the solver that
/// fills them is not in this branch).
std::shared_ptr<core::Plan> withHandMadeCurves(const core::Plan& plan)
{
    auto copy = std::make_shared<core::Plan>(plan);
    for (core::StrategyResult& r : copy->results) {
        if (!r.feasible)
            continue;
        const double from_h = r.strategy == core::Strategy::FixedSpeed ? 215.0 : 200.0;
        r.etaCurve = squareLawCurve(r.fuel_t, copy->voyage.timeLimit_h, from_h, 280.0);
    }
    return copy;
}

} // namespace

TEST(EtaChart, InTheWindowAt1366x768ItIsDrawnWhereItsSeriesSay)
{
    MainWindow w(MainWindowOptions::headless());
    w.resize(1366, 768);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    ASSERT_TRUE(w.startOptimisation()) << w.lastError().toStdString();
    ASSERT_TRUE(done.wait(60000));
    ASSERT_TRUE(done.first().first().toBool()) << w.lastError().toStdString();
    ResultsPanel* panel = w.resultsPanel();
    // The window's own plan has no curve (no eta_curve asked): the sentence.
    panel->chartTabs()->setCurrentWidget(panel->etaChart());
    settle();
    EXPECT_FALSE(panel->etaChart()->showsCurves());
    ASSERT_TRUE(w.grab().toImage().save(pngPath("eta_chart_window_no_curve_1366x768")));
    panel->setPlan(withHandMadeCurves(*w.plan()));
    settle();
    const QImage window = w.grab().toImage();
    ASSERT_TRUE(window.save(pngPath("eta_chart_window_1366x768")));

    EtaChart* chart = panel->etaChart();
    ASSERT_TRUE(chart->isVisible());
    // Readable: a plot at least 250 × 120 px, and the limit's label inside it.
    QChart* qchart = chart->chartView()->chart();
    const QRectF plot = qchart->plotArea();
    EXPECT_GE(plot.width(), 250.0);
    EXPECT_GE(plot.height(), 120.0);
    EXPECT_TRUE(plot.contains(chart->limitLabelRect())) << "label inside the plot";
    const QImage image = chart->chartView()->grab().toImage();
    ASSERT_TRUE(image.save(pngPath("eta_chart_1366x768")));
    // Each answer's point is painted in its strategy's colour where the
    // series puts it (the view shows the chart at scale 1), unless a point
    // drawn later lies over it.
    const int count = int(chart->limitPoints().size());
    for (int i = 0; i < count; ++i) {
        QScatterSeries* points = chart->limitPoints()[i];
        if (points->count() == 0)
            continue;
        const QPointF at = qchart->mapToPosition(points->at(0), points);
        bool covered = false;
        for (int j = i + 1; j < count; ++j)
            if (chart->limitPoints()[j]->count() == 1
                && QLineF(at, qchart->mapToPosition(chart->limitPoints()[j]->at(0))).length() < 10.0)
                covered = true;
        if (covered)
            continue;
        const QColor painted = image.pixelColor(int(std::lround(at.x())), int(std::lround(at.y())));
        const QColor expected = MapStyle::strategyColour(chart->strategies()[std::size_t(i)]);
        EXPECT_LE(std::abs(painted.red() - expected.red()) + std::abs(painted.green() - expected.green())
                      + std::abs(painted.blue() - expected.blue()),
                  60)
            << chart->strategies()[std::size_t(i)] << " at " << at.x() << "," << at.y();
    }
}
