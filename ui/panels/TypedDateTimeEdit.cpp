#include "panels/TypedDateTimeEdit.h"

#include <QRegularExpression>
#include <QTimeZone>

namespace passage::ui {

TypedDateTimeEdit::TypedDateTimeEdit(QWidget* parent)
    : QDateTimeEdit(parent)
{
    setTimeSpec(Qt::UTC);
    setDisplayFormat(QStringLiteral("yyyy-MM-dd HH:mm"));
    setKeyboardTracking(false);
}

std::optional<QDateTime> TypedDateTimeEdit::parseTyped(const QString& typed)
{
    QString text = typed.trimmed();
    if (text.endsWith(QLatin1Char('Z'), Qt::CaseInsensitive))
        text.chop(1);
    text.replace(QLatin1Char('T'), QLatin1Char(' '));
    for (const char* format : {"yyyy-MM-dd HH:mm", "yyyy-MM-dd HH:mm:ss", "yyyy-MM-dd H:mm", "yyyy-MM-dd"}) {
        QDateTime t = QDateTime::fromString(text.trimmed(), QString::fromLatin1(format));
        if (t.isValid()) {
            t.setTimeZone(QTimeZone::utc());
            return t;
        }
    }
    return std::nullopt;
}

QValidator::State TypedDateTimeEdit::validate(QString& input, int& pos) const
{
    if (parseTyped(input))
        return QValidator::Acceptable;
    // Digits and the separators of a date being typed: let it be finished.
    static const QRegularExpression partial(QStringLiteral("^[0-9 :\\-TZtz]*$"));
    if (partial.match(input).hasMatch())
        return QValidator::Intermediate;
    return QDateTimeEdit::validate(input, pos);
}

QDateTime TypedDateTimeEdit::dateTimeFromText(const QString& text) const
{
    if (const std::optional<QDateTime> t = parseTyped(text))
        return *t;
    return QDateTimeEdit::dateTimeFromText(text);
}

} // namespace passage::ui
