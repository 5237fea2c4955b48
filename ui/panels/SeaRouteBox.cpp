#include "panels/SeaRouteBox.h"

#include "panels/PositionEditor.h"

#include <QCompleter>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <optional>

namespace passage::ui {

namespace {

enum ItemRole { CodeRole = Qt::UserRole, IsPortRole = Qt::UserRole + 1 };

/// "Korea Strait (both channels, across Tsushima)" → "Korea Strait": the
/// checkbox says the name, the tooltip the rest.
QString shortName(const std::string& name)
{
    const QString full = QString::fromStdString(name);
    const qsizetype bracket = full.indexOf(QStringLiteral(" ("));
    return bracket > 0 ? full.left(bracket) : full;
}

QString labelOf(const core::Port& p)
{
    if (p.code.empty())
        return p.name.empty() ? formatPosition(p.position) : QString::fromStdString(p.name) + QStringLiteral(", ") +
                                                                    formatPosition(p.position);
    return QStringLiteral("%1 (%2)").arg(shortName(p.name), QString::fromStdString(p.code));
}

} // namespace

const core::SeaPassages* shippedSeaPassages(QString* why)
{
    try {
        return &core::SeaPassages::shipped();
    } catch (const std::exception& e) {
        if (why)
            *why = QString::fromStdString(e.what());
        return nullptr;
    }
}

SeaRouteBox::SeaRouteBox(const core::PortList& ports, QWidget* parent)
    : QGroupBox(QStringLiteral("Sea route"), parent)
    , ports_(ports)
{
    QString why;
    passages_ = shippedSeaPassages(&why);
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(6, 4, 6, 4);
    toggle_ = new QToolButton;
    toggle_->setObjectName(QStringLiteral("seaRouteToggle"));
    toggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toggle_->setAutoRaise(true);
    toggle_->setCheckable(true);
    toggle_->setToolTip(QStringLiteral("Via-points the route must pass and canals or straits it may not use "
                                       "(the voyage file's via and sea_route.closed)"));
    column->addWidget(toggle_);
    body_ = new QWidget;
    auto* inner = new QVBoxLayout(body_);
    inner->setContentsMargins(0, 0, 0, 0);
    inner->addWidget(new QLabel(QStringLiteral("Via, in order")));
    inner->addWidget(buildViaRow());
    problem_ = new QLabel;
    problem_->setWordWrap(true);
    problem_->setStyleSheet(QStringLiteral("color: #b00000;"));
    problem_->setVisible(!why.isEmpty());
    problem_->setText(why);
    inner->addWidget(problem_);
    inner->addWidget(new QLabel(QStringLiteral("Closed to the route")));
    inner->addWidget(buildClosures());
    column->addWidget(body_);
    connect(toggle_, &QToolButton::toggled, this, &SeaRouteBox::setExpanded);
    setExpanded(false);
    refreshList();
}

QWidget* SeaRouteBox::buildViaRow()
{
    auto* row = new QWidget;
    auto* grid = new QGridLayout(row);
    grid->setContentsMargins(0, 0, 0, 0);
    input_ = new QComboBox;
    input_->setObjectName(QStringLiteral("viaInput"));
    input_->setAccessibleName(QStringLiteral("Via-point"));
    input_->setEditable(true);
    input_->setInsertPolicy(QComboBox::NoInsert);
    input_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    input_->setMinimumContentsLength(10);
    input_->setMaxVisibleItems(20);
    if (passages_)
        for (const core::NamedPoint& n : passages_->points()) {
            input_->addItem(QStringLiteral("%1 (%2)").arg(shortName(n.name), QString::fromStdString(n.id)));
            input_->setItemData(input_->count() - 1, QString::fromStdString(n.id), CodeRole);
            input_->setItemData(input_->count() - 1, false, IsPortRole);
        }
    for (const core::PortEntry& e : ports_.entries()) {
        input_->addItem(QStringLiteral("%1 (%2)").arg(QString::fromStdString(e.name), QString::fromStdString(e.locode)));
        input_->setItemData(input_->count() - 1, QString::fromStdString(e.locode), CodeRole);
        input_->setItemData(input_->count() - 1, true, IsPortRole);
    }
    input_->setCurrentIndex(-1);
    input_->lineEdit()->setPlaceholderText(QStringLiteral("Port, UN/LOCODE or point"));
    input_->setToolTip(QStringLiteral("A port by name or UN/LOCODE (\"NLRTM\"), or a named point such as "
                                      "\"cape-of-good-hope\"; Enter or Add appends it"));
    input_->completer()->setFilterMode(Qt::MatchContains);
    input_->completer()->setCompletionMode(QCompleter::PopupCompletion);
    input_->completer()->setCaseSensitivity(Qt::CaseInsensitive);
    add_ = new QPushButton(QStringLiteral("Add"));
    add_->setObjectName(QStringLiteral("addVia"));
    remove_ = new QPushButton(QStringLiteral("Remove"));
    remove_->setObjectName(QStringLiteral("removeVia"));
    remove_->setToolTip(QStringLiteral("Remove the selected via-points (the last one when none is selected)"));
    list_ = new QListWidget;
    list_->setObjectName(QStringLiteral("viaList"));
    list_->setAccessibleName(QStringLiteral("Via-points"));
    list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    list_->setMaximumHeight(3 * list_->fontMetrics().height() + 10);
    grid->addWidget(input_, 0, 0);
    grid->addWidget(add_, 0, 1);
    grid->addWidget(list_, 1, 0);
    grid->addWidget(remove_, 1, 1, Qt::AlignTop);
    grid->setColumnStretch(0, 1);
    connect(add_, &QPushButton::clicked, this, [this] { addVia(input_->currentText()); });
    connect(input_->lineEdit(), &QLineEdit::returnPressed, this, [this] { addVia(input_->currentText()); });
    connect(remove_, &QPushButton::clicked, this, &SeaRouteBox::removeSelectedVia);
    return row;
}

QWidget* SeaRouteBox::buildClosures()
{
    auto* area = new QWidget;
    auto* grid = new QGridLayout(area);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setVerticalSpacing(1);
    if (!passages_)
        return area;
    auto add = [&](const std::string& id, const std::string& name, const char* kind) {
        auto* check = new QCheckBox(shortName(name));
        check->setObjectName(QStringLiteral("closed-") + QString::fromStdString(id));
        check->setToolTip(QStringLiteral("%1 (%2, id \"%3\"): ticked, the route may not use it")
                              .arg(QString::fromStdString(name), QString::fromUtf8(kind), QString::fromStdString(id)));
        const int n = int(closures_.size());
        grid->addWidget(check, n / 2, n % 2);
        closures_.emplace_back(id, check);
        connect(check, &QCheckBox::toggled, this, [this] {
            refreshSummary();
            emit edited();
        });
    };
    for (const core::Canal& c : passages_->canals())
        add(c.id, c.name, "canal");
    for (const core::Strait& s : passages_->straits())
        add(s.id, s.name, "strait");
    return area;
}

bool SeaRouteBox::addVia(const QString& typed)
{
    const QString text = typed.trimmed();
    std::optional<core::Port> found;
    const int item = text.isEmpty() ? -1 : input_->findText(text, Qt::MatchFixedString);
    const QString code = item >= 0 ? input_->itemData(item, CodeRole).toString() : text;
    if (const core::PortEntry* e = ports_.byCode(code.toUpper().toStdString()))
        found = core::portOf(*e);
    else if (const core::NamedPoint* n = passages_ ? passages_->point(code.toLower().toStdString()) : nullptr)
        found = core::portOf(*n);
    else if (!text.isEmpty()) {
        const auto ports = ports_.search(text.toStdString(), 1);
        if (!ports.empty())
            found = core::portOf(*ports.front());
        else if (passages_)
            for (const core::NamedPoint& n : passages_->points())
                if (!found && QString::fromStdString(n.name).contains(text, Qt::CaseInsensitive))
                    found = core::portOf(n);
    }
    problem_->setVisible(!found);
    if (!found) {
        problem_->setText(text.isEmpty() ? QStringLiteral("Via: type a port, a UN/LOCODE or a point first")
                                         : QStringLiteral("Via: no port or named point \"%1\"; type part of a port's "
                                                          "name, its UN/LOCODE or a point such as cape-horn")
                                               .arg(text));
        return false;
    }
    via_.push_back(*found);
    input_->setCurrentIndex(-1);
    input_->clearEditText();
    refreshList();
    emit edited();
    return true;
}

void SeaRouteBox::removeSelectedVia()
{
    std::vector<int> rows;
    for (const QListWidgetItem* item : list_->selectedItems())
        rows.push_back(list_->row(item));
    if (rows.empty() && !via_.empty())
        rows.push_back(int(via_.size()) - 1);   // nothing selected: the last one
    std::sort(rows.rbegin(), rows.rend());
    for (int r : rows)
        via_.erase(via_.begin() + r);
    refreshList();
    if (!rows.empty())
        emit edited();
}

void SeaRouteBox::setSeaRoute(const std::vector<core::Port>& via, const std::vector<std::string>& closed)
{
    via_ = via;
    unknownClosed_.clear();
    for (auto& [id, check] : closures_) {
        const QSignalBlocker block(check);
        check->setChecked(std::find(closed.begin(), closed.end(), id) != closed.end());
    }
    for (const std::string& id : closed)
        if (!closure(id))
            unknownClosed_.push_back(id);
    problem_->setVisible(false);
    refreshList();
    if (!via.empty() || !closed.empty())
        setExpanded(true);
}

std::vector<std::string> SeaRouteBox::closed() const
{
    std::vector<std::string> ids;
    for (const auto& [id, check] : closures_)
        if (check->isChecked())
            ids.push_back(id);
    ids.insert(ids.end(), unknownClosed_.begin(), unknownClosed_.end());
    return ids;
}

QCheckBox* SeaRouteBox::closure(const std::string& id) const
{
    for (const auto& [known, check] : closures_)
        if (known == id)
            return check;
    return nullptr;
}

void SeaRouteBox::refreshList()
{
    list_->clear();
    for (std::size_t i = 0; i < via_.size(); ++i) {
        auto* item = new QListWidgetItem(QStringLiteral("%1. %2").arg(i + 1).arg(labelOf(via_[i])), list_);
        item->setToolTip(formatPosition(via_[i].position));
    }
    remove_->setEnabled(!via_.empty());
    refreshSummary();
}

QString SeaRouteBox::summary() const
{
    const std::size_t closedCount = closed().size();
    const QString via = via_.empty() ? QStringLiteral("Direct") : QStringLiteral("Via %1").arg(via_.size());
    const QString shut = closedCount == 0 ? QStringLiteral("nothing closed") : QStringLiteral("%1 closed").arg(closedCount);
    return via + QStringLiteral(" · ") + shut;
}

void SeaRouteBox::refreshSummary()
{
    toggle_->setText(summary());
}

bool SeaRouteBox::expanded() const
{
    return body_->isVisibleTo(this);
}

void SeaRouteBox::setExpanded(bool expanded)
{
    const QSignalBlocker block(toggle_);
    toggle_->setChecked(expanded);
    toggle_->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
    body_->setVisible(expanded);
}

} // namespace passage::ui
