#include "map/MapRenderJob.h"

#include "map/MapRenderer.h"

#include <QElapsedTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace passage::ui {

MapRenderJob::MapRenderJob(QObject* parent)
    : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<Result>::finished, this, &MapRenderJob::onDone);
}

MapRenderJob::~MapRenderJob()
{
    queued_.reset();
    cancel();
    watcher_.waitForFinished();
}

void MapRenderJob::start(const MapScene& scene)
{
    if (watcher_.isRunning()) {
        queued_ = scene;
        cancel();
        return;
    }
    launch(scene);
}

void MapRenderJob::launch(const MapScene& scene)
{
    delivered_ = false;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    auto flag = cancel_;
    watcher_.setFuture(QtConcurrent::run([scene, flag]() {
        QElapsedTimer timer;
        timer.start();
        Result r;
        r.image = MapRenderer::render(scene, flag.get());
        r.viewport = scene.viewport;
        r.elapsed_ms = timer.nsecsElapsed() / 1e6;
        return r;
    }));
}

void MapRenderJob::onDone()
{
    // waitForFinished() may already have handled this future before the
    // watcher's own signal arrives.
    if (delivered_ || !watcher_.isFinished())
        return;
    delivered_ = true;
    const Result r = watcher_.future().result();
    if (queued_) {
        const MapScene next = *queued_;
        queued_.reset();
        launch(next);
    }
    if (!r.image.isNull())
        emit finished(r.image, r.viewport, r.elapsed_ms);
}

void MapRenderJob::cancel()
{
    if (cancel_)
        cancel_->store(true);
}

bool MapRenderJob::isActive() const
{
    return (cancel_ && !delivered_) || queued_.has_value();
}

void MapRenderJob::waitForFinished()
{
    while (isActive()) {
        watcher_.waitForFinished();
        onDone();
    }
}

} // namespace passage::ui
