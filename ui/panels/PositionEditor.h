#pragma once

#include "panels/NumberField.h"
#include "panels/PortList.h"
#include "voyage/Voyage.h"

#include <QComboBox>
#include <QToolButton>
#include <QWidget>

#include <optional>

namespace passage::ui {

/// Departure or arrival: a port from the list, or typed coordinates, or a
/// click on the map (the pick button arms it; the window delivers the click).
class PositionEditor : public QWidget {
    Q_OBJECT
public:
    PositionEditor(const QString& what, const PortList& ports, QWidget* parent = nullptr);

    void setPort(const core::Port& port);
    /// The port as typed; nothing when a coordinate is invalid (the field is then marked).
    std::optional<core::Port> port() const;
    /// Sets the position from the map (the name becomes the coordinates).
    void setPicked(const core::LatLon& position);
    void setPickArmed(bool armed);
    bool pickArmed() const;

    NumberField* latitudeField() const { return lat_; }
    NumberField* longitudeField() const { return lon_; }
    QComboBox* portBox() const { return portBox_; }

signals:
    void edited();
    void pickRequested();

private:
    void onPortChosen(int index);
    void onCoordinatesEdited();

    QString what_;
    const PortList& ports_;
    QComboBox* portBox_;
    NumberField* lat_;
    NumberField* lon_;
    QToolButton* pick_;
    QString customName_;
};

/// "34.80° N 140.20° E".
QString formatPosition(const core::LatLon& p, int decimals = 2);

} // namespace passage::ui
