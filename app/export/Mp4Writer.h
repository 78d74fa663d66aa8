#pragma once

#include "app/export/ExportSettings.h"
#include "app/export/FrameSink.h"
#include "core/io/AtomicFile.h"

#include <filesystem>
#include <memory>
#include <optional>

struct AVCodecContext;
struct AVFormatContext;
struct AVFrame;
struct AVPacket;
struct AVStream;
struct AVAudioFifo;
struct SwrContext;

namespace twh::exporter {

/// The encoding of an MP4: frame size and rate, video codec and quality.
struct Mp4Format {
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  VideoCodec codec = VideoCodec::H264;
  int crf = 20;
};

/// Encodes frames to an MP4 with FFmpeg's libraries: H.264 (libx264, yuv420p, CRF, BT.601 matrix)
/// or MPEG-4 part 2, plus the clip's audio as AAC interleaved with the video in sync (after
/// video frame k, audio up to (k + 1) / fps has been sent), `+faststart`. The file is
/// written beside the target under a temporary name and renamed by finish().
class Mp4Writer final : public FrameSink {
public:
  /// Opens the encoders and the temporary file. `audio` is the clip's sound, already cut to
  /// the exported range (none: no audio stream). Fails naming the path when it cannot be
  /// written, or the codec when it will not open.
  static Result<std::unique_ptr<Mp4Writer>>
  open(const std::filesystem::path& path, const Mp4Format& format, std::optional<Audio> audio);
  ~Mp4Writer() override;

  Result<Done> write(const QImage& frame) override;
  Result<Done> finish() override;
  std::string description() const override { return description_; }

private:
  Mp4Writer(const std::filesystem::path& path, AtomicFile file);
  Result<Done> openVideo(const Mp4Format& format);
  Result<Done> openAudio();
  Result<Done> encode(AVCodecContext* codec, AVStream* stream, AVFrame* frame);
  Result<Done> convertAudio(const float* samples, int count);
  /// Sends the clip's audio up to `sample` to the encoder; `last` flushes what is buffered.
  Result<Done> sendAudioUntil(std::size_t sample, bool last);
  Error failure(const std::string& what, int code) const;

  std::filesystem::path path_;
  std::optional<AtomicFile> file_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* video_ = nullptr;
  AVStream* videoStream_ = nullptr;
  AVFrame* picture_ = nullptr;
  AVCodecContext* audioCodec_ = nullptr;
  AVStream* audioStream_ = nullptr;
  AVFrame* sound_ = nullptr;
  SwrContext* resampler_ = nullptr;
  AVAudioFifo* fifo_ = nullptr;
  AVPacket* packet_ = nullptr;
  std::optional<Audio> audio_;
  std::size_t audioSent_ = 0;
  long long audioPts_ = 0;
  long long frames_ = 0;
  double fps_ = 30.0;
  bool headerWritten_ = false;
  std::string description_;
};

} // namespace twh::exporter
