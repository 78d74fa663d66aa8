#pragma once

#include "core/Error.h"

#include <QImage>
#include <string>

namespace twh::exporter {

/// Where rendered frames go, in order: an MP4 encoder or a PNG sequence. Nothing is visible
/// at the destination until finish() succeeds; a sink destroyed before that removes what
/// it wrote (a cancelled or failed export leaves nothing).
class FrameSink {
public:
  virtual ~FrameSink() = default;
  /// Takes the next frame (Format_RGBX8888 at the size the sink was opened with).
  virtual Result<Done> write(const QImage& frame) = 0;
  /// Flushes, writes any trailer and moves the result into place.
  virtual Result<Done> finish() = 0;
  /// What is being written, for reports: "H.264 (libx264) + AAC", "PNG sequence".
  virtual std::string description() const = 0;
};

} // namespace twh::exporter
