#pragma once

#include "plan/Planner.h"
#include "voyage/Voyage.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace passage::ui {

/// What one optimisation produced. Errors come back as values, never as
/// exceptions across threads.
struct OptimiseOutcome {
    std::shared_ptr<const core::Planner> planner;  ///< environment and grid of the run
    std::shared_ptr<const core::Plan> plan;        ///< null on error or cancel
    QString error;                                 ///< why it failed, empty on success
    bool cancelled = false;
    double elapsed_s = 0.0;
    /// From Cancel to the worker's return, seconds (0 when not cancelled).
    double cancelLatency_s = 0.0;
    bool ok() const { return plan && error.isEmpty() && !cancelled; }
};

/// Runs core's Planner on a worker thread. The GUI hands over a Voyage
/// (copied; the worker never sees a widget), gets progress through a
/// signal, and may cancel: the planner's progress callback then returns
/// false and the solve stops at its next check.
class OptimiseJob : public QObject {
    Q_OBJECT
public:
    explicit OptimiseJob(QObject* parent = nullptr);
    ~OptimiseJob() override;

    /// Starts a run; false (and nothing started) when one is running.
    bool start(const core::Voyage& voyage);
    void cancel();
    bool isRunning() const { return watcher_.isRunning(); }
    /// Blocks until the running job has finished (for the headless screenshot).
    void waitForFinished();
    const OptimiseOutcome& lastOutcome() const { return last_; }

signals:
    void started();
    void progress(double fraction, const QString& what);
    void finished(const passage::ui::OptimiseOutcome& outcome);

private:
    void onDone();

    struct Shared {
        std::atomic<bool> cancel{false};
        std::atomic<long long> cancelRequested_ns{0};
    };
    QFutureWatcher<OptimiseOutcome> watcher_;
    std::shared_ptr<Shared> shared_;
    OptimiseOutcome last_;
    bool delivered_ = true;
};

} // namespace passage::ui
