#include "core/takes/SpeechSynthesizer.h"

#include <algorithm>
#include <cmath>

namespace twh {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t rotateLeft(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

/// Formant targets F1..F3 in Hz of an adult male voice; formantScale raises them.
struct Vowel {
  double f1, f2, f3;
};
constexpr Vowel kVowels[] = {
    {730, 1090, 2440}, // a
    {530, 1840, 2480}, // e
    {270, 2290, 3010}, // i
    {570, 840, 2410},  // o
    {300, 870, 2240},  // u
    {500, 1500, 2500}, // schwa
};
constexpr int kVowelCount = int(std::size(kVowels));
constexpr double kBandwidths[] = {70, 100, 140, 250};
constexpr double kFourthFormantHz = 3300;

/// A noise burst before a vowel: fricatives are shaped noise over their whole length,
/// plosives a closure of silence and then a short decaying burst.
struct Consonant {
  double seconds;
  double centreHz;
  double bandwidthHz;
  double gain;
  bool plosive;
};
constexpr Consonant kConsonants[] = {
    {0.095, 5000, 2000, 0.16, false}, // s
    {0.105, 2700, 1200, 0.20, false}, // sh
    {0.075, 4000, 4000, 0.08, false}, // f
    {0.060, 3500, 3000, 0.45, true},  // t, k
    {0.060, 1500, 2500, 0.10, false}, // h
};
constexpr int kConsonantCount = int(std::size(kConsonants));

constexpr double kPeak = 0.70794578;       // -3 dBFS
constexpr double kFloorAmplitude = 0.0012; // triangular noise, about -66 dBFS RMS
constexpr double kGlideSeconds = 0.03;     // formant transition time constant
constexpr double kGlottalOpen = 0.40;      // Rosenberg opening phase, fraction of a period
constexpr double kGlottalClose = 0.16;     // Rosenberg closing phase

/// Klatt's two-pole resonator, unity gain at DC.
struct Resonator {
  double a = 1.0, b = 0.0, c = 0.0;
  double y1 = 0.0, y2 = 0.0;

  void tune(double hz, double bandwidthHz, double rate) {
    const double r = std::exp(-kPi * bandwidthHz / rate);
    c = -r * r;
    b = 2.0 * r * std::cos(2.0 * kPi * hz / rate);
    a = 1.0 - b - c;
  }
  double run(double x) {
    const double y = a * x + b * y1 + c * y2;
    y2 = y1;
    y1 = y;
    return y;
  }
};

/// Glottal flow of the Rosenberg model over one period, tabulated (the synthesiser reads it
/// once a sample) and read with linear interpolation at a phase in [0, 1).
class GlottalPulse {
public:
  GlottalPulse() {
    for (std::size_t i = 0; i <= kSize; ++i) {
      const double phase = double(i) / kSize;
      if (phase < kGlottalOpen)
        table_[i] = 0.5 * (1.0 - std::cos(kPi * phase / kGlottalOpen));
      else if (phase < kGlottalOpen + kGlottalClose)
        table_[i] = std::cos(0.5 * kPi * (phase - kGlottalOpen) / kGlottalClose);
      else
        table_[i] = 0.0;
    }
  }
  double flow(double phase) const {
    const double x = phase * kSize;
    const auto i = std::min(std::size_t(x), kSize - 1);
    return table_[i] + (x - double(i)) * (table_[i + 1] - table_[i]);
  }

private:
  static constexpr std::size_t kSize = 4096;
  std::array<double, kSize + 1> table_{};
};

/// 0 to 1 to 0 with raised-cosine edges of `edge` seconds at both ends of [start, end).
double edgeEnvelope(double t, double start, double end, double edge) {
  const double rise = std::min(1.0, (t - start) / edge);
  const double fall = std::min(1.0, (end - t) / edge);
  const double x = std::clamp(std::min(rise, fall), 0.0, 1.0);
  return 0.5 - 0.5 * std::cos(kPi * x);
}

/// Renders one phrase into `out`, adding to what is there.
class PhraseVoice {
public:
  PhraseVoice(const SpeechPlan& plan, const Phrase& phrase, int rate, DemoRandom& random)
      : plan_(plan), phrase_(phrase), rate_(rate), random_(random) {
    const Vowel& first = kVowels[plan.syllables[phrase.firstSyllable].vowel];
    formants_ = {first.f1 * plan.formantScale, first.f2 * plan.formantScale,
                 first.f3 * plan.formantScale, kFourthFormantHz * plan.formantScale};
    block_ = std::max(1, rate / 500);
    glide_ = 1.0 - std::exp(-double(block_) / rate / kGlideSeconds);
  }

  void render(std::vector<float>& out) {
    const auto toSample = [&](double t) {
      return std::min(out.size(), std::size_t(std::llround(t * rate_)));
    };
    const std::size_t begin = toSample(phrase_.start);
    const std::size_t stop = toSample(phrase_.end + 0.06);
    std::size_t current = phrase_.firstSyllable;
    const std::size_t last = phrase_.firstSyllable + phrase_.syllableCount - 1;
    for (std::size_t i = begin; i < stop; ++i) {
      const double t = double(i) / rate_;
      while (current < last && t >= plan_.syllables[current + 1].start)
        ++current;
      const Syllable& syllable = plan_.syllables[current];
      if ((i - begin) % std::size_t(block_) == 0) retune(syllable);
      double voiced = 0.0;
      if (t >= syllable.vowelStart && t < syllable.end) voiced = voicedSample(t, syllable);
      double sample = voiced;
      for (Resonator& r : tract_)
        sample = r.run(sample);
      if (syllable.consonant >= 0 && t >= syllable.start && t < syllable.vowelStart)
        sample += consonantSample(t, syllable);
      out[i] += float(sample);
    }
  }

private:
  void retune(const Syllable& syllable) {
    const Vowel& v = kVowels[syllable.vowel];
    const double scale = plan_.formantScale;
    const std::array<double, 4> target{v.f1 * scale, v.f2 * scale, v.f3 * scale,
                                       kFourthFormantHz * scale};
    for (std::size_t k = 0; k < 4; ++k) {
      formants_[k] += glide_ * (target[k] - formants_[k]);
      tract_[k].tune(formants_[k], kBandwidths[k] * scale, rate_);
    }
    if (syllable.consonant >= 0 && tunedConsonant_ != syllable.consonant) {
      const Consonant& c = kConsonants[syllable.consonant];
      noise_.tune(std::min(c.centreHz, 0.4 * rate_), c.bandwidthHz, rate_);
      tunedConsonant_ = syllable.consonant;
    }
  }

  double voicedSample(double t, const Syllable& syllable) {
    const double progress =
        std::clamp((t - phrase_.start) / (phrase_.end - phrase_.start), 0.0, 1.0);
    const double vowelProgress = (t - syllable.vowelStart) / (syllable.end - syllable.vowelStart);
    const double stressRise = syllable.stressed ? 0.12 * std::sin(kPi * vowelProgress) : 0.0;
    const double f0 =
        (phrase_.pitchStartHz + (phrase_.pitchEndHz - phrase_.pitchStartHz) * progress) *
        (1.0 + stressRise) * jitter_;
    phase_ += f0 / rate_;
    if (phase_ >= 1.0) {
      phase_ -= 1.0;
      jitter_ = 1.0 + std::clamp(0.008 * random_.normal(), -0.03, 0.03);
      shimmer_ = 1.0 + std::clamp(0.05 * random_.normal(), -0.15, 0.15);
    }
    static const GlottalPulse pulse;
    const double flow = pulse.flow(phase_);
    // The flow's derivative (lip radiation), per unit of phase so that the level does not
    // depend on F0 or the sample rate.
    const double source = (flow - previousFlow_) * rate_ / f0;
    previousFlow_ = flow;
    const double level = (syllable.stressed ? 1.0 : 0.62) * (1.0 - 0.25 * progress) * shimmer_;
    const double envelope = edgeEnvelope(t, syllable.vowelStart, syllable.end, 0.025);
    const double breath = 0.05 * (random_.uniform() + random_.uniform() - 1.0);
    return level * envelope * (source + breath);
  }

  double consonantSample(double t, const Syllable& syllable) {
    const Consonant& c = kConsonants[syllable.consonant];
    double envelope;
    if (c.plosive) {
      const double burst = syllable.start + 0.6 * (syllable.vowelStart - syllable.start);
      envelope = t < burst ? 0.0 : std::exp(-(t - burst) / 0.008);
    } else {
      envelope = edgeEnvelope(t, syllable.start, syllable.vowelStart,
                              0.3 * (syllable.vowelStart - syllable.start));
    }
    return c.gain * envelope * noise_.run(random_.normal());
  }

  const SpeechPlan& plan_;
  const Phrase& phrase_;
  int rate_;
  DemoRandom& random_;
  std::array<double, 4> formants_{};
  std::array<Resonator, 4> tract_{};
  Resonator noise_;
  int tunedConsonant_ = -1;
  int block_ = 1;
  double glide_ = 1.0;
  double phase_ = 0.0;
  double previousFlow_ = 0.0;
  double jitter_ = 1.0;
  double shimmer_ = 1.0;
};

} // namespace

DemoRandom::DemoRandom(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed;
  x = splitmix64(x) ^ (stream * 0xD6E8FEB86659FD93ull);
  for (auto& word : state_)
    word = splitmix64(x);
}

std::uint64_t DemoRandom::next() {
  const std::uint64_t result = rotateLeft(state_[1] * 5, 7) * 9;
  const std::uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotateLeft(state_[3], 45);
  return result;
}

double DemoRandom::uniform() {
  return double(next() >> 11) * 0x1.0p-53;
}

double DemoRandom::normal() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double m = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * m;
  hasSpare_ = true;
  return u * m;
}

SpeechPlan planSpeech(double seconds, std::uint64_t seed) {
  DemoRandom random(seed, 1);
  SpeechPlan plan;
  plan.durationSeconds = seconds;
  const bool highVoice = random.chance(0.5);
  plan.basePitchHz = highVoice ? random.uniform(180, 230) : random.uniform(95, 135);
  plan.formantScale = highVoice ? random.uniform(1.10, 1.20) : random.uniform(0.95, 1.05);

  const double lastEnd = seconds - 0.3;
  double t = random.uniform(0.3, 0.8);
  while (t < lastEnd) {
    Phrase phrase;
    phrase.start = t;
    phrase.firstSyllable = plan.syllables.size();
    const int count = 3 + int(random.uniform() * 10);
    const int mainStress = int(random.uniform() * count);
    for (int i = 0; i < count; ++i) {
      Syllable syllable;
      syllable.start = t;
      syllable.consonant = random.chance(0.65) ? int(random.uniform() * kConsonantCount) : -1;
      const double consonantSeconds =
          syllable.consonant < 0
              ? 0.0
              : kConsonants[syllable.consonant].seconds * random.uniform(0.8, 1.25);
      syllable.stressed = i == mainStress || random.chance(0.25);
      syllable.vowel = int(random.uniform() * kVowelCount);
      double vowelSeconds = random.uniform(0.09, 0.17) * (syllable.stressed ? 1.45 : 1.0);
      if (i + 1 == count) vowelSeconds *= 1.3; // phrase-final lengthening
      syllable.vowelStart = t + consonantSeconds;
      syllable.end = syllable.vowelStart + vowelSeconds;
      if (syllable.end > lastEnd) break;
      plan.syllables.push_back(syllable);
      t = syllable.end + random.uniform(0.0, 0.025);
    }
    phrase.syllableCount = plan.syllables.size() - phrase.firstSyllable;
    if (phrase.syllableCount == 0) break;
    phrase.end = plan.syllables.back().end;
    phrase.pitchStartHz = plan.basePitchHz * random.uniform(1.08, 1.20);
    phrase.pitchEndHz = plan.basePitchHz * random.uniform(0.80, 0.90);
    plan.phrases.push_back(phrase);
    t = phrase.end + (random.chance(0.2) ? random.uniform(1.5, 2.8) : random.uniform(0.5, 1.2));
  }

  if (seconds >= 20.0 && !plan.phrases.empty()) {
    const double target = random.uniform(0.3, 0.7) * seconds;
    const auto nearest = std::min_element(
        plan.phrases.begin(), plan.phrases.end(), [&](const Phrase& a, const Phrase& b) {
          return std::abs(a.start - target) < std::abs(b.start - target);
        });
    plan.maskStart = nearest->start;
    plan.maskEnd = std::min(nearest->start + 1.0, seconds);
  }
  return plan;
}

Audio synthesizeSpeech(const SpeechPlan& plan, int sampleRate, std::uint64_t seed) {
  DemoRandom random(seed, 2);
  Audio audio;
  audio.sampleRate = sampleRate;
  audio.samples.assign(std::size_t(std::llround(plan.durationSeconds * sampleRate)), 0.0f);
  std::vector<float>& out = audio.samples;
  for (const Phrase& phrase : plan.phrases)
    PhraseVoice(plan, phrase, sampleRate, random).render(out);

  float peak = 0.0f;
  for (float x : out)
    peak = std::max(peak, std::abs(x));
  const double gain = peak > 0.0f ? kPeak / peak : 0.0;
  for (float& x : out) {
    const double floor = kFloorAmplitude * (random.uniform() + random.uniform() - 1.0);
    const double value = std::clamp(x * gain + floor, -1.0, 1.0);
    x = float(std::round(value * 32767.0) / 32767.0);
  }
  if (plan.hasMask()) {
    const auto first = std::min(out.size(), std::size_t(std::llround(plan.maskStart * sampleRate)));
    const auto last = std::min(out.size(), std::size_t(std::llround(plan.maskEnd * sampleRate)));
    std::fill(out.begin() + std::ptrdiff_t(first), out.begin() + std::ptrdiff_t(last), 0.0f);
  }
  return audio;
}

} // namespace twh
