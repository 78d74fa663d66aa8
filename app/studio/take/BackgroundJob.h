#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <functional>

template <class T> class QPromise;

namespace twh::studio {

/// What a job's work function sees: progress reports and the cancel request.
class JobControl {
public:
  explicit JobControl(QPromise<void>& promise) : promise_(promise) {}
  /// Percent in [0, 100] and the current stage.
  void setProgress(int percent, const QString& stage);
  bool cancelled() const;

private:
  QPromise<void>& promise_;
};

/// Runs one piece of work at a time on Qt's thread pool, reporting progress to the GUI
/// thread. `done` runs on the GUI thread after the work, unless the job was cancelled;
/// starting a job while one runs cancels the running one (its `done` never runs).
class BackgroundJob : public QObject {
  Q_OBJECT

public:
  explicit BackgroundJob(QObject* parent = nullptr);
  ~BackgroundJob() override;

  void start(const QString& title, std::function<void(JobControl&)> work,
             std::function<void()> done);
  /// From start() until `done` ran (or the cancelled job stopped).
  bool isRunning() const { return watcher_ != nullptr; }
  QString title() const { return title_; }
  /// Blocks until the running job (if any) returns; for tests and shutdown.
  void waitForFinished();

public slots:
  void cancel();

signals:
  void started(const QString& title);
  void progress(int percent, const QString& stage);
  /// After `done` ran, or after a cancelled job stopped.
  void finished(bool cancelled);

private:
  QFutureWatcher<void>* watcher_ = nullptr; ///< the current job's; older ones delete themselves
  QString title_;
};

} // namespace twh::studio
