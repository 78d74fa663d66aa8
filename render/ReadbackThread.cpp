#include "render/ReadbackThread.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QThread>
#include <algorithm>

namespace twh::render {

/// What the thread creates in its context.
struct ReadbackThread::Gl {
  QOpenGLExtraFunctions* functions = nullptr;
  unsigned readFramebuffer = 0; ///< the frame's texture is attached here to be read
};

Result<std::unique_ptr<ReadbackThread>> ReadbackThread::create(QOpenGLContext& drawing, bool fxaa) {
  std::unique_ptr<ReadbackThread> out(new ReadbackThread);
  out->fxaa_ = fxaa;
  out->context_ = std::make_unique<QOpenGLContext>();
  out->context_->setFormat(drawing.format());
  out->context_->setShareContext(&drawing);
  if (!out->context_->create() || !out->context_->shareContext())
    return Error{"", 0, "could not create a second OpenGL context sharing the first's objects"};
  out->surface_ = std::make_unique<QOffscreenSurface>();
  out->surface_->setFormat(out->context_->format());
  out->surface_->create();
  if (!out->surface_->isValid())
    return Error{"", 0, "could not create an offscreen surface for the read-back thread"};
  QThread* owner = QThread::currentThread();
  ReadbackThread* self = out.get();
  out->thread_.reset(QThread::create([self, owner] {
    self->run();
    // Handed back so that the context is destroyed where it was made.
    self->context_->moveToThread(owner);
  }));
  out->context_->moveToThread(out->thread_.get());
  out->thread_->start();
  if (auto started = out->started_.get_future().get(); !started) return started.error();
  return out;
}

ReadbackThread::~ReadbackThread() {
  if (!thread_) return;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_->wait();
}

std::future<Result<QImage>> ReadbackThread::finish(Frame frame) {
  Job job{std::move(frame), {}};
  std::future<Result<QImage>> image = job.image.get_future();
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
  return image;
}

void ReadbackThread::run() {
  if (!context_->makeCurrent(surface_.get())) {
    started_.set_value(Error{"", 0, "could not make the read-back thread's context current"});
    return;
  }
  Gl gl;
  gl.functions = context_->extraFunctions();
  gl.functions->glGenFramebuffers(1, &gl.readFramebuffer);
  started_.set_value(Done{});
  for (;;) {
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
    if (jobs_.empty()) break;
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    job.image.set_value(readBack(gl, job.frame));
  }
  gl.functions->glDeleteFramebuffers(1, &gl.readFramebuffer);
  context_->doneCurrent();
}

Result<QImage> ReadbackThread::readBack(Gl& gl, const Frame& frame) {
  QOpenGLExtraFunctions& f = *gl.functions;
  // The drawing context flushed the fence: waiting on it here holds this thread only.
  const GLenum waited = f.glClientWaitSync(frame.drawn, 0, GL_TIMEOUT_IGNORED);
  f.glDeleteSync(frame.drawn);
  if (waited == GL_WAIT_FAILED) return Error{"", 0, "waiting for a frame's drawing failed"};
  f.glBindFramebuffer(GL_FRAMEBUFFER, gl.readFramebuffer);
  f.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, frame.texture, 0);
  if (f.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return Error{"", 0, "the frame's picture cannot be read back (incomplete framebuffer)"};
  // Every pass leaves alpha at 1, so the RGBA bytes are a ready Format_RGBX8888 image,
  // bottom row first until it is mirrored. RGBA is the texture's own order: Mesa copies it, where
  // BGRA would cost a conversion pass.
  QImage image(frame.width, frame.height, QImage::Format_RGBX8888);
  f.glPixelStorei(GL_PACK_ALIGNMENT, 4);
  f.glReadPixels(0, 0, frame.width, frame.height, GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
  f.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (fxaa_) smoother_.apply(image, frame.smooth);
  image.mirror();
  return image;
}

} // namespace twh::render
