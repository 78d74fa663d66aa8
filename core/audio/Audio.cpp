#include "core/audio/Audio.h"

#include <algorithm>
#include <cmath>
#include <sndfile.h>

namespace twh {

namespace {

constexpr double kMaxDurationSeconds = 24.0 * 3600.0;
constexpr std::size_t kChunkFrames = 16384;
// Frames a file may claim per byte of its size for readAudio to allocate them at once: PCM
// and FLAC hold about 1 or less, Vorbis at 64 kbit/s and 48 kHz 6. Files claiming more (low
// bit-rate lossy ones, or lies) are read too, growing with what is decoded.
constexpr std::size_t kMaxFramesPerByte = 16;
// readAudio's first read when the claim is not believed; later reads double what was read.
constexpr std::size_t kFirstReadFrames = std::size_t(1) << 20;

enum class SampleKind { Pcm16, Pcm24, Pcm32, Normalised };

SampleKind sampleKind(int format) {
  switch (format & SF_FORMAT_SUBMASK) {
  case SF_FORMAT_PCM_16:
    return SampleKind::Pcm16;
  case SF_FORMAT_PCM_24:
    return SampleKind::Pcm24;
  case SF_FORMAT_PCM_32:
    return SampleKind::Pcm32;
  default:
    return SampleKind::Normalised;
  }
}

} // namespace

struct AudioReader::State {
  SNDFILE* file = nullptr;
  SF_INFO info{};
  SampleKind kind = SampleKind::Normalised;
  std::vector<short> shorts;
  std::vector<int> ints;
  std::vector<float> floats;

  ~State() {
    if (file) sf_close(file);
  }
};

AudioReader::AudioReader(std::unique_ptr<State> state) : state_(std::move(state)) {}
AudioReader::AudioReader(AudioReader&&) noexcept = default;
AudioReader& AudioReader::operator=(AudioReader&&) noexcept = default;
AudioReader::~AudioReader() = default;

Result<AudioReader> AudioReader::open(const std::filesystem::path& path) {
  auto state = std::make_unique<State>();
  state->file = sf_open(path.c_str(), SFM_READ, &state->info);
  if (!state->file)
    return Error{path.string(), 0, std::string("cannot read audio: ") + sf_strerror(nullptr)};
  const SF_INFO& info = state->info;
  if (info.channels <= 0 || info.samplerate <= 0)
    return Error{path.string(), 0, "audio header has no channels or no sample rate"};
  if (info.frames <= 0) return Error{path.string(), 0, "audio file has no samples"};
  if (double(info.frames) / info.samplerate > kMaxDurationSeconds)
    return Error{path.string(), 0,
                 "audio claims " + std::to_string(info.frames) + " samples (" +
                     std::to_string(std::int64_t(double(info.frames) / info.samplerate / 3600)) +
                     " hours); at most 24 hours are accepted"};
  state->kind = sampleKind(info.format);
  // Integer PCM is read as integers and scaled by openSMILE's constants, not libsndfile's.
  return AudioReader(std::move(state));
}

int AudioReader::sampleRate() const {
  return state_->info.samplerate;
}
int AudioReader::channels() const {
  return state_->info.channels;
}
std::int64_t AudioReader::frames() const {
  return state_->info.frames;
}

std::size_t AudioReader::read(std::span<float> out) {
  State& s = *state_;
  const std::size_t channels = std::size_t(s.info.channels);
  std::size_t done = 0;
  while (done < out.size()) {
    const std::size_t want = std::min(kChunkFrames, out.size() - done);
    sf_count_t got = 0;
    float* dst = out.data() + done;
    auto mix = [&](const auto* interleaved, float scale) {
      for (sf_count_t f = 0; f < got; ++f) {
        float sum = 0.0f;
        for (std::size_t c = 0; c < channels; ++c)
          sum += float(interleaved[std::size_t(f) * channels + c]) / scale;
        dst[f] = channels == 1 ? sum : sum / float(channels);
      }
    };
    switch (s.kind) {
    case SampleKind::Pcm16:
      s.shorts.resize(want * channels);
      got = sf_readf_short(s.file, s.shorts.data(), sf_count_t(want));
      mix(s.shorts.data(), 32767.0f);
      break;
    case SampleKind::Pcm24:
      // libsndfile left-justifies 24-bit samples in an int: value * 256.
      s.ints.resize(want * channels);
      got = sf_readf_int(s.file, s.ints.data(), sf_count_t(want));
      mix(s.ints.data(), 32767.0f * 256.0f * 256.0f);
      break;
    case SampleKind::Pcm32:
      s.ints.resize(want * channels);
      got = sf_readf_int(s.file, s.ints.data(), sf_count_t(want));
      mix(s.ints.data(), 2147483647.0f);
      break;
    case SampleKind::Normalised:
      s.floats.resize(want * channels);
      got = sf_readf_float(s.file, s.floats.data(), sf_count_t(want));
      mix(s.floats.data(), 1.0f);
      break;
    }
    if (got <= 0) break;
    done += std::size_t(got);
  }
  return done;
}

Result<Audio> readAudio(const std::filesystem::path& path) {
  auto reader = AudioReader::open(path);
  if (!reader) return reader.error();
  Audio audio;
  audio.sampleRate = reader->sampleRate();
  audio.sourceChannels = reader->channels();
  // The header's frame count is a claim, not a size. It is trusted up to kMaxFramesPerByte
  // of the file; beyond that the samples grow (doubling) with what is really decoded, so a
  // small file whose header claims hours allocates only about what it holds.
  const std::size_t claimed = std::size_t(reader->frames());
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  const bool plausible = !ec && claimed / kMaxFramesPerByte <= bytes;
  std::size_t got = 0;
  std::size_t step = plausible ? claimed : std::min(claimed, kFirstReadFrames);
  for (;; step = std::min(got, claimed - got)) {
    audio.samples.reserve(got + step);
    audio.samples.resize(got + step);
    const std::size_t n = reader->read(std::span<float>(audio.samples).subspan(got));
    got += n;
    if (n < step || got == claimed) break;
  }
  if (got == 0) return Error{path.string(), 0, "audio file has no readable samples"};
  audio.samples.resize(got);
  for (float v : audio.samples)
    if (!std::isfinite(v)) return Error{path.string(), 0, "audio contains NaN or infinite samples"};
  return audio;
}

Audio Audio::slice(double startSeconds, double endSeconds) const {
  auto index = [&](double t) {
    const double i = std::round(t * sampleRate);
    return std::size_t(std::clamp(i, 0.0, double(samples.size())));
  };
  const std::size_t begin = index(startSeconds);
  const std::size_t end = std::max(begin, index(endSeconds));
  Audio out;
  out.sampleRate = sampleRate;
  out.sourceChannels = sourceChannels;
  out.samples.assign(samples.begin() + std::ptrdiff_t(begin),
                     samples.begin() + std::ptrdiff_t(end));
  return out;
}

} // namespace twh
