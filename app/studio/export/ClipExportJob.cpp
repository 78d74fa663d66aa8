#include "app/studio/export/ClipExportJob.h"

#include "app/export/ClipExporter.h"
#include "render/OffscreenRenderer.h"

#include <QOpenGLContext>
#include <QThread>
#include <algorithm>
#include <cstring>

namespace twh::studio {

exporter::ExportInput exportInputFor(const LoadedTake& take, const std::vector<ModelMotion>& models,
                                     std::optional<AnnotationDocument> annotations) {
  exporter::ExportInput input;
  input.annotations = std::move(annotations);
  input.takeName = take.files.name.empty() ? take.files.bvh.stem().string() : take.files.name;
  input.take = take.motion;
  input.roles = take.roles;
  input.floor = take.floor;
  if (take.audio) input.audio = *take.audio;
  const std::size_t channels = take.motion.skeleton.channelCount;
  for (const ModelMotion& model : models) {
    if (!model.motion || model.motion->skeleton.names != take.motion.skeleton.names) continue;
    Motion spliced = take.motion;
    const std::size_t first = std::min(model.firstFrame, spliced.frameCount);
    const std::size_t count = std::min(model.motion->frameCount, spliced.frameCount - first);
    if (count > 0)
      std::memcpy(spliced.frame(first).data(), model.motion->frame(0).data(),
                  count * channels * sizeof(double));
    input.models.push_back({model.label, std::move(spliced)});
  }
  return input;
}

ClipExportJob::ClipExportJob(QObject* parent) : QObject(parent) {}

ClipExportJob::~ClipExportJob() {
  cancel();
  waitForFinished();
  delete thread_;
}

bool ClipExportJob::start(std::shared_ptr<const LoadedTake> take, std::vector<ModelMotion> models,
                          std::optional<AnnotationDocument> annotations,
                          exporter::ExportSettings settings) {
  if (thread_ || !take) return false;
  const QString output = QString::fromStdString(settings.out.string());
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto outcome = std::make_shared<Outcome>();
  // The destructor joins the thread, so `this` outlives it.
  thread_ = QThread::create([this, cancel = cancel_, outcome, take = std::move(take),
                             models = std::move(models), annotations = std::move(annotations),
                             settings = std::move(settings)] {
    if (!QOpenGLContext::supportsThreadedOpenGL()) {
      outcome->error = QObject::tr("this display cannot render OpenGL on a second thread");
      return;
    }
    auto renderer = render::OffscreenRenderer::create(settings.samples, settings.fxaa);
    if (!renderer) {
      outcome->error = QString::fromStdString(renderer.error().text());
      return;
    }
    const exporter::ExportInput input = exportInputFor(*take, models, annotations);
    exporter::ExportControl control;
    control.cancel = cancel.get();
    control.progress = [this](std::size_t done, std::size_t total) {
      QMetaObject::invokeMethod(
          this, [this, done, total] { emit progress(int(done), int(total)); },
          Qt::QueuedConnection);
    };
    auto summary = exporter::exportClip(input, settings, **renderer, control);
    if (summary) return;
    if (cancel->load())
      outcome->cancelled = true;
    else
      outcome->error = QString::fromStdString(summary.error().text());
  });
  connect(thread_, &QThread::finished, this, [this, outcome, output] {
    thread_->deleteLater();
    thread_ = nullptr;
    emit finished(output, outcome->error, outcome->cancelled);
  });
  thread_->start();
  return true;
}

void ClipExportJob::waitForFinished() {
  if (thread_) thread_->wait();
}

void ClipExportJob::cancel() {
  if (cancel_) cancel_->store(true);
}

} // namespace twh::studio
