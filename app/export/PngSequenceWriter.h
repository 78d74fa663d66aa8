#pragma once

#include "app/export/FrameSink.h"
#include "core/audio/Audio.h"

#include <filesystem>
#include <memory>
#include <optional>

namespace twh::exporter {

/// Writes frames as DIR/frame_000000.png, frame_000001.png, ... and the clip's audio as
/// DIR/audio.wav (16-bit PCM), into a temporary folder beside DIR that finish() renames to
/// DIR; the folder is removed when the sink is destroyed unfinished.
class PngSequenceWriter final : public FrameSink {
public:
  /// Refuses a DIR that already exists (nothing is overwritten) or whose parent cannot
  /// be written.
  static Result<std::unique_ptr<PngSequenceWriter>> open(const std::filesystem::path& dir,
                                                         std::optional<Audio> audio);
  ~PngSequenceWriter() override;

  Result<Done> write(const QImage& frame) override;
  Result<Done> finish() override;
  std::string description() const override { return "PNG sequence"; }

private:
  PngSequenceWriter() = default;

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::optional<Audio> audio_;
  std::size_t frames_ = 0;
  bool finished_ = false;
};

} // namespace twh::exporter
