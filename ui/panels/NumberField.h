#pragma once

#include "util/CoordinateText.h"

#include <QLineEdit>
#include <QString>

#include <optional>

namespace passage::ui {

/// A line edit for one number with its unit and allowed range. It accepts
/// any text, so a wrong value stays visible and is marked at the field (red,
/// with the reason as tooltip) instead of being silently corrected.
class NumberField : public QLineEdit {
    Q_OBJECT
public:
    NumberField(QString what, QString unit, double min, double max, int decimals, QWidget* parent = nullptr);

    /// Makes the field a latitude or longitude: shown with its hemisphere
    /// ("146.17° W") and read as a chart writes it (core::parseCoordinate:
    /// "146°10.2′ W", "146.17 W", "-146.17").
    void setCoordinateAxis(core::CoordinateAxis axis);
    void setValue(double value);
    /// An optional field may be left empty: then value() is nothing and
    /// there is no problem (a limit that is not set).
    void setOptional(bool optional) { optional_ = optional; }
    /// Sets the value, or empties the field for nothing.
    void setOptionalValue(std::optional<double> value);
    /// The number, or nothing when the text is not a number in range.
    std::optional<double> value() const;
    /// Why the current text is not acceptable; empty when it is.
    QString problem() const;

    /// Marks the field as wrong (or clears the mark with an empty message).
    void setError(const QString& message);
    bool hasError() const { return !error_.isEmpty(); }

    const QString& what() const { return what_; }
    const QString& unit() const { return unit_; }
    bool isInteger() const { return decimals_ == 0; }

private:
    QString what_;
    QString unit_;
    double min_;
    double max_;
    int decimals_;
    QString error_;
    bool optional_ = false;
    std::optional<core::CoordinateAxis> axis_;
    /// The number the text names (plain, or a coordinate), or why not.
    std::optional<double> parse(const QString& text, QString* why) const;
};

} // namespace passage::ui
