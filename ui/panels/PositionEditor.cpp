#include "panels/PositionEditor.h"

#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>

#include <cmath>

namespace passage::ui {

/// A typed or loaded position this close to a port's approach point is that port.
constexpr double kSamePosition_deg = 0.005;

QString formatPosition(const core::LatLon& p, int decimals)
{
    const double lon = core::normaliseLongitude(p.lon_deg);
    return QStringLiteral("%1° %2  %3° %4")
        .arg(std::abs(p.lat_deg), 0, 'f', decimals)
        .arg(p.lat_deg >= 0 ? QLatin1Char('N') : QLatin1Char('S'))
        .arg(std::abs(lon), 0, 'f', decimals)
        .arg(lon >= 0 ? QLatin1Char('E') : QLatin1Char('W'));
}

namespace {

/// "Shanghai (CNSHA)": how a port is shown in the box and the completer.
QString portLabel(const core::PortEntry& e)
{
    return QStringLiteral("%1 (%2)").arg(QString::fromStdString(e.name), QString::fromStdString(e.locode));
}

/// The ports a typed text names: searched as typed, and if nothing matches,
/// without its last bracket, so that a whole label "Shanghai (CNSHA)" or a
/// half-typed one "Shanghai (CN" finds Shanghai while "Portland (Maine)"
/// still tells the two Portlands apart.
std::vector<const core::PortEntry*> portsNamedBy(const core::PortList& ports, const QString& text, std::size_t limit)
{
    auto found = ports.search(text.trimmed().toStdString(), limit);
    const qsizetype bracket = text.lastIndexOf(QStringLiteral(" ("));
    if (found.empty() && bracket > 0)
        found = ports.search(text.left(bracket).trimmed().toStdString(), limit);
    return found;
}

constexpr std::size_t kOfferedPorts = 30;

} // namespace

PositionEditor::PositionEditor(const QString& what, const core::PortList& ports, QWidget* parent)
    : QWidget(parent)
    , what_(what)
    , ports_(ports)
{
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    portBox_ = new QComboBox(this);
    portBox_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    portBox_->setMinimumContentsLength(10);
    portBox_->setAccessibleName(what + QStringLiteral(" port"));
    portBox_->setEditable(true);
    portBox_->setInsertPolicy(QComboBox::NoInsert);
    portBox_->setMaxVisibleItems(20);
    QStringList labels{QStringLiteral("Custom position")};
    labels.reserve(qsizetype(ports.entries().size()) + 1);
    for (const core::PortEntry& e : ports.entries())
        labels.push_back(portLabel(e));
    portBox_->addItems(labels);
    portBox_->lineEdit()->setPlaceholderText(QStringLiteral("Port name or UN/LOCODE"));
    portBox_->setToolTip(QStringLiteral("Type part of a port's name or its UN/LOCODE, e.g. \"shang\" or \"CNSHA\""));
    offered_ = new QStandardItemModel(this);
    completer_ = new QCompleter(offered_, this);
    completer_->setCompletionMode(QCompleter::UnfilteredPopupCompletion);
    completer_->setCaseSensitivity(Qt::CaseInsensitive);
    completer_->setMaxVisibleItems(12);
    portBox_->setCompleter(completer_);
    lat_ = new NumberField(what + QStringLiteral(" latitude"), QStringLiteral("° N"), -90.0, 90.0, 4, this);
    lon_ = new NumberField(what + QStringLiteral(" longitude"), QStringLiteral("° E"), -180.0, 180.0, 4, this);
    lat_->setCoordinateAxis(core::CoordinateAxis::Latitude);
    lon_->setCoordinateAxis(core::CoordinateAxis::Longitude);
    lat_->setMaximumWidth(112);
    lon_->setMaximumWidth(112);
    pick_ = new QToolButton(this);
    pick_->setText(QStringLiteral("Pick"));
    pick_->setCheckable(true);
    pick_->setToolTip(QStringLiteral("Click on the map to set the %1").arg(what.toLower()));
    grid->addWidget(portBox_, 0, 0, 1, 3);
    grid->addWidget(lat_, 1, 0);
    grid->addWidget(lon_, 1, 1);
    grid->addWidget(pick_, 1, 2);
    grid->setColumnStretch(2, 1);

    connect(portBox_, &QComboBox::activated, this, &PositionEditor::onPortChosen);
    connect(portBox_->lineEdit(), &QLineEdit::textEdited, this, &PositionEditor::offerPortsFor);
    connect(portBox_->lineEdit(), &QLineEdit::returnPressed, this, &PositionEditor::onPortTextEntered);
    connect(portBox_->lineEdit(), &QLineEdit::editingFinished, this, [this] {
        // Left with a half-typed name: show the port still chosen.
        if (portBox_->lineEdit()->text() != portBox_->currentText())
            portBox_->setEditText(portBox_->itemText(portBox_->currentIndex()));
    });
    connect(completer_, qOverload<const QModelIndex&>(&QCompleter::activated), this, [this](const QModelIndex& i) {
        const int index = comboIndexOf(ports_.byCode(i.data(Qt::UserRole).toString().toStdString()));
        if (index > 0 && index != portBox_->currentIndex()) {
            portBox_->setCurrentIndex(index);
            onPortChosen(index);
        }
    });
    connect(lat_, &QLineEdit::textEdited, this, &PositionEditor::onCoordinatesEdited);
    connect(lon_, &QLineEdit::textEdited, this, &PositionEditor::onCoordinatesEdited);
    connect(pick_, &QToolButton::toggled, this, [this](bool on) {
        if (on)
            emit pickRequested();
    });
}

void PositionEditor::setPort(const core::Port& port)
{
    const QSignalBlocker b(portBox_);
    lat_->setValue(port.position.lat_deg);
    lon_->setValue(core::normaliseLongitude(port.position.lon_deg));
    const int i = comboIndexOf(ports_.at(port.position, kSamePosition_deg));
    portBox_->setCurrentIndex(i);
    customName_ = i > 0 ? QString() : QString::fromStdString(port.name);
}

std::optional<core::Port> PositionEditor::port() const
{
    const auto lat = lat_->value();
    const auto lon = lon_->value();
    if (!lat || !lon)
        return std::nullopt;
    core::Port p;
    p.position = {*lat, *lon};
    const int i = portBox_->currentIndex();
    if (i > 0)
        p.name = ports_.entries()[std::size_t(i - 1)].name;
    else if (!customName_.isEmpty())
        p.name = customName_.toStdString();
    else
        p.name = formatPosition(p.position).toStdString();
    return p;
}

void PositionEditor::setPicked(const core::LatLon& position)
{
    lat_->setValue(std::round(position.lat_deg * 100.0) / 100.0);
    lon_->setValue(std::round(core::normaliseLongitude(position.lon_deg) * 100.0) / 100.0);
    customName_.clear();
    onCoordinatesEdited();
    setPickArmed(false);
}

void PositionEditor::setPickArmed(bool armed)
{
    const QSignalBlocker b(pick_);
    pick_->setChecked(armed);
}

bool PositionEditor::pickArmed() const
{
    return pick_->isChecked();
}

void PositionEditor::onPortChosen(int index)
{
    if (index > 0) {
        const core::PortEntry& e = ports_.entries()[std::size_t(index - 1)];
        lat_->setValue(e.approach.lat_deg);
        lon_->setValue(e.approach.lon_deg);
    }
    customName_.clear();
    emit edited();
}

void PositionEditor::onCoordinatesEdited()
{
    // Typed coordinates that no longer match the chosen port make it custom.
    const auto lat = lat_->value();
    const auto lon = lon_->value();
    const int i = (lat && lon) ? comboIndexOf(ports_.at({*lat, *lon}, kSamePosition_deg)) : 0;
    const QSignalBlocker b(portBox_);
    portBox_->setCurrentIndex(i);
    if (i == 0)
        customName_.clear();
    emit edited();
}

void PositionEditor::offerPortsFor(const QString& text)
{
    offered_->clear();
    for (const core::PortEntry* e : portsNamedBy(ports_, text, kOfferedPorts)) {
        auto* item = new QStandardItem(portLabel(*e));
        item->setData(QString::fromStdString(e->locode), Qt::UserRole);
        offered_->appendRow(item);
    }
}

int PositionEditor::comboIndexOf(const core::PortEntry* entry) const
{
    return entry ? int(entry - ports_.entries().data()) + 1 : 0;
}

int PositionEditor::portIndexForText(const QString& typed) const
{
    const QString text = typed.trimmed();
    if (text.isEmpty())
        return -1;
    if (const int exact = portBox_->findText(text, Qt::MatchFixedString); exact >= 0)
        return exact;
    if (const core::PortEntry* e = ports_.byCode(text.toStdString()))
        return comboIndexOf(e);
    const qsizetype open = text.lastIndexOf(QLatin1Char('('));
    if (open > 0 && text.endsWith(QLatin1Char(')'))) {
        if (const core::PortEntry* e = ports_.byCode(text.mid(open + 1, text.size() - open - 2).toStdString()))
            return comboIndexOf(e);
    }
    const auto found = portsNamedBy(ports_, text, 1);
    return found.empty() ? -1 : comboIndexOf(found.front());
}

void PositionEditor::onPortTextEntered()
{
    const int index = portIndexForText(portBox_->lineEdit()->text());
    if (index > 0 && index != portBox_->currentIndex()) {
        portBox_->setCurrentIndex(index);
        onPortChosen(index);
    } else {
        portBox_->setEditText(portBox_->itemText(portBox_->currentIndex()));
    }
}

} // namespace passage::ui
