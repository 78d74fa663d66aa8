#pragma once

#include "app/export/FrameSink.h"

#include <QImage>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

namespace twh::exporter {

/// A thread that feeds frames to a sink in order while the caller renders the next ones:
/// a queue of at most `capacity` frames (push blocks while it is full). The first error
/// of the sink stops the worker; push then returns false at once. The sink must outlive
/// the worker.
class EncodeWorker {
public:
  EncodeWorker(FrameSink& sink, std::size_t capacity);
  /// Stops the thread, dropping frames not yet written.
  ~EncodeWorker();
  EncodeWorker(const EncodeWorker&) = delete;
  EncodeWorker& operator=(const EncodeWorker&) = delete;

  /// Queues a frame; false when the worker has failed (see finish()).
  bool push(QImage frame);
  /// Writes what is queued, stops the thread and returns the sink's first error, if any.
  Result<Done> finish();
  /// Seconds the thread spent in the sink.
  double busySeconds() const { return busy_; }

private:
  void run();

  FrameSink& sink_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<QImage> queue_;
  bool closing_ = false;
  bool dropping_ = false;
  std::optional<Error> error_;
  double busy_ = 0.0;
  std::thread thread_;
};

} // namespace twh::exporter
