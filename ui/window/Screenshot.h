#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace passage::ui {

struct ScreenshotOptions {
    QString output;              ///< PNG to write
    QString voyagePath;          ///< empty: the built-in paper case
    QSize size{1600, 1000};
    bool optimise = false;
    bool mapOnly = false;
    /// Files opened as if dropped on the window (forecasts, routes), after the voyage.
    QStringList files;
    /// The time shown on the time bar, hours after departure.
    std::optional<double> time_h;
    /// The results panel's chart shown: false the rpm chart, true the fuel
    /// against arrival-time curve.
    bool etaChart = false;
};

/// `passage --screenshot`: builds the real window (or only its map) off
/// screen, optimises when asked, and writes a PNG, through the same code as
/// the window. Returns the exit status: 0 written, 2 bad input (voyage,
/// size), 3 optimisation failed, 1 the file could not be written; `message`
/// says what happened.
int takeScreenshot(const ScreenshotOptions& options, QString* message);

/// "1600x1000" → size; an invalid size when malformed or out of 200…8000.
QSize parseSize(const QString& text);

} // namespace passage::ui
