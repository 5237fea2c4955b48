#pragma once

#include "strategy/StrategyResult.h"

#include <QLabel>
#include <QList>
#include <QStringList>
#include <QStackedWidget>
#include <QString>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <string>
#include <vector>

class QGraphicsSimpleTextItem;

namespace passage::ui {

/// What a charterer asks when a berth slot moves: each strategy's least fuel
/// against the time limit it must arrive within (StrategyResult::etaCurve),
/// one line per strategy that has a curve, with the voyage's own time limit
/// drawn as a vertical line and each strategy's answer at it as a point.
/// When no result has a curve it shows a sentence saying how to ask for one
/// instead of an empty chart.
class EtaChart : public QStackedWidget {
    Q_OBJECT
public:
    explicit EtaChart(QWidget* parent = nullptr);

    /// Draws the curves of `results` (those without one are left out, as are
    /// samples that are not finite) and marks `timeLimit_h`, the limit the
    /// results were planned for (none when it is not finite).
    /// `baseRouteIsGreatCircle`: the plan's, for the strategies' names.
    void setResults(const std::vector<core::StrategyResult>& results, double timeLimit_h,
                    bool baseRouteIsGreatCircle = true);
    void clear();
    /// Draws `strategy`'s curve (a file name, "variable-rpm") thicker than
    /// the others, as the map draws the selected route; kept across setResults.
    void setSelectedStrategy(const std::string& strategy);

    /// True when at least one curve is drawn (the chart page is shown).
    bool showsCurves() const;
    /// The sentence shown when there is no curve.
    static QString noCurveText();

    /// For tests: the chart, the sentence, the strategies drawn (file names,
    /// in the order of the results), their lines and limit points, the
    /// limit's line and label.
    QChartView* chartView() const { return view_; }
    /// The strategies' names in their colours, above the chart.
    QLabel* legendLabel() const { return legend_; }
    QLabel* noCurveLabel() const { return noCurve_; }
    const std::vector<std::string>& strategies() const { return strategies_; }
    const QList<QLineSeries*>& curves() const { return curves_; }
    const QList<QScatterSeries*>& limitPoints() const { return limitPoints_; }
    QLineSeries* limitLine() const { return limitLine_; }
    /// The limit line's x, hours; NaN when not drawn.
    double limitLine_h() const;
    QString limitLabelText() const;
    /// Where the limit's label is, in the chart's coordinates (as plotArea()).
    QRectF limitLabelRect() const;
    QValueAxis* timeAxis() const { return timeAxis_; }
    QValueAxis* fuelAxis() const { return fuelAxis_; }

private:
    void removeCurves();
    /// Adds `result`'s line from its finite samples; false when it has none.
    bool addCurve(const core::StrategyResult& result, bool baseRouteIsGreatCircle);
    /// The point of `result`'s own answer at the voyage's limit (none when infeasible).
    QScatterSeries* addLimitPoint(const core::StrategyResult& result, const QString& label, const QColor& colour,
                                  double timeLimit_h);
    void fitAxes(double timeLimit_h);
    void placeLimitLine(double timeLimit_h);
    void placeLimitLabel();
    /// The tooltip of a curve near `point`: the sample nearest in time.
    QString curveTip(int curve, const QPointF& point) const;

    QWidget* chartPage_;
    QLabel* legend_;
    QChartView* view_;
    QLabel* noCurve_;
    QValueAxis* timeAxis_;
    QValueAxis* fuelAxis_;
    QLineSeries* limitLine_;
    QGraphicsSimpleTextItem* limitLabel_;
    void applySelection();

    std::string selected_;
    std::vector<std::string> strategies_;
    QStringList labels_;
    QStringList legendEntries_;
    std::vector<std::vector<core::EtaPoint>> samples_;   ///< per curve, for the tooltips
    QList<QLineSeries*> curves_;
    QList<QScatterSeries*> limitPoints_;
};

} // namespace passage::ui
