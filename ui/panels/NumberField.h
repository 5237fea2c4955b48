#pragma once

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
};

} // namespace passage::ui
