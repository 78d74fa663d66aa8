#include "app/studio/take/BackgroundJob.h"

#include <QPromise>
#include <QtConcurrent/QtConcurrentRun>

namespace twh::studio {

void JobControl::setProgress(int percent, const QString& stage) {
  promise_.setProgressValueAndText(percent, stage);
}

bool JobControl::cancelled() const {
  return promise_.isCanceled();
}

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
  cancel();
  waitForFinished();
}

void BackgroundJob::start(const QString& title, std::function<void(JobControl&)> work,
                          std::function<void()> done) {
  if (watcher_) {
    // The old job may be inside a call it cannot leave early (reading a file): let it
    // finish in the background and drop its result.
    watcher_->disconnect(this);
    watcher_->cancel();
    connect(watcher_, &QFutureWatcher<void>::finished, watcher_, &QObject::deleteLater);
    if (watcher_->isFinished()) watcher_->deleteLater();
  }
  title_ = title;
  auto* watcher = new QFutureWatcher<void>(this);
  watcher_ = watcher;
  connect(watcher, &QFutureWatcher<void>::progressValueChanged, this,
          [this, watcher](int value) { emit progress(value, watcher->progressText()); });
  connect(watcher, &QFutureWatcher<void>::finished, this, [this, watcher, done] {
    const bool cancelled = watcher->isCanceled();
    watcher_ = nullptr;
    watcher->deleteLater();
    if (!cancelled && done) done();
    emit finished(cancelled);
  });
  emit started(title);
  watcher->setFuture(QtConcurrent::run([work = std::move(work)](QPromise<void>& promise) {
    promise.setProgressRange(0, 100);
    JobControl control(promise);
    work(control);
  }));
}

void BackgroundJob::waitForFinished() {
  if (watcher_) watcher_->waitForFinished();
}

void BackgroundJob::cancel() {
  if (watcher_) watcher_->cancel();
}

} // namespace twh::studio
