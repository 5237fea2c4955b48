#include "panels/PositionEditor.h"

#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>

#include <cmath>

namespace passage::ui {

QString formatPosition(const core::LatLon& p, int decimals)
{
    const double lon = core::normaliseLongitude(p.lon_deg);
    return QStringLiteral("%1° %2  %3° %4")
        .arg(std::abs(p.lat_deg), 0, 'f', decimals)
        .arg(p.lat_deg >= 0 ? QLatin1Char('N') : QLatin1Char('S'))
        .arg(std::abs(lon), 0, 'f', decimals)
        .arg(lon >= 0 ? QLatin1Char('E') : QLatin1Char('W'));
}

PositionEditor::PositionEditor(const QString& what, const PortList& ports, QWidget* parent)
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
    portBox_->addItem(QStringLiteral("Custom position"));
    for (const PortList::Entry& e : ports.entries())
        portBox_->addItem(e.country.isEmpty() ? e.name : QStringLiteral("%1 (%2)").arg(e.name, e.country));
    lat_ = new NumberField(what + QStringLiteral(" latitude"), QStringLiteral("° N"), -90.0, 90.0, 4, this);
    lon_ = new NumberField(what + QStringLiteral(" longitude"), QStringLiteral("° E"), -180.0, 180.0, 4, this);
    lat_->setMaximumWidth(86);
    lon_->setMaximumWidth(86);
    pick_ = new QToolButton(this);
    pick_->setText(QStringLiteral("Pick"));
    pick_->setCheckable(true);
    pick_->setToolTip(QStringLiteral("Click on the map to set the %1").arg(what.toLower()));
    grid->addWidget(portBox_, 0, 0, 1, 5);
    grid->addWidget(lat_, 1, 0);
    grid->addWidget(new QLabel(QStringLiteral("° N"), this), 1, 1);
    grid->addWidget(lon_, 1, 2);
    grid->addWidget(new QLabel(QStringLiteral("° E"), this), 1, 3);
    grid->addWidget(pick_, 1, 4);
    grid->setColumnStretch(4, 1);

    connect(portBox_, &QComboBox::activated, this, &PositionEditor::onPortChosen);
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
    const int i = ports_.indexAt(port.position);
    portBox_->setCurrentIndex(i >= 0 ? i + 1 : 0);
    customName_ = i >= 0 ? QString() : QString::fromStdString(port.name);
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
        p.name = ports_.entries()[std::size_t(i - 1)].name.toStdString();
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
        const PortList::Entry& e = ports_.entries()[std::size_t(index - 1)];
        lat_->setValue(e.position.lat_deg);
        lon_->setValue(e.position.lon_deg);
    }
    customName_.clear();
    emit edited();
}

void PositionEditor::onCoordinatesEdited()
{
    // Typed coordinates that no longer match the chosen port make it custom.
    const auto lat = lat_->value();
    const auto lon = lon_->value();
    const int i = (lat && lon) ? ports_.indexAt({*lat, *lon}) : -1;
    const QSignalBlocker b(portBox_);
    portBox_->setCurrentIndex(i >= 0 ? i + 1 : 0);
    if (i < 0)
        customName_.clear();
    emit edited();
}

} // namespace passage::ui
