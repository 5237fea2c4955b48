#include "panels/EtaChart.h"

#include "map/MapStyle.h"
#include "util/NumberFormat.h"

#include <QCursor>
#include <QGraphicsSimpleTextItem>
#include <QToolTip>
#include <QVBoxLayout>
#include <QtCharts/QChart>

#include <algorithm>
#include <cmath>

namespace passage::ui {

namespace {

constexpr double kCurveWidth = 1.6;
constexpr double kSelectedWidth = 3.2;

QString trimmed(double value, int decimals)
{
    return QString::fromStdString(core::trimmedFixedText(value, decimals));
}

QString fixed(double value, int decimals)
{
    return QString::fromStdString(core::fixedText(value, decimals));
}

/// A tick interval of 1, 2 or 5 times a power of ten that cuts `span` into
/// at most `maxTicks` parts, so the labels stay apart in a narrow chart.
double niceStep(double span, int maxTicks)
{
    const double raw = std::max(span, 1e-9) / maxTicks;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= raw)
            return m * power;
    return 10.0 * power;
}

/// Sets `axis` to [lo, hi] widened to whole ticks of a nice step.
void fitAxis(QValueAxis* axis, double lo, double hi, double minSpan, int maxTicks)
{
    if (hi - lo < minSpan) {
        const double mid = (hi + lo) / 2.0;
        lo = mid - minSpan / 2.0;
        hi = mid + minSpan / 2.0;
    }
    const double step = niceStep(hi - lo, maxTicks);
    lo = std::floor(lo / step) * step;
    hi = std::ceil(hi / step) * step;
    axis->setRange(lo, hi);
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(lo);
    axis->setTickInterval(step);
    axis->setLabelFormat(step >= 1.0 ? QStringLiteral("%.0f") : QStringLiteral("%.1f"));
}

/// One legend entry: the line's colour and dash, then the name, kept on one line.
QString legendEntry(const QString& label, const QColor& colour, bool dashed)
{
    const QString line = dashed ? QStringLiteral("\u254C\u254C") : QStringLiteral("\u2501\u2501");
    return QStringLiteral("<span style=\"color:%1\">%2</span>&nbsp;%3")
        .arg(colour.name(), line, label.toHtmlEscaped().replace(QLatin1Char(' '), QStringLiteral("&nbsp;")));
}

} // namespace

EtaChart::EtaChart(QWidget* parent)
    : QStackedWidget(parent)
{
    noCurve_ = new QLabel(noCurveText());
    noCurve_->setObjectName(QStringLiteral("etaNoCurve"));
    noCurve_->setWordWrap(true);
    noCurve_->setAlignment(Qt::AlignCenter);
    noCurve_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    noCurve_->setMargin(16);
    noCurve_->setStyleSheet(QStringLiteral("color: #444;"));
    addWidget(noCurve_);

    auto* chart = new QChart;
    // No animation: screenshots must show the final picture at once.
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->setBackgroundRoundness(0.0);
    // Qt's legend elides the names to one row in a narrow chart; the label
    // above it wraps them instead.
    chart->legend()->hide();
    timeAxis_ = new QValueAxis(chart);
    timeAxis_->setTitleText(QStringLiteral("time limit (h)"));
    fuelAxis_ = new QValueAxis(chart);
    fuelAxis_->setTitleText(QStringLiteral("fuel (t)"));
    chart->addAxis(timeAxis_, Qt::AlignBottom);
    chart->addAxis(fuelAxis_, Qt::AlignLeft);
    limitLine_ = new QLineSeries(chart);
    limitLine_->setPen(QPen(QColor(0x40, 0x40, 0x40), 1.2, Qt::DashLine));
    chart->addSeries(limitLine_);
    limitLine_->attachAxis(timeAxis_);
    limitLine_->attachAxis(fuelAxis_);
    limitLabel_ = new QGraphicsSimpleTextItem(chart);
    limitLabel_->setBrush(QColor(0x30, 0x30, 0x30));
    limitLabel_->setFont(timeAxis_->labelsFont());
    limitLabel_->setZValue(10.0);
    connect(chart, &QChart::plotAreaChanged, this, [this] { placeLimitLabel(); });

    chartPage_ = new QWidget;
    auto* page = new QVBoxLayout(chartPage_);
    page->setContentsMargins(0, 2, 0, 0);
    page->setSpacing(0);
    legend_ = new QLabel;
    legend_->setObjectName(QStringLiteral("etaLegend"));
    legend_->setWordWrap(true);
    legend_->setTextFormat(Qt::RichText);
    legend_->setContentsMargins(6, 0, 6, 0);
    view_ = new QChartView(chart);
    view_->setObjectName(QStringLiteral("etaChartView"));
    view_->setRenderHint(QPainter::Antialiasing, true);
    page->addWidget(legend_);
    page->addWidget(view_, 1);
    addWidget(chartPage_);
    setMinimumSize(400, 160);
    clear();
}

QString EtaChart::noCurveText()
{
    // One line per step, so the command and the key do not break where the label wraps.
    return QStringLiteral(
        "No fuel against arrival-time curve in this plan.\n"
        "To ask for one, open a voyage file with\n"
        "\"eta_curve\": {\"from_h\":200, \"to_h\":280, \"step_h\":1}\n"
        "or run: passage-cli plan --eta-curve 200:280:1");
}

void EtaChart::clear()
{
    removeCurves();
    limitLine_->clear();
    limitLabel_->setText(QString());
    setCurrentWidget(noCurve_);
}

void EtaChart::removeCurves()
{
    QChart* chart = view_->chart();
    for (QLineSeries* s : curves_) {
        chart->removeSeries(s);
        delete s;
    }
    for (QScatterSeries* s : limitPoints_) {
        chart->removeSeries(s);
        delete s;
    }
    curves_.clear();
    limitPoints_.clear();
    strategies_.clear();
    labels_.clear();
    legendEntries_.clear();
    legend_->clear();
    samples_.clear();
}

void EtaChart::setResults(const std::vector<core::StrategyResult>& results, double timeLimit_h,
                          bool baseRouteIsGreatCircle)
{
    clear();
    std::vector<const core::StrategyResult*> drawn;
    for (const core::StrategyResult& r : results)
        if (addCurve(r, baseRouteIsGreatCircle))
            drawn.push_back(&r);
    if (drawn.empty())
        return;
    // Added after every line, so no other strategy's line covers a point.
    for (std::size_t i = 0; i < drawn.size(); ++i)
        limitPoints_ << addLimitPoint(*drawn[i], labels_[qsizetype(i)], MapStyle::strategyColour(drawn[i]->name()),
                                      timeLimit_h);
    fitAxes(timeLimit_h);
    placeLimitLine(timeLimit_h);
    legend_->setText(legendEntries_.join(QStringLiteral(" &nbsp; ")));
    applySelection();
    setCurrentWidget(chartPage_);
}

void EtaChart::setSelectedStrategy(const std::string& strategy)
{
    selected_ = strategy;
    applySelection();
}

void EtaChart::applySelection()
{
    for (int i = 0; i < curves_.size(); ++i) {
        QPen pen = curves_[i]->pen();
        pen.setWidthF(strategies_[std::size_t(i)] == selected_ ? kSelectedWidth : kCurveWidth);
        curves_[i]->setPen(pen);
    }
}

bool EtaChart::addCurve(const core::StrategyResult& r, bool baseRouteIsGreatCircle)
{
    std::vector<core::EtaPoint> samples;
    for (const core::EtaPoint& p : r.etaCurve)
        if (std::isfinite(p.timeLimit_h) && std::isfinite(p.fuel_t))
            samples.push_back(p);
    if (samples.empty())
        return false;
    QChart* chart = view_->chart();
    const QString label = MapStyle::strategyLabel(r.name(), baseRouteIsGreatCircle);
    const QColor colour = MapStyle::strategyColour(r.name());
    auto* line = new QLineSeries(chart);
    line->setName(label);
    // Dashed like the base route the great-circle baselines sail on the map.
    const bool dashed = MapStyle::isGreatCircleStrategy(r.name());
    line->setPen(QPen(colour, kCurveWidth, dashed ? Qt::DashLine : Qt::SolidLine));
    legendEntries_ << legendEntry(label, colour, dashed);
    for (const core::EtaPoint& p : samples)
        line->append(p.timeLimit_h, p.fuel_t);
    // Few samples: show them, so a reader does not take the line between for computed values.
    line->setPointsVisible(samples.size() <= 25);
    chart->addSeries(line);
    line->attachAxis(timeAxis_);
    line->attachAxis(fuelAxis_);
    const int index = int(curves_.size());
    connect(line, &QLineSeries::hovered, this, [this, index](const QPointF& point, bool entered) {
        if (entered)
            QToolTip::showText(QCursor::pos(), curveTip(index, point), view_);
        else
            QToolTip::hideText();
    });

    curves_ << line;
    strategies_.push_back(r.name());
    labels_ << label;
    samples_.push_back(std::move(samples));
    return true;
}

QScatterSeries* EtaChart::addLimitPoint(const core::StrategyResult& r, const QString& label, const QColor& colour,
                                        double timeLimit_h)
{
    QChart* chart = view_->chart();
    // The strategy's own answer at the voyage's limit: the point the plan chose.
    auto* atLimit = new QScatterSeries(chart);
    atLimit->setName(label + QStringLiteral(" at the limit"));
    atLimit->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    atLimit->setMarkerSize(9.0);
    atLimit->setColor(colour);
    atLimit->setBorderColor(Qt::white);
    if (r.feasible && std::isfinite(r.fuel_t) && std::isfinite(timeLimit_h))
        atLimit->append(timeLimit_h, r.fuel_t);
    chart->addSeries(atLimit);
    atLimit->attachAxis(timeAxis_);
    atLimit->attachAxis(fuelAxis_);
    const QString tip = QStringLiteral("%1 at the voyage's limit %2 h: %3 t, arrives at %4 h")
                            .arg(label, trimmed(timeLimit_h, 1), fixed(r.fuel_t, 1), fixed(r.eta_h, 1));
    connect(atLimit, &QScatterSeries::hovered, this, [this, tip](const QPointF&, bool entered) {
        if (entered)
            QToolTip::showText(QCursor::pos(), tip, view_);
        else
            QToolTip::hideText();
    });
    return atLimit;
}

void EtaChart::fitAxes(double timeLimit_h)
{
    double tMin = 1e300, tMax = -1e300, fMin = 1e300, fMax = -1e300;
    auto include = [&](double t, double f) {
        tMin = std::min(tMin, t), tMax = std::max(tMax, t);
        fMin = std::min(fMin, f), fMax = std::max(fMax, f);
    };
    for (const auto& curve : samples_)
        for (const core::EtaPoint& p : curve)
            include(p.timeLimit_h, p.fuel_t);
    for (QScatterSeries* s : limitPoints_)
        for (const QPointF& p : s->points())
            include(p.x(), p.y());
    if (std::isfinite(timeLimit_h))
        tMin = std::min(tMin, timeLimit_h), tMax = std::max(tMax, timeLimit_h);
    fitAxis(timeAxis_, tMin, tMax, 2.0, 8);
    // A little room above and below, so no curve runs along the frame.
    const double pad = std::max((fMax - fMin) * 0.05, 0.5);
    fitAxis(fuelAxis_, fMin - pad, fMax + pad, 1.0, 5);
}

void EtaChart::placeLimitLine(double timeLimit_h)
{
    if (!std::isfinite(timeLimit_h)) {
        limitLine_->clear();
        limitLabel_->setText(QString());
        return;
    }
    limitLine_->replace(QList<QPointF>{QPointF(timeLimit_h, fuelAxis_->min()), QPointF(timeLimit_h, fuelAxis_->max())});
    limitLabel_->setText(QStringLiteral("limit %1 h").arg(trimmed(timeLimit_h, 1)));
    placeLimitLabel();
}

void EtaChart::placeLimitLabel()
{
    if (limitLine_->count() != 2)
        return;
    QChart* chart = view_->chart();
    const QRectF plot = chart->plotArea();
    const QPointF top = chart->mapToPosition(QPointF(limitLine_->at(0).x(), fuelAxis_->max()), limitLine_);
    const QRectF text = limitLabel_->boundingRect();
    // Right of the line, inside the plot; left of it when that would leave the plot.
    double x = top.x() + 4.0;
    if (x + text.width() > plot.right() - 2.0)
        x = top.x() - 4.0 - text.width();
    limitLabel_->setPos(x, plot.top() + 2.0);
}

QString EtaChart::curveTip(int curve, const QPointF& point) const
{
    const std::vector<core::EtaPoint>& samples = samples_[std::size_t(curve)];
    const auto nearest = std::min_element(samples.begin(), samples.end(), [&](const core::EtaPoint& a, const core::EtaPoint& b) {
        return std::abs(a.timeLimit_h - point.x()) < std::abs(b.timeLimit_h - point.x());
    });
    return QStringLiteral("%1 within %2 h: %3 t, arrives at %4 h")
        .arg(labels_[curve], trimmed(nearest->timeLimit_h, 1), fixed(nearest->fuel_t, 1), fixed(nearest->eta_h, 1));
}

bool EtaChart::showsCurves() const
{
    return currentWidget() == chartPage_;
}

double EtaChart::limitLine_h() const
{
    return limitLine_->count() == 2 ? limitLine_->at(0).x() : std::nan("");
}

QString EtaChart::limitLabelText() const
{
    return limitLabel_->text();
}

QRectF EtaChart::limitLabelRect() const
{
    return limitLabel_->mapRectToParent(limitLabel_->boundingRect());
}

} // namespace passage::ui
