#include "OptimiseJob.h"

#include "plan/RouteEvaluation.h"
#include "plan/TrackAtSea.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QPointer>
#include <QVariant>
#include <QtConcurrent/QtConcurrentRun>

#include <chrono>
#include <exception>

namespace passage::ui {

namespace {

long long steadyNow_ns()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

OptimiseJob::OptimiseJob(QObject* parent)
    : QObject(parent)
{
}

OptimiseJob::~OptimiseJob()
{
    cancel();
    if (evaluation_) {
        evaluation_->disconnect(this);
        evaluation_->waitForFinished();
        delete evaluation_;
        evaluation_ = nullptr;
    }
    // Detached runs still hold the planner; let them return before we go.
    for (Watcher* w : findChildren<Watcher*>()) {
        w->disconnect(this);
        w->waitForFinished();
    }
}

bool OptimiseJob::workerBusy() const
{
    for (Watcher* w : findChildren<Watcher*>())
        if (w->isRunning())
            return true;
    return false;
}

bool OptimiseJob::start(const core::Voyage& voyage)
{
    if (current_)
        return false;
    auto shared = std::make_shared<Shared>();
    QPointer<OptimiseJob> self(this);
    auto* watcher = new Watcher(this);
    connect(watcher, &Watcher::finished, this, [this, watcher, shared] { onRunDone(watcher, shared); });
    current_ = watcher;
    currentShared_ = shared;
    watcher->setFuture(QtConcurrent::run([voyage, shared, self, previous = lastPassage_]() {
        OptimiseOutcome out;
        QElapsedTimer timer;
        timer.start();
        // Progress goes to the GUI thread as a queued call; the callback's
        // return value is how Cancel reaches the solver.
        auto report = [shared, self](double fraction, const std::string& what) {
            const QString text = QString::fromStdString(what);
            QMetaObject::invokeMethod(
                self.data(),
                [self, shared, fraction, text] {
                    if (self && !shared->cancel.load())
                        emit self->progress(fraction, text);
                },
                Qt::QueuedConnection);
            return !shared->cancel.load();
        };
        try {
            // The passage is prepared here, on the worker, with the same
            // progress and cancel as the solve: reading forecast files and
            // checking every leg against the coast take a while. A voyage
            // changed only in departure, time limit or strategies reuses
            // the last run's.
            if (const core::PreparedPassagePtr passage = core::PreparedPassage::reuseOrPrepare(voyage, previous, report)) {
                out.planner = std::make_shared<const core::Planner>(passage);
                auto plan = std::make_shared<core::Plan>(passage->solve(voyage.strategies, voyage.timeLimit_h, report));
                if (!plan->cancelled)
                    out.plan = std::move(plan);
            }
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        } catch (...) {
            out.error = QStringLiteral("the planner failed with an unknown error");
        }
        if (shared->cancel.load()) {
            out.cancelled = true;
            out.plan.reset();
        }
        out.elapsed_s = timer.nsecsElapsed() / 1e9;
        return out;
    }));
    emit started();
    return true;
}

bool OptimiseJob::startEvaluation(const core::Voyage& voyage, std::vector<core::LatLon> track, const QString& label,
                                  const QString& path)
{
    if (evaluation_)
        return false;
    auto* watcher = new QFutureWatcher<EvaluationOutcome>;
    evaluation_ = watcher;
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
        const EvaluationOutcome out = watcher->future().result();
        evaluation_ = nullptr;
        watcher->deleteLater();
        emit evaluationFinished(out);
    });
    watcher->setFuture(QtConcurrent::run([voyage, track = std::move(track), label, path]() {
        EvaluationOutcome out;
        out.label = label;
        out.path = path;
        QElapsedTimer timer;
        timer.start();
        try {
            // As passage-cli evaluate: a route over land is refused, not
            // costed (here, on the worker: loading the land takes ~0.1 s).
            core::requireTrackAtSea(voyage, track, "route file '" + path.toStdString() + "'");
            const core::EnvironmentPtr env = core::makeEnvironment(voyage);
            auto r = std::make_shared<core::StrategyResult>(core::evaluateRoute(voyage, track, core::Strategy::VariableRpm, env));
            r->importedName = label.toStdString();
            out.result = std::move(r);
        } catch (const std::exception& e) {
            const QString why = QString::fromStdString(e.what());
            out.error = why.contains(path) ? why : QStringLiteral("%1: %2").arg(path, why);
        } catch (...) {
            out.error = QStringLiteral("%1: the evaluation failed with an unknown error").arg(path);
        }
        out.elapsed_s = timer.nsecsElapsed() / 1e9;
        return out;
    }));
    return true;
}

void OptimiseJob::cancel()
{
    if (!current_)
        return;
    currentShared_->cancelRequested_ns.store(steadyNow_ns());
    currentShared_->cancel.store(true);
    // Detach: the window is free at once; onRunDone of this watcher will
    // only report when the worker really stopped.
    current_ = nullptr;
    currentShared_.reset();
    last_ = OptimiseOutcome{};
    last_.cancelled = true;
    emit finished(last_);
}

void OptimiseJob::waitForFinished()
{
    if (!current_)
        return;
    Watcher* w = current_;
    w->waitForFinished();
    onRunDone(w, currentShared_);
}

void OptimiseJob::onRunDone(Watcher* watcher, const std::shared_ptr<Shared>& shared)
{
    if (watcher->property("delivered").toBool())
        return;
    watcher->setProperty("delivered", true);
    const OptimiseOutcome out = watcher->future().result();
    watcher->deleteLater();
    if (shared->cancel.load()) {
        workerCancelLatency_s_ = (steadyNow_ns() - shared->cancelRequested_ns.load()) / 1e9;
        emit workerStopped(workerCancelLatency_s_);
        return;
    }
    if (watcher != current_)
        return;
    current_ = nullptr;
    currentShared_.reset();
    last_ = out;
    if (out.ok())
        lastPassage_ = out.planner->passage();
    emit finished(last_);
}

} // namespace passage::ui
