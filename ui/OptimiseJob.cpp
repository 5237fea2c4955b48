#include "OptimiseJob.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QPointer>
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
    connect(&watcher_, &QFutureWatcher<OptimiseOutcome>::finished, this, &OptimiseJob::onDone);
}

OptimiseJob::~OptimiseJob()
{
    cancel();
    watcher_.waitForFinished();
}

bool OptimiseJob::start(const core::Voyage& voyage)
{
    if (watcher_.isRunning())
        return false;
    shared_ = std::make_shared<Shared>();
    delivered_ = false;
    auto shared = shared_;
    QPointer<OptimiseJob> self(this);
    watcher_.setFuture(QtConcurrent::run([voyage, shared, self]() {
        OptimiseOutcome out;
        QElapsedTimer timer;
        timer.start();
        // Progress goes to the GUI thread as a queued call; the callback's
        // return value is how Cancel reaches the solver.
        auto report = [shared, self](double fraction, const std::string& what) {
            const QString text = QString::fromStdString(what);
            QMetaObject::invokeMethod(
                self.data(),
                [self, fraction, text] {
                    if (self)
                        emit self->progress(fraction, text);
                },
                Qt::QueuedConnection);
            return !shared->cancel.load();
        };
        try {
            auto planner = std::make_shared<const core::Planner>(voyage);
            out.planner = planner;
            if (!shared->cancel.load()) {
                auto plan = std::make_shared<core::Plan>(planner->run(report));
                out.cancelled = plan->cancelled || shared->cancel.load();
                if (!out.cancelled)
                    out.plan = std::move(plan);
            } else {
                out.cancelled = true;
            }
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        } catch (...) {
            out.error = QStringLiteral("the planner failed with an unknown error");
        }
        if (shared->cancel.load()) {
            out.cancelled = true;
            out.plan.reset();
            out.cancelLatency_s = (steadyNow_ns() - shared->cancelRequested_ns.load()) / 1e9;
        }
        out.elapsed_s = timer.nsecsElapsed() / 1e9;
        return out;
    }));
    emit started();
    return true;
}

void OptimiseJob::cancel()
{
    if (!shared_ || !watcher_.isRunning() || shared_->cancel.load())
        return;
    shared_->cancelRequested_ns.store(steadyNow_ns());
    shared_->cancel.store(true);
}

void OptimiseJob::waitForFinished()
{
    watcher_.waitForFinished();
    onDone();
}

void OptimiseJob::onDone()
{
    if (delivered_ || !watcher_.isFinished())
        return;
    delivered_ = true;
    last_ = watcher_.future().result();
    emit finished(last_);
}

} // namespace passage::ui
