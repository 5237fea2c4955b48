#include "panels/ResultsPanel.h"

#include "map/MapStyle.h"
#include "panels/PanelWords.h"
#include "panels/PositionEditor.h"
#include "land/LandMask.h"
#include "plan/ShipPosition.h"
#include "util/NumberFormat.h"

#include <QHeaderView>

#include <QScrollArea>
#include <QStyledItemDelegate>
#include <QSignalBlocker>

#include <filesystem>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace passage::ui {

QString formatNumber(double value, int decimals)
{
    return QString::fromStdString(core::fixedTextOr(value, decimals, "—"));
}

namespace {

/// The folder of passage's shipped resources with a trailing slash (the
/// parent of the shipped land's folder); empty when the land is not found.
QString shippedResourceFolder()
{
    static const QString folder = [] {
        try {
            const std::filesystem::path land(core::defaultLandPath());
            return QString::fromStdString(land.parent_path().parent_path().string()) + QLatin1Char('/');
        } catch (const std::exception&) {
            return QString();
        }
    }();
    return folder;
}

QTableWidgetItem* cell(const QString& text, bool number = true)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    item->setTextAlignment(number ? (Qt::AlignRight | Qt::AlignVCenter) : (Qt::AlignLeft | Qt::AlignVCenter));
    return item;
}

/// Marks the cell of an infeasible row that spans the row with its reason.
constexpr int kSpansRowRole = Qt::UserRole + 1;

/// Sizes a reason that spans the row as one short word, so the columns fit
/// the numbers of the other rows, and elides it in the middle within its
/// span: its start says what failed, its end what to change (the full text
/// is the tooltip).
class SpanningReasonDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override
    {
        QStyledItemDelegate::initStyleOption(option, index);
        if (index.data(kSpansRowRole).toBool()) {
            // Two lines for the reason (its row is made that tall), elided
            // in the middle only beyond them.
            option->textElideMode = Qt::ElideMiddle;
            option->features |= QStyleOptionViewItem::WrapText;
        }
    }
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        QSize size = QStyledItemDelegate::sizeHint(option, index);
        if (index.data(kSpansRowRole).toBool())
            size.setWidth(option.fontMetrics.horizontalAdvance(QStringLiteral("infeasible")) + 12);
        return size;
    }
};

void styleTable(QTableWidget* t)
{
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    t->setSelectionMode(QAbstractItemView::SingleSelection);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->verticalHeader()->setVisible(false);
    t->verticalHeader()->setDefaultSectionSize(20);
    t->horizontalHeader()->setHighlightSections(false);
    t->setAlternatingRowColors(true);
}

} // namespace

ResultsPanel::ResultsPanel(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    stale_ = new QLabel(QStringLiteral("These results are stale: the voyage changed after the run. Optimise again."));
    stale_->setObjectName(QStringLiteral("staleBanner"));
    stale_->setStyleSheet(QStringLiteral("background: #fff1c2; color: #7a4a00; padding: 3px; border: 1px solid #e0b040;"));
    stale_->setVisible(false);
    layout->addWidget(stale_);
    failure_ = new QLabel;
    failure_->setObjectName(QStringLiteral("failureBanner"));
    failure_->setWordWrap(true);
    failure_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    failure_->setStyleSheet(QStringLiteral("background: #fde2e2; color: #8a1010; padding: 3px; border: 1px solid #d08080;"));
    failure_->setVisible(false);
    layout->addWidget(failure_);

    comparison_ = new QTableWidget(0, ColumnCount);
    comparison_->setObjectName(QStringLiteral("comparisonTable"));
    // Short headers with the unit, so the table fits a laptop's width; the
    // tooltips say them in full.
    comparison_->setHorizontalHeaderLabels({QStringLiteral("Strategy"), QStringLiteral("Fuel t"),
                                            QStringLiteral("CO₂ t"), QStringLiteral("ETA h"),
                                            QStringLiteral("Rel. %"), QStringLiteral("Speed/rpm"),
                                            QStringLiteral("Dist. nm")});
    const QStringList fullHeaders = {QStringLiteral("Strategy"), QStringLiteral("Fuel (t)"), QStringLiteral("CO₂ (t)"),
                                     QStringLiteral("Estimated time of arrival, hours after departure"),
                                     QStringLiteral("Relative fuel (%)"), QStringLiteral("Speed (kn) or rpm"),
                                     QStringLiteral("Distance (nm)")};
    for (int c = 0; c < ColumnCount; ++c)
        comparison_->horizontalHeaderItem(c)->setToolTip(fullHeaders[c]);
    styleTable(comparison_);
    comparison_->setItemDelegate(new SpanningReasonDelegate(comparison_));
    // One line per row: a wrapped reason would show only its first line.
    comparison_->setWordWrap(false);
    comparison_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // The strategy names take what the numbers leave, elided when narrow.
    comparison_->horizontalHeader()->setSectionResizeMode(Strategy, QHeaderView::Stretch);
    comparison_->horizontalHeader()->setMinimumSectionSize(36);
    comparison_->setTextElideMode(Qt::ElideRight);
    comparison_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);

    legs_ = new QTableWidget(0, 11);
    legs_->setObjectName(QStringLiteral("legTable"));
    // Short headers with the unit, as in the comparison; tooltips in full.
    legs_->setHorizontalHeaderLabels({QStringLiteral("Leg"), QStringLiteral("From"), QStringLiteral("ETA h"),
                                      QStringLiteral("rpm"), QStringLiteral("STW kn"), QStringLiteral("SOG kn"),
                                      QStringLiteral("BN"), QStringLiteral("Hs m"), QStringLiteral("Wx °"),
                                      QStringLiteral("Cur m/s"), QStringLiteral("Fuel t")});
    const QStringList legHeaders = {
        QStringLiteral("Leg"), QStringLiteral("Position the leg starts from"),
        QStringLiteral("Arrival at the leg's end, hours after departure"), QStringLiteral("Engine rpm"),
        QStringLiteral("Speed through the water (kn)"), QStringLiteral("Speed over ground (kn)"),
        QStringLiteral("Beaufort number"), QStringLiteral("Significant wave height (m)"),
        QStringLiteral("Angle of the weather off the bow (°)"), QStringLiteral("Current speed (m/s)"),
        QStringLiteral("Fuel on the leg (t)")};
    for (int c = 0; c < legHeaders.size(); ++c)
        legs_->horizontalHeaderItem(c)->setToolTip(legHeaders[c]);
    styleTable(legs_);
    legs_->horizontalHeader()->setMinimumSectionSize(24);
    legs_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // The position takes what the numbers leave, so every column is in view.
    legs_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    legs_->horizontalHeader()->setStretchLastSection(false);
    legs_->setTextElideMode(Qt::ElideMiddle);

    chart_ = new RouteChart;
    etaChart_ = new EtaChart;
    chartTabs_ = new QTabWidget;
    chartTabs_->setObjectName(QStringLiteral("chartTabs"));
    chartTabs_->setDocumentMode(true);
    chartTabs_->addTab(chart_, QStringLiteral("rpm and speed"));
    chartTabs_->addTab(etaChart_, QStringLiteral("Fuel against arrival time"));
    notes_ = new QLabel;
    notes_->setWordWrap(true);
    notes_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    notes_->setStyleSheet(QStringLiteral("color: #444;"));
    notes_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    notes_->setContentsMargins(0, 0, 0, 0);
    // At most two lines high: long notes (a forecast's files, the land)
    // scroll instead of squeezing the legs off a laptop's screen.
    notesArea_ = new QScrollArea;
    notesArea_->setObjectName(QStringLiteral("notesArea"));
    notesArea_->setWidget(notes_);
    notesArea_->setWidgetResizable(true);
    notesArea_->setFrameShape(QFrame::NoFrame);
    notesArea_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    notesArea_->setFixedHeight(0);

    auto* tables = new QSplitter(Qt::Vertical);
    tables->addWidget(comparison_);
    tables->addWidget(legs_);
    tables->setStretchFactor(0, 0);
    tables->setStretchFactor(1, 1);
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(tables);
    split->addWidget(chartTabs_);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 1);
    // Room for the five strategies of the comparison at once; the legs scroll.
    comparison_->setMinimumHeight(kComparisonMinimumHeight_px);
    tables->setSizes({6 * 20 + 28, 200});
    split->setSizes({760, 460});
    layout->addWidget(split, 1);
    layout->addWidget(notesArea_);

    connect(comparison_, &QTableWidget::itemSelectionChanged, this, [this] {
        const auto rows = comparison_->selectionModel()->selectedRows();
        if (rows.isEmpty() || !plan_)
            return;
        const int row = rows.front().row();
        if (row < 0 || row >= int(plan_->results.size()))
            return;
        selected_ = plan_->results[std::size_t(row)].name();
        fillLegs();
        emit strategySelected(selected_);
    });
    connect(legs_, &QTableWidget::cellClicked, this, [this](int row, int) {
        const core::StrategyResult* r = plan_ ? plan_->find(selected_) : nullptr;
        if (r && row >= 0 && row < int(r->legs.size()))
            emit legActivated(r->legs[std::size_t(row)].start_h);
    });
}

void ResultsPanel::setTime_h(double time_h)
{
    time_h_ = time_h;
    chart_->setTime_h(time_h);
    const core::StrategyResult* r = plan_ ? plan_->find(selected_) : nullptr;
    const auto ship = r ? core::shipPositionAt(*r, time_h) : std::nullopt;
    if (!ship || !(time_h > 0.0)) {
        legs_->clearSelection();
        return;
    }
    const QSignalBlocker block(legs_);
    legs_->selectRow(ship->leg);
    legs_->scrollToItem(legs_->item(ship->leg, 0));
}

QString ResultsPanel::cellText(const core::StrategyResult& r, Column column, bool baseRouteIsGreatCircle)
{
    if (!r.feasible && column > Fuel)
        return {};
    switch (column) {
    case Strategy: return MapStyle::strategyLabel(r.name(), baseRouteIsGreatCircle);
    case Fuel:
        return r.feasible ? formatNumber(r.fuel_t, 1)
                          : QStringLiteral("infeasible: ") + inPanelWords(r.infeasibleReason, baseRouteIsGreatCircle);
    case Co2: return r.feasible ? formatNumber(r.co2_t, 1) : QStringLiteral("—");
    case Eta: return r.feasible ? formatNumber(r.eta_h, 1) : QStringLiteral("—");
    case RelativeFuel: return r.feasible ? formatNumber(r.relativeFuel_pct, 2) : QStringLiteral("—");
    case SpeedOrRpm:
        if (!r.feasible)
            return QStringLiteral("—");
        if (std::isfinite(r.speed_kn))
            return QStringLiteral("%1 kn").arg(formatNumber(r.speed_kn, 1));
        if (std::isfinite(r.rpm))
            return QStringLiteral("%1 rpm").arg(formatNumber(r.rpm, 1));
        if (!r.legs.empty()) {
            double lo = r.legs.front().rpm, hi = lo;
            for (const core::Leg& leg : r.legs) {
                lo = std::min(lo, leg.rpm);
                hi = std::max(hi, leg.rpm);
            }
            return QStringLiteral("%1–%2 rpm").arg(formatNumber(lo, 1), formatNumber(hi, 1));
        }
        return QStringLiteral("variable");
    case Distance: return r.feasible ? formatNumber(r.distance_nm, 0) : QStringLiteral("—");
    case ColumnCount: break;
    }
    return {};
}

std::string ResultsPanel::preferredStrategy(const core::Plan& plan)
{
    const core::StrategyResult* best = nullptr;
    for (const core::StrategyResult& r : plan.results) {
        if (!r.feasible || r.legs.empty() || MapStyle::isGreatCircleStrategy(r.name())
            || MapStyle::isImportedStrategy(r.name()))
            continue;
        if (!best || r.fuel_t < best->fuel_t)
            best = &r;
    }
    if (!best)
        for (const core::StrategyResult& r : plan.results)
            if (r.feasible && !r.legs.empty())
                return r.name();
    return best ? best->name() : std::string();
}

void ResultsPanel::fillComparisonRow(int row, const core::StrategyResult& r)
{
    const bool gcIsBase = plan_->baseRouteIsGreatCircle;
    for (int c = 0; c < ColumnCount; ++c) {
        QTableWidgetItem* item = cell(cellText(r, Column(c), gcIsBase), c != Strategy && r.feasible);
        if (c == Strategy)
            item->setForeground(MapStyle::isGreatCircleStrategy(r.name()) ? MapStyle::baseRoute()
                                                                            : MapStyle::strategyColour(r.name()));
        if (!r.feasible) {
            item->setToolTip(cellText(r, Fuel, gcIsBase));
            if (c == Fuel)
                item->setForeground(QColor(0x9a, 0x1b, 0x1b));
        } else if (!r.notes.empty()) {
            item->setToolTip(inPanelWords(r.notes.front(), gcIsBase));
        }
        comparison_->setItem(row, c, item);
    }
    // The reason is read in the row itself, over the columns it has no
    // numbers for, on two lines.
    if (!r.feasible) {
        comparison_->item(row, Fuel)->setData(kSpansRowRole, true);
        comparison_->setSpan(row, Fuel, 1, ColumnCount - Fuel);
        comparison_->setRowHeight(row, 2 * comparison_->fontMetrics().lineSpacing() + 6);
    } else {
        comparison_->setRowHeight(row, comparison_->verticalHeader()->defaultSectionSize());
    }
}

void ResultsPanel::showFailure(const QString& reason)
{
    failure_->setText(reason.isEmpty() ? QString() : QStringLiteral("The run failed: %1").arg(reason));
    failure_->setToolTip(failure_->text());
    failure_->setVisible(!reason.isEmpty());
}

void ResultsPanel::setPlan(std::shared_ptr<const core::Plan> plan, const std::string& relativeFuelBaseline)
{
    plan_ = std::move(plan);
    const QSignalBlocker block(comparison_);
    comparison_->clearSpans();
    comparison_->clearContents();
    comparison_->setRowCount(plan_ ? int(plan_->results.size()) : 0);
    const bool gcIsBase = !plan_ || plan_->baseRouteIsGreatCircle;
    // Relative fuel is against the baseline at fixed rpm when it was
    // sailed, else against the row the window chose (PlanningState).
    const std::string baseline = relativeFuelBaseline.empty()
        ? std::string(core::strategyName(core::Strategy::GreatCircleFixedRpm)) : relativeFuelBaseline;
    comparison_->horizontalHeaderItem(RelativeFuel)
        ->setToolTip(QStringLiteral("Fuel as a percentage of %1").arg(MapStyle::strategyLabel(baseline, gcIsBase)));
    if (plan_) {
        for (std::size_t i = 0; i < plan_->results.size(); ++i)
            fillComparisonRow(int(i), plan_->results[i]);
        fitComparisonHeight();
        QStringList notes;
        for (const std::string& n : plan_->notes)
            notes << inPanelWords(n, gcIsBase);
        // Shipped files (the land) by their place among passage's resources,
        // not by where this copy is installed; the tooltip has the whole path.
        const QString all = notes.join(QStringLiteral("  ·  "));
        notes_->setText(QString(all).replace(shippedResourceFolder(), QString()));
        notes_->setToolTip(all);
        fitNotesHeight();
        etaChart_->setResults(plan_->results, plan_->voyage.timeLimit_h, gcIsBase);
    } else {
        notes_->clear();
        notes_->setToolTip(QString());
        fitNotesHeight();
        etaChart_->clear();
    }
    selected_.clear();
    if (plan_)
        selectStrategy(preferredStrategy(*plan_));
    // No route to show (every row infeasible, or no plan): the legs and
    // the chart of the plan before must not stay.
    if (selected_.empty()) {
        comparison_->clearSelection();
        fillLegs();
    }
}

void ResultsPanel::fitNotesHeight()
{
    const int lines = notes_->fontMetrics().lineSpacing();
    const int content = notes_->text().isEmpty() ? 0 : notes_->heightForWidth(std::max(100, notesArea_->width() - 16));
    notesArea_->setFixedHeight(std::min(content, 2 * lines));
}

void ResultsPanel::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    fitNotesHeight();
}

void ResultsPanel::fitComparisonHeight()
{
    // Every row in view, the taller reasons too (the legs table scrolls).
    int rows = comparison_->horizontalHeader()->sizeHint().height() + 2 * comparison_->frameWidth() + 2;
    for (int row = 0; row < comparison_->rowCount(); ++row)
        rows += comparison_->rowHeight(row);
    comparison_->setMinimumHeight(std::max(kComparisonMinimumHeight_px, rows));
}

void ResultsPanel::selectStrategy(const std::string& strategy)
{
    if (!plan_)
        return;
    for (std::size_t i = 0; i < plan_->results.size(); ++i) {
        if (plan_->results[i].name() == strategy) {
            comparison_->selectRow(int(i));
            if (selected_ != strategy) {
                selected_ = strategy;
                fillLegs();
                emit strategySelected(selected_);
            }
            return;
        }
    }
}

void ResultsPanel::fillLegs()
{
    const core::StrategyResult* r = plan_ ? plan_->find(selected_) : nullptr;
    legs_->clearContents();
    legs_->setRowCount(r ? int(r->legs.size()) : 0);
    if (r) {
        for (std::size_t i = 0; i < r->legs.size(); ++i) {
            const core::Leg& leg = r->legs[i];
            const int row = int(i);
            legs_->setItem(row, 0, cell(QString::number(i + 1)));
            legs_->setItem(row, 1, cell(formatPosition(leg.from).replace(QStringLiteral("  "), QStringLiteral(" ")), false));
            legs_->setItem(row, 2, cell(formatNumber(leg.start_h + leg.duration_h, 1)));
            legs_->setItem(row, 3, cell(formatNumber(leg.rpm, 1)));
            legs_->setItem(row, 4, cell(formatNumber(leg.stw_kn, 2)));
            legs_->setItem(row, 5, cell(formatNumber(leg.sog_kn, 2)));
            QTableWidgetItem* bn = cell(formatNumber(leg.beaufort, 0));
            if (leg.outsideMethodRange)
                bn->setToolTip(QStringLiteral("BN above 6: outside the range of Kwon's method"));
            legs_->setItem(row, 6, bn);
            QTableWidgetItem* hs = cell(formatNumber(leg.waveHeight_m, 1));
            if (std::isfinite(leg.wavePeriod_s))
                hs->setToolTip(QStringLiteral("Highest significant wave height on the leg; mean period %1 s")
                                   .arg(formatNumber(leg.wavePeriod_s, 1)));
            legs_->setItem(row, 7, hs);
            legs_->setItem(row, 8, cell(formatNumber(leg.weatherAngle_deg, 0)));
            legs_->setItem(row, 9, cell(formatNumber(leg.current_mps, 2)));
            legs_->setItem(row, 10, cell(formatNumber(leg.fuel_t, 2)));
        }
    }
    chart_->setResult(r, !plan_ || plan_->baseRouteIsGreatCircle);
    etaChart_->setSelectedStrategy(selected_);
    setTime_h(time_h_);
}

void ResultsPanel::setStale(bool stale)
{
    stale_->setVisible(stale && plan_);
}

} // namespace passage::ui
