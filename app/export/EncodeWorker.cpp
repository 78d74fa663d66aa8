#include "app/export/EncodeWorker.h"

#include <algorithm>
#include <chrono>

namespace twh::exporter {

EncodeWorker::EncodeWorker(FrameSink& sink, std::size_t capacity)
    : sink_(sink), capacity_(std::max<std::size_t>(capacity, 1)), thread_([this] { run(); }) {}

EncodeWorker::~EncodeWorker() {
  {
    std::lock_guard lock(mutex_);
    closing_ = dropping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool EncodeWorker::push(QImage frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
  if (error_) return false;
  queue_.push_back(std::move(frame));
  changed_.notify_all();
  return true;
}

Result<Done> EncodeWorker::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (error_) return *error_;
  return Done{};
}

void EncodeWorker::run() {
  while (true) {
    QImage frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (dropping_ || queue_.empty()) return;
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    const auto start = std::chrono::steady_clock::now();
    auto written = sink_.write(frame);
    busy_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!written) {
      std::lock_guard lock(mutex_);
      error_ = written.error();
      changed_.notify_all();
      return;
    }
  }
}

} // namespace twh::exporter
