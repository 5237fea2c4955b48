#pragma once

#include "map/MapScene.h"

#include <QFutureWatcher>
#include <QImage>
#include <QObject>

#include <atomic>
#include <memory>
#include <optional>

namespace passage::ui {

/// Renders a MapScene into a QImage on a worker thread (as
/// QgsMapRendererJob does). One render runs at a time; a newer request
/// cancels the running one and replaces any waiting one, so panning never
/// queues up stale pictures.
class MapRenderJob : public QObject {
    Q_OBJECT
public:
    explicit MapRenderJob(QObject* parent = nullptr);
    ~MapRenderJob() override;

    /// Starts rendering `scene` (copied), or queues it behind the running job.
    void start(const MapScene& scene);
    void cancel();
    bool isActive() const;
    /// Blocks until nothing is running or queued (for exports and tests).
    void waitForFinished();

signals:
    /// A finished picture and the viewport it was drawn for.
    void finished(const QImage& image, const passage::ui::MapViewport& viewport, double elapsed_ms);

private:
    struct Result {
        QImage image;
        MapViewport viewport;
        double elapsed_ms = 0.0;
    };
    void launch(const MapScene& scene);
    void onDone();

    QFutureWatcher<Result> watcher_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::optional<MapScene> queued_;
    bool delivered_ = true;
};

} // namespace passage::ui
