#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/audio/Audio.h"
#include "core/features/LoudnessAlphaExtractor.h"
#include "core/features/RealFft.h"
#include "core/takes/SpeechSynthesizer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace twh::cli {

namespace {

constexpr int kRuns = 3;
constexpr int kGeneratedRate = 48000;
constexpr double kGeneratedSeconds = 600.0;
constexpr std::uint64_t kGeneratedSeed = 1;
constexpr std::size_t kChunkSamples = 1 << 16;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Best of kRuns timings of `work`, in seconds.
template <class Work> double bestTime(Work&& work) {
  double best = 1e30;
  for (int run = 0; run < kRuns; ++run) {
    const auto start = std::chrono::steady_clock::now();
    work();
    best = std::min(best, secondsSince(start));
  }
  return best;
}

} // namespace

int runBenchFeatures(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh bench features [FILE]",
      "Times GeMAPS Loudness + alphaRatio extraction on one core over a long recording\n"
      "(default: 10 minutes of the demo voice at 48 kHz, synthesized in memory; a FILE\n"
      "is decoded first, so only extraction is timed). Prints the real-time factor and\n"
      "the time per frame against the FFT alone, best of 3 runs.",
      {});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (cmd.positional().size() > 1) return failUsage("bench features takes at most one audio file");

  Audio audio;
  std::string source;
  if (cmd.positional().empty()) {
    audio = synthesizeSpeech(planSpeech(kGeneratedSeconds, kGeneratedSeed), kGeneratedRate,
                             kGeneratedSeed);
    source = "synthetic speech (twh demo voice)";
  } else {
    auto loaded = readAudio(cmd.positional()[0]);
    if (!loaded) return failUsage(loaded.error().text());
    audio = std::move(*loaded);
    source = cmd.positional()[0];
  }
  auto framingForRate = GemapsFraming::forSampleRate(audio.sampleRate);
  if (!framingForRate) return failUsage(source + ": " + framingForRate.error().text());
  const GemapsFraming framing = *framingForRate;
  const std::int64_t frames = framing.frameCount(std::int64_t(audio.samples.size()));
  if (frames == 0) return failUsage(source + ": shorter than one 20 ms frame");

  const double extraction = bestTime([&] {
    auto extractor = LoudnessAlphaExtractor::create(audio.sampleRate);
    for (std::size_t at = 0; at < audio.samples.size(); at += kChunkSamples)
      (void)extractor->push(
          {audio.samples.data() + at, std::min(kChunkSamples, audio.samples.size() - at)});
    (void)std::move(*extractor).finish();
  });

  // The bound: per frame, copy the samples in and run the same FFT, nothing else.
  RealFft fft(framing.fftSize);
  const double fftOnly = bestTime([&] {
    float* in = fft.input().data();
    for (std::int64_t i = 0; i < frames; ++i) {
      std::memcpy(in, audio.samples.data() + i * framing.frameStep,
                  sizeof(float) * std::size_t(framing.frameLength));
      fft.powerSpectrum({});
    }
  });

  const double duration = audio.durationSeconds();
  const double perFrame = 1e6 * extraction / double(frames);
  const double fftPerFrame = 1e6 * fftOnly / double(frames);
  char text[512];
  std::snprintf(text, sizeof text,
                "audio:      %s, %.1f s at %d Hz\n"
                "frames:     %lld of %d samples every %d, %d-point real FFT (FFTW, float)\n"
                "extraction: %.3f s, %.2f us per frame (best of %d, one core)\n"
                "FFT alone:  %.3f s, %.2f us per frame (copy in + transform)\n"
                "            extraction takes %.2fx the FFT-only time\n"
                "features x realtime: %.0f\n",
                source.c_str(), duration, audio.sampleRate, static_cast<long long>(frames),
                framing.frameLength, framing.frameStep, framing.fftSize, extraction, perFrame,
                kRuns, fftOnly, fftPerFrame, perFrame / fftPerFrame, duration / extraction);
  std::cout << text;
  return 0;
}

} // namespace twh::cli
