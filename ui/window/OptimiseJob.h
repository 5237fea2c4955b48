#pragma once

#include "plan/Planner.h"
#include "voyage/Voyage.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <vector>

namespace passage::ui {

/// What one optimisation produced. Errors come back as values, never as
/// exceptions across threads.
struct OptimiseOutcome {
    std::shared_ptr<const core::Planner> planner;  ///< the run's prepared passage (environment, grid)
    std::shared_ptr<const core::Plan> plan;        ///< null on error or cancel
    QString error;                                 ///< why it failed, empty on success
    bool cancelled = false;
    double elapsed_s = 0.0;
    bool ok() const { return plan && error.isEmpty() && !cancelled; }
};

/// What the evaluation of an imported route produced; errors as values.
struct EvaluationOutcome {
    std::shared_ptr<const core::StrategyResult> result;  ///< null on error
    QString label;   ///< "imported: <file name>"
    QString path;
    QString error;   ///< why it failed, empty on success
    double elapsed_s = 0.0;
    bool ok() const { return result && error.isEmpty(); }
};

/// Prepares the voyage's passage (core::PreparedPassage) and solves it on a
/// worker thread. The GUI hands over a Voyage (copied; the worker never sees
/// a widget), gets progress through a signal, and may cancel: the progress
/// callback then returns false and the preparation or the solve stops at
/// its next check.
///
/// Cancel is immediate for the window: the run is detached at once (its
/// result will be discarded) and finished() reports it cancelled, so the
/// user can change the voyage and start again without waiting for the
/// solver to reach its next check. workerStopped() tells when the worker
/// really returned, and how long after Cancel.
class OptimiseJob : public QObject {
    Q_OBJECT
public:
    explicit OptimiseJob(QObject* parent = nullptr);
    ~OptimiseJob() override;

    /// Starts a run; false (and nothing started) when one is running.
    bool start(const core::Voyage& voyage);
    void cancel();
    /// A run the window is waiting for.
    bool isRunning() const { return current_ != nullptr; }
    /// Any worker still busy, including cancelled runs winding down.
    bool workerBusy() const;
    /// Blocks until the current run has finished (for the headless screenshot).
    void waitForFinished();
    const OptimiseOutcome& lastOutcome() const { return last_; }

    /// Evaluates an imported track on a worker: least fuel along it within
    /// the voyage's time limit (core::evaluateRoute, variable rpm). One at a
    /// time, beside any optimisation; false (nothing started) when one runs.
    bool startEvaluation(const core::Voyage& voyage, std::vector<core::LatLon> track, const QString& label,
                         const QString& path);
    bool isEvaluating() const { return evaluation_ != nullptr; }
    /// Cancel → worker returned, for the last cancelled run; seconds.
    double lastWorkerCancelLatency_s() const { return workerCancelLatency_s_; }

signals:
    void started();
    void progress(double fraction, const QString& what);
    void finished(const passage::ui::OptimiseOutcome& outcome);
    void workerStopped(double cancelLatency_s);
    void evaluationFinished(const passage::ui::EvaluationOutcome& outcome);

private:
    struct Shared {
        std::atomic<bool> cancel{false};
        std::atomic<long long> cancelRequested_ns{0};
    };
    using Watcher = QFutureWatcher<OptimiseOutcome>;
    void onRunDone(Watcher* watcher, const std::shared_ptr<Shared>& shared);

    // Not a child of the job: findChildren<Watcher*>() would match it too,
    // as every QFutureWatcher<T> shares one meta-object.
    QFutureWatcher<EvaluationOutcome>* evaluation_ = nullptr;
    Watcher* current_ = nullptr;
    std::shared_ptr<Shared> currentShared_;
    OptimiseOutcome last_;
    /// The last successful run's passage, for the next run to reuse.
    core::PreparedPassagePtr lastPassage_;
    double workerCancelLatency_s_ = 0.0;
};

} // namespace passage::ui
