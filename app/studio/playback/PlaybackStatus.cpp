#include "app/studio/playback/PlaybackStatus.h"

#include "app/studio/timeline/TimeFormat.h"

#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace twh::studio {

namespace {

QLabel* monoLabel(QWidget* parent, const QString& widest) {
  auto* label = new QLabel(parent);
  label->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  label->setMinimumWidth(label->fontMetrics().horizontalAdvance(widest) + 8);
  label->setAlignment(Qt::AlignCenter);
  return label;
}

} // namespace

PlaybackStatus::PlaybackStatus(QWidget* parent)
    : QWidget(parent), job_(new QLabel(this)), progress_(new QProgressBar(this)),
      cancel_(new QToolButton(this)), audio_(new QLabel(this)), speed_(monoLabel(this, "-2.00x")),
      time_(monoLabel(this, "00:00.000 / 00:00.000")),
      frame_(monoLabel(this, "frame 000000 / 000000")), fps_(monoLabel(this, "000 fps")) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(10);
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(160);
  progress_->setMaximumHeight(14);
  progress_->setTextVisible(false);
  cancel_->setText(tr("Cancel"));
  cancel_->setAutoRaise(true);
  connect(cancel_, &QToolButton::clicked, this, &PlaybackStatus::cancelRequested);
  for (QWidget* w : {static_cast<QWidget*>(job_), static_cast<QWidget*>(progress_),
                     static_cast<QWidget*>(cancel_), static_cast<QWidget*>(audio_),
                     static_cast<QWidget*>(speed_), static_cast<QWidget*>(time_),
                     static_cast<QWidget*>(frame_), static_cast<QWidget*>(fps_)})
    layout->addWidget(w);
  hideJob();
  setTime(0, 0);
  setFrame(0, 0);
  setFps(0);
  setSpeed(1.0, 1);
}

void PlaybackStatus::setTime(double seconds, double durationSeconds) {
  time_->setText(QString::fromStdString(formatTime(seconds) + " / " + formatTime(durationSeconds)));
}

void PlaybackStatus::setFrame(std::int64_t frame, std::int64_t frameCount) {
  frame_->setText(tr("frame %1 / %2").arg(frame).arg(frameCount));
}

void PlaybackStatus::setFps(double fps) {
  fps_->setText(tr("%1 fps").arg(fps, 0, 'g', 4));
}

void PlaybackStatus::setSpeed(double speed, int direction) {
  speed_->setText(QStringLiteral("%1%2x").arg(direction < 0 ? "-" : "").arg(speed, 0, 'g', 3));
}

void PlaybackStatus::setAudioMode(const QString& text, const QString& tooltip) {
  audio_->setText(text);
  audio_->setToolTip(tooltip);
}

void PlaybackStatus::showJob(const QString& title) {
  job_->setText(title);
  progress_->setValue(0);
  job_->show();
  progress_->show();
  cancel_->show();
}

void PlaybackStatus::setJobProgress(int percent, const QString& stage) {
  progress_->setValue(percent);
  if (!stage.isEmpty()) job_->setText(stage);
}

void PlaybackStatus::hideJob() {
  job_->hide();
  progress_->hide();
  cancel_->hide();
}

QString PlaybackStatus::timeText() const {
  return time_->text();
}
QString PlaybackStatus::frameText() const {
  return frame_->text();
}
QString PlaybackStatus::audioText() const {
  return audio_->text();
}
bool PlaybackStatus::jobVisible() const {
  return !progress_->isHidden();
}

} // namespace twh::studio
