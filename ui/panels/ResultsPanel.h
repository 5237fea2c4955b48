#pragma once

#include "panels/EtaChart.h"
#include "panels/RouteChart.h"
#include "plan/Planner.h"

#include <QLabel>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QWidget>

#include <memory>
#include <string>

namespace passage::ui {

/// The answers of a run: the comparison of strategies (the paper's Table 5),
/// the legs of the selected route, and beside them, in tabs, its rpm/speed
/// chart and every strategy's fuel against arrival-time curve.
class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(QWidget* parent = nullptr);

    /// Shows a plan; relative fuel is against the row named
    /// `relativeFuelBaseline` (the header's tooltip names it).
    void setPlan(std::shared_ptr<const core::Plan> plan, const std::string& relativeFuelBaseline = {});
    void setStale(bool stale);
    /// Says why the last run failed above the tables (hidden when empty).
    void showFailure(const QString& reason);
    /// Selects a strategy's row (and shows its legs and chart).
    void selectStrategy(const std::string& strategy);
    /// The time bar moved: mark the leg the selected route's ship is on
    /// (its row selected and scrolled to) and the time on the chart.
    void setTime_h(double time_h);
    const std::string& selectedStrategy() const { return selected_; }

    QTableWidget* comparisonTable() const { return comparison_; }
    QTableWidget* legTable() const { return legs_; }
    RouteChart* chart() const { return chart_; }
    EtaChart* etaChart() const { return etaChart_; }
    /// The tabs holding chart() and etaChart().
    QTabWidget* chartTabs() const { return chartTabs_; }
    QLabel* staleBanner() const { return stale_; }
    QLabel* failureBanner() const { return failure_; }
    /// The plan's notes under the tables (held forecasts, extrapolated curves, land).
    QLabel* notesLabel() const { return notes_; }

    /// Column order of the comparison table.
    enum Column { Strategy, Fuel, Co2, Eta, RelativeFuel, SpeedOrRpm, Distance, ColumnCount };
    /// The text a comparison cell shows for a result (tests compare against
    /// it). Names follow the plan's base route (MapStyle::strategyLabel). An
    /// infeasible result's Fuel cell says why, in the panel's words
    /// (inPanelWords), and spans the columns after it, which are empty.
    static QString cellText(const core::StrategyResult& result, Column column, bool baseRouteIsGreatCircle = true);
    /// The strategy the panel selects first: the lowest fuel among the routed ones.
    static std::string preferredStrategy(const core::Plan& plan);

signals:
    void strategySelected(const std::string& strategy);
    /// The user clicked a leg: hours after departure at which it starts.
    void legActivated(double start_h);

private:
    /// Room for the five strategies of the comparison at once.
    static constexpr int kComparisonMinimumHeight_px = 6 * 20 + 28;
    void fitComparisonHeight();
    /// The notes' height: their text's, at most two lines (then they scroll).
    void fitNotesHeight();
    void resizeEvent(QResizeEvent* event) override;
    void fillLegs();
    void fillComparisonRow(int row, const core::StrategyResult& result);
    double time_h_ = 0.0;

    std::shared_ptr<const core::Plan> plan_;
    std::string selected_;
    QLabel* stale_;
    QLabel* failure_;
    QLabel* notes_;
    QScrollArea* notesArea_;
    QTableWidget* comparison_;
    QTableWidget* legs_;
    RouteChart* chart_;
    EtaChart* etaChart_;
    QTabWidget* chartTabs_;
};

/// A number with fixed decimals, or "—" when it is not finite.
QString formatNumber(double value, int decimals);

} // namespace passage::ui
