#pragma once

#include "app/export/ExportSettings.h"

#include <atomic>
#include <functional>
#include <string>

namespace twh::render {
class OffscreenRenderer;
}

namespace twh::exporter {

/// How the caller follows and stops an export: `progress` is called on the exporting
/// thread after each frame is rendered (frames done, frames in all); setting `*cancel`
/// from any thread stops the export before its next frame. Both may be left empty.
struct ExportControl {
  std::function<void(std::size_t done, std::size_t total)> progress;
  const std::atomic<bool>* cancel = nullptr;
};

/// What an export did, with where its time went.
struct ExportSummary {
  std::filesystem::path output; ///< the MP4 or the PNG folder
  std::string encoding;         ///< e.g. "H.264 (libx264) + AAC"
  ClipRange range;
  double wallSeconds = 0.0;
  double renderSeconds = 0.0; ///< drawing, read-back and burn-in, on the calling thread
  double encodeSeconds = 0.0; ///< colour conversion, encoding and writing, on the worker
};

/// The text of the error an export returns when it was cancelled.
inline constexpr const char* kExportCancelled = "the export was cancelled";

/// Renders the clip frame by frame with `renderer` and encodes it on a worker thread, so
/// that frame n + 1 is drawn and read back while frame n encodes. Validates first
/// (validateExport); the audio is cut sample-accurately to [from, from + frames / fps) and
/// padded with silence where the WAV is shorter. Runs on the calling thread, which must be
/// the one `renderer` was created on (any thread: the studio calls it from a worker). On
/// error or cancel, nothing is left at the output.
Result<ExportSummary> exportClip(const ExportInput& input, const ExportSettings& settings,
                                 render::OffscreenRenderer& renderer,
                                 const ExportControl& control = {});

} // namespace twh::exporter
