#include "core/audio/Audio.h"
#include "tests/support/MalformedCorpus.h"
#include "tests/support/TempDir.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sndfile.h>
#include <string>
#include <unistd.h>
#include <vector>

using namespace twh;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  static const test::TempDir dir("audio");
  return dir / name;
}

template <class Sample>
void writeWav(const fs::path& path, int rate, int channels, int subtype,
              const std::vector<Sample>& interleaved) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = SF_FORMAT_WAV | subtype;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  REQUIRE(file != nullptr);
  if constexpr (std::is_same_v<Sample, short>)
    sf_writef_short(file, interleaved.data(), sf_count_t(interleaved.size() / channels));
  else if constexpr (std::is_same_v<Sample, int>)
    sf_writef_int(file, interleaved.data(), sf_count_t(interleaved.size() / channels));
  else
    sf_writef_float(file, interleaved.data(), sf_count_t(interleaved.size() / channels));
  sf_close(file);
}

} // namespace

TEST_CASE("16-bit PCM is scaled by 1/32767 as openSMILE does, and stereo is averaged") {
  const fs::path path = scratch("stereo16.wav");
  writeWav<short>(path, 44100, 2, SF_FORMAT_PCM_16, {32767, 32767, 1000, -3000, -32767, 0});
  auto audio = readAudio(path);
  REQUIRE(audio.ok());
  CHECK(audio->sampleRate == 44100);
  CHECK(audio->sourceChannels == 2);
  REQUIRE(audio->samples.size() == 3);
  CHECK(audio->samples[0] == 1.0f);
  CHECK(audio->samples[1] == Approx((1000.0 / 32767 - 3000.0 / 32767) / 2).epsilon(1e-6));
  CHECK(audio->samples[2] == Approx(-0.5).epsilon(1e-6));
  CHECK(audio->durationSeconds() == Approx(3.0 / 44100));
}

TEST_CASE("24-bit, 32-bit and float WAV at several rates load with their own scale") {
  const fs::path p24 = scratch("mono24.wav");
  // libsndfile takes ints left-justified: 24-bit value v is written as v * 256.
  writeWav<int>(p24, 48000, 1, SF_FORMAT_PCM_24, {8388352 * 256, -4194176 * 256});
  auto a24 = readAudio(p24);
  REQUIRE(a24.ok());
  CHECK(a24->sampleRate == 48000);
  CHECK(a24->samples[0] == Approx(1.0f).epsilon(1e-6));
  CHECK(a24->samples[1] == Approx(-0.5f).epsilon(1e-6));

  const fs::path p32 = scratch("mono32.wav");
  writeWav<int>(p32, 22050, 1, SF_FORMAT_PCM_32, {2147483647, -1073741823});
  auto a32 = readAudio(p32);
  REQUIRE(a32.ok());
  CHECK(a32->samples[0] == 1.0f);
  CHECK(a32->samples[1] == Approx(-0.5f).epsilon(1e-6));

  const fs::path pf = scratch("float.wav");
  writeWav<float>(pf, 16000, 3, SF_FORMAT_FLOAT, {0.25f, 0.5f, 0.75f, -1.0f, 0.0f, 1.0f});
  auto af = readAudio(pf);
  REQUIRE(af.ok());
  CHECK(af->sourceChannels == 3);
  CHECK(af->samples[0] == Approx(0.5f));
  CHECK(af->samples[1] == Approx(0.0f).margin(1e-7));
}

TEST_CASE("streaming reads in pieces give the same samples as a whole load") {
  const fs::path path = scratch("long.wav");
  std::vector<short> samples(50000);
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i] = short(10000 * std::sin(0.01 * double(i)));
  writeWav<short>(path, 16000, 1, SF_FORMAT_PCM_16, samples);
  auto whole = readAudio(path);
  REQUIRE(whole.ok());
  auto reader = AudioReader::open(path);
  REQUIRE(reader.ok());
  CHECK(reader->frames() == 50000);
  std::vector<float> streamed, piece(777);
  while (std::size_t got = reader->read(piece))
    streamed.insert(streamed.end(), piece.begin(), piece.begin() + std::ptrdiff_t(got));
  CHECK(streamed == whole->samples);
}

TEST_CASE("slices are sample-accurate and clamped") {
  Audio audio;
  audio.sampleRate = 100;
  audio.samples.resize(300);
  for (std::size_t i = 0; i < 300; ++i)
    audio.samples[i] = float(i);
  const Audio cut = audio.slice(0.5, 1.25);
  REQUIRE(cut.samples.size() == 75);
  CHECK(cut.samples.front() == 50.0f);
  CHECK(audio.slice(2.5, 10).samples.size() == 50);
  CHECK(audio.slice(-1, 0.1).samples.size() == 10);
}

TEST_CASE("unreadable, non-audio and empty files are refused by name") {
  auto missing = readAudio(scratch("missing.wav"));
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.error().text(), Catch::Contains("missing.wav: cannot read audio"));
  const fs::path text = scratch("not-audio.wav");
  {
    std::FILE* f = std::fopen(text.c_str(), "w");
    std::fputs("hello, this is text", f);
    std::fclose(f);
  }
  CHECK_FALSE(readAudio(text).ok());
  const fs::path empty = scratch("empty.wav");
  writeWav<short>(empty, 16000, 1, SF_FORMAT_PCM_16, {});
  auto none = readAudio(empty);
  REQUIRE_FALSE(none.ok());
  CHECK_THAT(none.error().message, Catch::Contains("no samples"));
}

TEST_CASE("every file of the malformed audio corpus is refused with its expected message") {
  // Every file with a .expected: claims_20_hours.flac, which has none, is read (next case).
  const int checked = test::checkMalformedCorpus(
      "audio", "", [](const fs::path& file) { return test::errorText(readAudio(file)); });
  CHECK(checked >= 10);
}

TEST_CASE("a header claiming 20 hours that the file does not hold allocates only what it holds") {
  // A 0.02 s FLAC whose STREAMINFO claims 1.15 billion samples (4.6 GB as floats).
  auto audio = readAudio(fs::path(TWH_TEST_DATA) / "malformed" / "audio" / "claims_20_hours.flac");
  REQUIRE(audio.ok());
  CHECK(audio->samples.size() == 320);
  CHECK(audio->samples.capacity() < 4'000'000);
}
