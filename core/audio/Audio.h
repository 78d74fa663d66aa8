#pragma once

#include "core/Error.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

namespace twh {

/// Mono audio as float samples in [-1, 1] at the file's own rate.
struct Audio {
  int sampleRate = 0;
  int sourceChannels = 1; ///< channels in the file, averaged into `samples`
  std::vector<float> samples;

  double durationSeconds() const {
    return sampleRate > 0 ? double(samples.size()) / sampleRate : 0.0;
  }
  /// Samples [round(start*rate), round(end*rate)), clamped to the audio.
  Audio slice(double startSeconds, double endSeconds) const;
};

/// Streaming reader over any file libsndfile opens (WAV, FLAC, OGG, ...), mixing channels
/// down to mono by averaging. Integer PCM is scaled as openSMILE does: 16-bit by 1/32767,
/// 24-bit by 1/(32767*256), 32-bit by 1/2147483647; float files are taken as they are.
class AudioReader {
public:
  static Result<AudioReader> open(const std::filesystem::path& path);

  AudioReader(AudioReader&&) noexcept;
  AudioReader& operator=(AudioReader&&) noexcept;
  ~AudioReader();

  int sampleRate() const;
  int channels() const;
  /// Sample frames in the file (one per instant, whatever the channel count).
  std::int64_t frames() const;
  /// Reads up to out.size() mono samples; returns how many were read (0 at the end).
  std::size_t read(std::span<float> out);

private:
  struct State;
  explicit AudioReader(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

/// Loads a whole file as mono. Refuses unreadable files, files with no samples and
/// absurd lengths (over 24 hours) with a message naming the file.
Result<Audio> readAudio(const std::filesystem::path& path);

} // namespace twh
