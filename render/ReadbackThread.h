#pragma once

#include "core/Error.h"
#include "render/CpuFxaa.h"
#include "render/FxaaRegion.h"

#include <QImage>
#include <condition_variable>
#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <qopengl.h>
#include <vector>

class QOffscreenSurface;
class QOpenGLContext;
class QThread;

namespace twh::render {

/// Finishes drawn frames on a thread and OpenGL context of its own (sharing the drawing
/// context's textures): waits for a frame's drawing, reads the pixels back and smooths its
/// characters' regions with FXAA (CpuFxaa). On llvmpipe, sampling or reading a picture just drawn
/// makes the thread that asks wait for its rasterisation (~11 ms a frame of the 2x2 grid);
/// here that wait no longer keeps the drawing thread from posing and drawing the next frame.
class ReadbackThread {
public:
  /// Starts the thread with a context sharing `drawing`'s objects; call from the thread
  /// `drawing` lives in, with it not current.
  static Result<std::unique_ptr<ReadbackThread>> create(QOpenGLContext& drawing, bool fxaa);
  ~ReadbackThread();
  ReadbackThread(const ReadbackThread&) = delete;
  ReadbackThread& operator=(const ReadbackThread&) = delete;

  /// A frame to finish: the picture is `texture` (RGBA, width x height), complete once
  /// `drawn` is signalled (a fence of the drawing context, flushed; deleted here).
  struct Frame {
    unsigned texture = 0;
    int width = 0, height = 0;
    GLsync drawn = nullptr;
    std::vector<FxaaRegion> smooth; ///< ignored without FXAA
  };
  /// Queues the frame; the image (Format_RGBX8888, top row first) arrives through the
  /// future once the pixels are read. Frames finish in the order given.
  std::future<Result<QImage>> finish(Frame frame);

private:
  struct Job {
    Frame frame;
    std::promise<Result<QImage>> image;
  };
  struct Gl;
  ReadbackThread() = default;
  void run();
  Result<QImage> readBack(Gl& gl, const Frame& frame);

  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<QOffscreenSurface> surface_;
  bool fxaa_ = false;
  std::unique_ptr<QThread> thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  bool stopping_ = false;
  std::promise<Result<Done>> started_;
  CpuFxaa smoother_; ///< used on the thread only
};

} // namespace twh::render
