#include "panels/TimeBar.h"

#include "map/MapLegend.h"

#include <QHBoxLayout>
#include <QStyle>

#include <algorithm>
#include <cmath>

namespace passage::ui {

TimeBar::TimeBar(QWidget* parent)
    : QWidget(parent)
    , slider_(new QSlider(Qt::Horizontal, this))
    , play_(new QToolButton(this))
    , label_(new QLabel(this))
{
    setObjectName(QStringLiteral("timeBar"));
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(6, 2, 6, 2);
    play_->setObjectName(QStringLiteral("timePlay"));
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    play_->setToolTip(QStringLiteral("Play the voyage: step the time shown by %1 h").arg(kPlayStep_h));
    slider_->setObjectName(QStringLiteral("timeSlider"));
    slider_->setAccessibleName(QStringLiteral("Time after departure"));
    slider_->setRange(0, 240 * kStepsPerHour);
    slider_->setSingleStep(kStepsPerHour / 2);      // arrow keys: half an hour
    slider_->setPageStep(6 * kStepsPerHour);        // page keys: six hours
    slider_->setTickPosition(QSlider::TicksBelow);
    slider_->setTickInterval(24 * kStepsPerHour);   // a tick a day
    label_->setObjectName(QStringLiteral("timeLabel"));
    label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance(QStringLiteral("T+240.0 h · 2026-06-10 12:00 UTC · steady field")));
    row->addWidget(new QLabel(QStringLiteral("Time shown"), this));
    row->addWidget(play_);
    row->addWidget(slider_, 1);
    row->addWidget(label_);
    timer_.setInterval(120);
    connect(&timer_, &QTimer::timeout, this, [this] {
        const double next = time_h() + kPlayStep_h;
        if (next > span_h() + 1e-9) {
            togglePlay();
            return;
        }
        setTime_h(next);
    });
    connect(play_, &QToolButton::clicked, this, &TimeBar::togglePlay);
    connect(slider_, &QSlider::valueChanged, this, [this] {
        updateLabel();
        emit timeChanged(time_h());
    });
    updateLabel();
}

void TimeBar::setSpan_h(double span_h)
{
    const int steps = std::max(kStepsPerHour, int(std::ceil(span_h * kStepsPerHour - 1e-9)));
    if (steps != slider_->maximum())
        slider_->setMaximum(steps);   // clamps the value, which then signals
}

void TimeBar::setDeparture(std::optional<std::int64_t> departure_utc)
{
    departure_ = departure_utc;
    updateLabel();
}

void TimeBar::setTimeDependent(bool timeDependent)
{
    timeDependent_ = timeDependent;
    updateLabel();
}

void TimeBar::setTime_h(double time_h)
{
    slider_->setValue(std::clamp(int(std::lround(time_h * kStepsPerHour)), 0, slider_->maximum()));
}

void TimeBar::updateLabel()
{
    QString text = MapLegend::timeShown(time_h(), departure_);
    if (!timeDependent_)
        text += QStringLiteral(" · steady field");
    label_->setText(text);
}

void TimeBar::togglePlay()
{
    if (timer_.isActive()) {
        timer_.stop();
    } else {
        if (time_h() >= span_h() - 1e-9)
            setTime_h(0.0);
        timer_.start();
    }
    play_->setIcon(style()->standardIcon(timer_.isActive() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

} // namespace passage::ui
