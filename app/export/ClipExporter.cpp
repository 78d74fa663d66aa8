#include "app/export/ClipExporter.h"

#include "app/export/BurnIn.h"
#include "app/export/ClipScenes.h"
#include "app/export/EncodeWorker.h"
#include "app/export/Mp4Writer.h"
#include "app/export/PngSequenceWriter.h"
#include "render/OffscreenRenderer.h"

#include <chrono>
#include <cmath>

namespace twh::exporter {
namespace {

/// Frames in flight between rendering and encoding: enough to absorb uneven frame times.
constexpr std::size_t kQueuedFrames = 3;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The take's audio over the clip's range, exactly round(duration * rate) samples from
/// round(from * rate), silence where the recording ends first.
std::optional<Audio> clipAudio(const ExportInput& input, const ClipRange& range) {
  if (!input.audio || input.audio->sampleRate <= 0) return std::nullopt;
  const Audio& audio = *input.audio;
  Audio cut = audio.slice(range.from, range.from + range.durationSeconds());
  const auto first = std::llround(range.from * audio.sampleRate);
  const auto last = std::llround((range.from + range.durationSeconds()) * audio.sampleRate);
  cut.samples.resize(std::size_t(last - first), 0.0f);
  return cut;
}

Result<std::unique_ptr<FrameSink>> openSink(const ExportSettings& settings,
                                            std::optional<Audio> audio) {
  if (!settings.pngDir.empty()) {
    auto sink = PngSequenceWriter::open(settings.pngDir, std::move(audio));
    if (!sink) return sink.error();
    return std::unique_ptr<FrameSink>(std::move(sink.value()));
  }
  auto sink = Mp4Writer::open(
      settings.out, {settings.width, settings.height, settings.fps, settings.codec, settings.crf},
      std::move(audio));
  if (!sink) return sink.error();
  return std::unique_ptr<FrameSink>(std::move(sink.value()));
}

} // namespace

Result<ExportSummary> exportClip(const ExportInput& input, const ExportSettings& settings,
                                 render::OffscreenRenderer& renderer,
                                 const ExportControl& control) {
  const auto start = Clock::now();
  auto range = validateExport(input, settings);
  if (!range) return range.error();
  auto clip = ClipScenes::build(input, settings, *range);
  if (!clip) return clip.error();
  auto sink = openSink(settings, clipAudio(input, *range));
  if (!sink) return sink.error();

  ExportSummary summary;
  summary.output = settings.pngDir.empty() ? settings.out : settings.pngDir;
  summary.encoding = sink.value()->description();
  summary.range = *range;
  EncodeWorker worker(*sink.value(), kQueuedFrames);
  std::vector<render::Scene> scenes;
  std::vector<render::FrameView> views;
  // Frame i is submitted before frame i - 1 is read back, so that Mesa rasterises one frame
  // while this thread prepares and draws the next.
  const struct DiscardOnReturn {
    render::OffscreenRenderer& renderer;
    ~DiscardOnReturn() { renderer.discardInFlight(); }
  } discard{renderer};
  std::size_t collected = 0;
  auto collectOne = [&]() -> Result<bool> {
    const auto collectStart = Clock::now();
    auto image = renderer.collect();
    if (!image) return image.error();
    const double seconds = range->timeOf(collected);
    const std::vector<std::string> lines = settings.burnInAnnotations && input.annotations
                                               ? annotationLines(*input.annotations, seconds)
                                               : std::vector<std::string>{};
    if (clip->burnInBand() > 0) {
      paintBurnInBand(image.value(), clip->burnInBand(), input.takeName, seconds, lines);
    } else {
      if (settings.burnIn) paintBurnIn(image.value(), input.takeName, seconds);
      paintAnnotationBurnIn(image.value(), lines);
    }
    summary.renderSeconds += secondsSince(collectStart);
    ++collected;
    if (!worker.push(std::move(image.value()))) return false;
    if (control.progress) control.progress(collected, range->frames);
    return true;
  };
  bool encoding = true;
  for (std::size_t i = 0; i < range->frames && encoding; ++i) {
    if (control.cancel && control.cancel->load()) return Error{"", 0, kExportCancelled};
    if (renderer.inFlight() == render::OffscreenRenderer::kInFlight) {
      auto pushed = collectOne();
      if (!pushed) return pushed.error();
      encoding = pushed.value();
    }
    const auto frameStart = Clock::now();
    clip->frame(i, scenes, views);
    if (auto submitted = renderer.submit(scenes, views, settings.width, settings.height);
        !submitted)
      return submitted.error();
    summary.renderSeconds += secondsSince(frameStart);
  }
  while (encoding && renderer.inFlight() > 0) {
    auto pushed = collectOne();
    if (!pushed) return pushed.error();
    encoding = pushed.value();
  }
  if (auto encoded = worker.finish(); !encoded) return encoded.error();
  summary.encodeSeconds = worker.busySeconds();
  if (control.cancel && control.cancel->load()) return Error{"", 0, kExportCancelled};
  if (auto finished = sink.value()->finish(); !finished) return finished.error();
  summary.wallSeconds = secondsSince(start);
  return summary;
}

} // namespace twh::exporter
