#include "tests/core/features/TestAudioFiles.h"

#include <fstream>
#include <sndfile.h>
#include <sstream>
#include <stdexcept>

namespace twh::test {

namespace {

SNDFILE* openForWriting(const std::filesystem::path& file, int sampleRate, int channels,
                        int subformat) {
  SF_INFO info{};
  info.samplerate = sampleRate;
  info.channels = channels;
  info.format = SF_FORMAT_WAV | subformat;
  SNDFILE* out = sf_open(file.c_str(), SFM_WRITE, &info);
  if (!out) throw std::runtime_error("cannot write " + file.string() + ": " + sf_strerror(nullptr));
  return out;
}

} // namespace

void writeWavFloat(const std::filesystem::path& file, int sampleRate, int channels, int subformat,
                   std::span<const float> interleaved) {
  SNDFILE* out = openForWriting(file, sampleRate, channels, subformat);
  sf_command(out, SFC_SET_NORM_FLOAT, nullptr, SF_FALSE);
  sf_writef_float(out, interleaved.data(), sf_count_t(interleaved.size() / std::size_t(channels)));
  sf_close(out);
}

void writeWavInt(const std::filesystem::path& file, int sampleRate, int channels, int subformat,
                 std::span<const int> interleaved) {
  SNDFILE* out = openForWriting(file, sampleRate, channels, subformat);
  // Unnormalised ints: libsndfile takes them left-justified in 32 bits.
  const int shift = subformat == SF_FORMAT_PCM_16 ? 16 : subformat == SF_FORMAT_PCM_24 ? 8 : 0;
  std::vector<int> justified(interleaved.begin(), interleaved.end());
  for (int& v : justified)
    v = int(unsigned(v) << shift);
  sf_writef_int(out, justified.data(), sf_count_t(justified.size() / std::size_t(channels)));
  sf_close(out);
}

std::vector<short> readWavShorts(const std::filesystem::path& file) {
  SF_INFO info{};
  SNDFILE* in = sf_open(file.c_str(), SFM_READ, &info);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::vector<short> samples(std::size_t(info.frames * info.channels));
  sf_readf_short(in, samples.data(), info.frames);
  sf_close(in);
  return samples;
}

ReferenceTrack readReferenceCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  std::getline(in, line);
  if (line != "frameTime,Loudness,alphaRatio,Loudness_sma3,alphaRatio_sma3")
    throw std::runtime_error(file.string() + ": unexpected header " + line);
  ReferenceTrack ref;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    double v[5];
    for (double& x : v) {
      std::getline(row, cell, ',');
      x = std::stod(cell);
    }
    ref.frameTime.push_back(v[0]);
    ref.values.loudness.push_back(float(v[1]));
    ref.values.alphaRatio.push_back(float(v[2]));
    ref.values.loudnessSma3.push_back(float(v[3]));
    ref.values.alphaRatioSma3.push_back(float(v[4]));
  }
  return ref;
}

std::filesystem::path gemapsDataDir() {
  return std::filesystem::path(TWH_TEST_DATA) / "gemaps";
}

} // namespace twh::test
