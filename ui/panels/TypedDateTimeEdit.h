#pragma once

#include <QDateTimeEdit>

#include <optional>

namespace passage::ui {

/// A UTC date and time field that takes a whole date typed over it
/// ("2019-11-07 06:00", "2019-11-07T06:00Z", "2019-11-07"), not only one
/// section at a time: QDateTimeEdit refuses the first keystroke of a
/// retyped text, so a date typed over a selected one was lost. The arrow
/// keys and the calendar step it as before; the text is taken on Enter or
/// when the field loses focus.
class TypedDateTimeEdit : public QDateTimeEdit {
    Q_OBJECT
public:
    explicit TypedDateTimeEdit(QWidget* parent = nullptr);

    /// The UTC time a typed text names, or nothing.
    static std::optional<QDateTime> parseTyped(const QString& text);

protected:
    QValidator::State validate(QString& input, int& pos) const override;
    QDateTime dateTimeFromText(const QString& text) const override;
};

} // namespace passage::ui
