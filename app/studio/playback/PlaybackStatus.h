#pragma once

#include <QWidget>
#include <cstdint>

class QLabel;
class QProgressBar;
class QToolButton;

namespace twh::studio {

/// The status bar's permanent part: the running job with its progress and a cancel
/// button (hidden when idle), the audio mode, speed, time, frame and frame rate.
class PlaybackStatus : public QWidget {
  Q_OBJECT

public:
  explicit PlaybackStatus(QWidget* parent = nullptr);

  void setTime(double seconds, double durationSeconds);
  void setFrame(std::int64_t frame, std::int64_t frameCount);
  void setFps(double fps);
  void setSpeed(double speed, int direction);
  void setAudioMode(const QString& text, const QString& tooltip);
  void showJob(const QString& title);
  void setJobProgress(int percent, const QString& stage);
  void hideJob();

  QString timeText() const;
  QString frameText() const;
  QString audioText() const;
  bool jobVisible() const;

signals:
  void cancelRequested();

private:
  QLabel* job_;
  QProgressBar* progress_;
  QToolButton* cancel_;
  QLabel* audio_;
  QLabel* speed_;
  QLabel* time_;
  QLabel* frame_;
  QLabel* fps_;
};

} // namespace twh::studio
