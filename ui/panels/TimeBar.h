#pragma once

#include <QLabel>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <QWidget>

#include <cstdint>
#include <optional>

namespace passage::ui {

/// The time shown on the map, under it: a slider over the voyage (hours
/// after departure, in quarter hours), a play button that steps through it,
/// and the time as a label ("T+36.0 h · 2026-06-02 12:00 UTC" when the
/// departure is known). Moving it moves the weather fields and the ships.
class TimeBar : public QWidget {
    Q_OBJECT
public:
    explicit TimeBar(QWidget* parent = nullptr);

    /// The span the slider covers, hours after departure (at least 1 h).
    void setSpan_h(double span_h);
    double span_h() const { return slider_->maximum() / double(kStepsPerHour); }
    /// The departure as POSIX seconds, for the label; nothing shows only T+.
    void setDeparture(std::optional<std::int64_t> departure_utc);
    /// Whether the weather varies in time: a steady field says so.
    void setTimeDependent(bool timeDependent);

    double time_h() const { return slider_->value() / double(kStepsPerHour); }
    /// Moves the slider (rounded to the nearest quarter hour, clamped to the span).
    void setTime_h(double time_h);

    QSlider* slider() const { return slider_; }
    QToolButton* playButton() const { return play_; }
    QLabel* label() const { return label_; }
    bool playing() const { return timer_.isActive(); }

    /// Quarter hours: fine enough for a marker to move smoothly at 20 kn.
    static constexpr int kStepsPerHour = 4;
    /// Play advances this many hours per tick (every 120 ms).
    static constexpr double kPlayStep_h = 1.0;

signals:
    void timeChanged(double time_h);

private:
    void updateLabel();
    void togglePlay();

    QSlider* slider_;
    QToolButton* play_;
    QLabel* label_;
    QTimer timer_;
    std::optional<std::int64_t> departure_;
    bool timeDependent_ = false;
};

} // namespace passage::ui
