#include "render/ReadbackThread.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QThread>
#include <algorithm>

namespace twh::render {

/// What the thread creates in its context.
struct ReadbackThread::Gl {
  QOpenGLExtraFunctions* functions = nullptr;
  FxaaPass fxaa;
  unsigned readFramebuffer = 0; ///< the frame's texture is attached here to be read
  std::unique_ptr<QOpenGLFramebufferObject> smoothed;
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
  if (fxaa_)
    if (auto ready = gl.fxaa.initialize(*gl.functions); !ready) {
      context_->doneCurrent();
      started_.set_value(ready.error());
      return;
    }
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
  gl.fxaa.release();
  gl.smoothed.reset();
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
  // bottom row first: the whole picture, then the smoothed regions over it. RGBA is the
  // texture's own order: Mesa copies it, where BGRA would cost a conversion pass.
  QImage image(frame.width, frame.height, QImage::Format_RGBX8888);
  f.glPixelStorei(GL_PACK_ALIGNMENT, 4);
  f.glReadPixels(0, 0, frame.width, frame.height, GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
  const bool smoothing =
      fxaa_ && std::any_of(frame.smooth.begin(), frame.smooth.end(), [](const auto& region) {
        return region.width > 0 && region.height > 0;
      });
  if (smoothing) {
    if (!gl.smoothed || gl.smoothed->size() != QSize(frame.width, frame.height)) {
      QOpenGLFramebufferObjectFormat colourOnly;
      colourOnly.setInternalTextureFormat(GL_RGBA8);
      gl.smoothed =
          std::make_unique<QOpenGLFramebufferObject>(frame.width, frame.height, colourOnly);
      if (!gl.smoothed->isValid()) return Error{"", 0, "could not create the FXAA framebuffer"};
    }
    // Only the regions of `smoothed` are drawn and read back, over the picture.
    gl.smoothed->bind();
    gl.fxaa.apply(frame.texture, frame.width, frame.height, frame.smooth);
    f.glPixelStorei(GL_PACK_ROW_LENGTH, frame.width);
    for (const FxaaPass::Region& region : frame.smooth)
      if (region.width > 0 && region.height > 0)
        f.glReadPixels(
            region.x, region.y, region.width, region.height, GL_RGBA, GL_UNSIGNED_BYTE,
            image.bits() +
                (std::size_t(region.y) * std::size_t(frame.width) + std::size_t(region.x)) * 4);
    f.glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  }
  f.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

} // namespace twh::render
