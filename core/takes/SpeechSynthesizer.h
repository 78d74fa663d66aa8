#pragma once

#include "core/audio/Audio.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace twh {

/// Portable pseudo-random numbers for the demo takes: xoshiro256** seeded through
/// splitmix64, with its own uniform and normal sampling (the std distributions differ
/// between standard libraries, so they would break "same seed, same bytes"). `stream`
/// separates independent sequences drawn from one seed.
class DemoRandom {
public:
  DemoRandom(std::uint64_t seed, std::uint64_t stream);

  std::uint64_t next();
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Standard normal (Marsaglia's polar method).
  double normal();
  /// True with the given probability.
  bool chance(double probability) { return uniform() < probability; }

private:
  std::array<std::uint64_t, 4> state_{};
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

/// One syllable of a planned utterance; times in seconds from the start of the take.
struct Syllable {
  double start = 0.0;      ///< consonant onset, or the vowel onset when there is none
  double vowelStart = 0.0; ///< voicing onset, where beat gestures land
  double end = 0.0;        ///< end of voicing
  int vowel = 0;           ///< index into the vowel formant table
  int consonant = -1;      ///< -1 none, else the kind of noise burst before the vowel
  bool stressed = false;
};

/// A run of syllables between two pauses, with its pitch declination.
struct Phrase {
  double start = 0.0;
  double end = 0.0;
  std::size_t firstSyllable = 0;
  std::size_t syllableCount = 0;
  double pitchStartHz = 0.0; ///< F0 at the phrase start, falling linearly to pitchEndHz
  double pitchEndHz = 0.0;
};

/// The timing of a synthetic speaker's take: phrases of syllables separated by pauses,
/// and at most one masked (exact-zero) passage, as the real data hides private speech.
/// Independent of the sample rate, so motion planned from it matches at any rate.
struct SpeechPlan {
  double durationSeconds = 0.0;
  double basePitchHz = 0.0;  ///< the speaker's mean F0
  double formantScale = 1.0; ///< vocal-tract scaling of the formant targets
  std::vector<Phrase> phrases;
  std::vector<Syllable> syllables;
  double maskStart = 0.0; ///< masked passage [maskStart, maskEnd); empty when equal
  double maskEnd = 0.0;

  bool hasMask() const { return maskEnd > maskStart; }
};

/// Plans `seconds` of speech (seconds > 0): 3 to 12 syllables a phrase, about a third of
/// them stressed, pauses of 0.5 to 2.8 s. Takes of 20 s or more get one masked passage of
/// 1 s over the phrase nearest a random point in their middle.
SpeechPlan planSpeech(double seconds, std::uint64_t seed);

/// Renders the plan as mono audio at `sampleRate` (8000 Hz or more): a Rosenberg glottal
/// pulse train with jitter and shimmer following each phrase's declining pitch (raised on
/// stressed vowels), through four formant resonators gliding between vowel targets;
/// fricative and plosive noise bursts for consonants; a faint noise floor (about -66 dBFS)
/// in pauses; peak -3 dBFS. Samples lie on the 16-bit grid (k / 32767), so writing them as
/// 16-bit PCM and reading them back gives the same values; the masked passage is exactly 0.
Audio synthesizeSpeech(const SpeechPlan& plan, int sampleRate, std::uint64_t seed);

} // namespace twh
