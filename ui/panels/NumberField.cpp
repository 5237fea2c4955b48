#include "panels/NumberField.h"

#include <QLocale>

#include <cmath>

namespace passage::ui {

NumberField::NumberField(QString what, QString unit, double min, double max, int decimals, QWidget* parent)
    : QLineEdit(parent)
    , what_(std::move(what))
    , unit_(std::move(unit))
    , min_(min)
    , max_(max)
    , decimals_(decimals)
{
    setAlignment(Qt::AlignRight);
    setAccessibleName(what_);
    setToolTip(QStringLiteral("%1, %2 to %3 %4").arg(what_).arg(min_).arg(max_).arg(unit_));
    setMaximumWidth(110);
    connect(this, &QLineEdit::textEdited, this, [this] { setError(problem()); });
}

void NumberField::setCoordinateAxis(core::CoordinateAxis axis)
{
    axis_ = axis;
    setToolTip(QStringLiteral("%1, e.g. %2").arg(what_, axis == core::CoordinateAxis::Latitude
                                                             ? QStringLiteral("34.80° N, 34°48′ N or 34.8")
                                                             : QStringLiteral("146.17° W, 146°10.2′ W or -146.17")));
}

void NumberField::setValue(double value)
{
    setText(axis_ ? QString::fromStdString(core::formatCoordinate(value, *axis_, decimals_))
                  : QLocale::c().toString(value, 'f', decimals_));
    setError(QString());
}

std::optional<double> NumberField::parse(const QString& t, QString* why) const
{
    if (axis_) {
        std::string reason;
        const std::optional<double> v = core::parseCoordinate(t.toStdString(), *axis_, &reason);
        if (!v && why)
            *why = QString::fromStdString(reason);
        return v;
    }
    bool ok = false;
    const double v = QLocale::c().toDouble(t, &ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

void NumberField::setOptionalValue(std::optional<double> value)
{
    if (value)
        setValue(*value);
    else {
        clear();
        setError(QString());
    }
}

QString NumberField::problem() const
{
    const QString t = text().trimmed();
    if (t.isEmpty() && optional_)
        return {};
    const QString range = QStringLiteral("%1 to %2%3").arg(min_).arg(max_).arg(unit_.isEmpty() ? QString()
                                                                                               : QLatin1Char(' ') + unit_);
    if (t.isEmpty())
        return QStringLiteral("%1 is empty; expected a number from %2").arg(what_, range);
    QString why;
    const std::optional<double> parsed = parse(t, &why);
    if (!parsed)
        return why.isEmpty() ? QStringLiteral("%1: \"%2\" is not a number; expected %3").arg(what_, t, range)
                             : QStringLiteral("%1: %2").arg(what_, why);
    const double v = *parsed;
    if (decimals_ == 0 && std::floor(v) != v)
        return QStringLiteral("%1: %2 is not a whole number").arg(what_, t);
    if (v < min_ || v > max_)
        return QStringLiteral("%1: %2 is outside %3").arg(what_, t, range);
    return {};
}

std::optional<double> NumberField::value() const
{
    if (!problem().isEmpty() || text().trimmed().isEmpty())
        return std::nullopt;
    return parse(text().trimmed(), nullptr);
}

void NumberField::setError(const QString& message)
{
    error_ = message;
    if (message.isEmpty()) {
        setStyleSheet(QString());
        if (axis_)
            setCoordinateAxis(*axis_);
        else
            setToolTip(QStringLiteral("%1, %2 to %3 %4").arg(what_).arg(min_).arg(max_).arg(unit_));
    } else {
        setStyleSheet(QStringLiteral("QLineEdit { background: #ffd9d9; border: 1px solid #c00000; }"));
        setToolTip(message);
    }
}

} // namespace passage::ui
