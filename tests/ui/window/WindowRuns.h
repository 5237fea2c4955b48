#pragma once
// Runs in the window that the window tests wait for.

#include "window/MainWindow.h"

#include <QSignalSpy>

namespace passage::ui::test {

/// Starts an optimisation as the menu does and waits for it; the signal's ok flag.
inline bool optimiseAndWait(MainWindow& w, int timeout_ms)
{
    QSignalSpy done(&w, &MainWindow::optimisationFinished);
    if (!w.startOptimisation())
        return false;
    if (done.isEmpty() && !done.wait(timeout_ms))
        return false;
    return done.first().first().toBool();
}

} // namespace passage::ui::test
