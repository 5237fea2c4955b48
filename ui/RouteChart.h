#pragma once

#include "plan/Plan.h"

#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

namespace passage::ui {

/// rpm and speed over ground along the voyage of one route, against hours
/// since departure (as the paper's Fig. 8): a step line per quantity, each
/// leg holding its value from its start to its end.
class RouteChart : public QChartView {
    Q_OBJECT
public:
    explicit RouteChart(QWidget* parent = nullptr);
    void setResult(const core::StrategyResult* result);
    /// Number of points in the rpm series (for tests).
    int rpmPointCount() const;

private:
    QLineSeries* rpm_;
    QLineSeries* speed_;
    QValueAxis* time_;
    QValueAxis* rpmAxis_;
    QValueAxis* speedAxis_;
};

} // namespace passage::ui
