#include "app/ml/Evaluation.h"

#include "core/annotations/AnnotationJson.h"
#include "core/audio/Audio.h"
#include "core/evaluation/FrameLabels.h"
#include "core/evaluation/SampleSpread.h"
#include "core/features/ExtractFeatures.h"
#include "core/models/FingerEmbedding.h"
#include "core/models/Synthesize.h"
#include "core/motion/BvhReader.h"
#include "core/synthesis/FeatureCache.h"
#include "core/synthesis/FingerBaselines.h"
#include "core/synthesis/FingerMetrics.h"
#include "core/synthesis/FingerWindows.h"
#include "core/synthesis/FingerWriter.h"
#include "core/takes/TakeScanner.h"

#include <array>
#include <chrono>
#include <cmath>

namespace twh::cli {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// The changed voices of the audio probe, in eval.json's order.
enum Probe { kMismatched, kSilence, kLouder, kQuieter, kProbes };
constexpr std::array<const char*, kProbes> kProbeNames = {"mismatched", "silence", "louder",
                                                          "quieter"};
constexpr double kProbeDecibels = 6.0;
/// A label's windows give an FGD only past this many times the embedding's size (a
/// covariance of fewer windows is mostly noise).
constexpr std::size_t kWindowsPerDimension = 2;
/// Windows per block of the noise floor's halves: 4 windows 8 frames apart span 56 frames.
constexpr std::size_t kNoiseFloorBlock = 4;

/// A take's frames split by the labels of the --by-tier tier: per frame an index into the
/// evaluation's labels, and per such label the frames' flags (empty for an absent label).
struct TakeLabels {
  std::vector<std::uint32_t> ofFrame;
  std::vector<std::vector<std::uint8_t>> selections;
};

/// One method's measures over every frame and per label, and its windows' embeddings.
struct Scored {
  FingerScoreAccumulator all;
  std::vector<FingerScoreAccumulator> byLabel;
  Embeddings windows;
  std::vector<std::uint32_t> windowLabels;

  void add(const FingerKinematics& mine, const FingerKinematics& captured,
           const TakeEmbeddings* embedded, const TakeLabels* labels) {
    all.add(mine, captured);
    if (labels) {
      byLabel.resize(std::max(byLabel.size(), labels->selections.size()));
      for (std::size_t l = 0; l < labels->selections.size(); ++l)
        if (!labels->selections[l].empty()) byLabel[l].add(mine, captured, labels->selections[l]);
    }
    if (!embedded) return;
    windows.dim = embedded->embeddings.dim;
    windows.values.insert(windows.values.end(), embedded->embeddings.values.begin(),
                          embedded->embeddings.values.end());
    for (std::size_t middle : embedded->middleFrames)
      windowLabels.push_back(labels ? labels->ofFrame[middle] : 0);
  }
};

/// A row of the evaluation: a model or a baseline.
struct Method {
  std::string name;
  std::string arch;
  Scored scored;
  std::vector<std::vector<double>> errorPerSecond; ///< per evaluated take
  // --samples
  bool sampled = false;
  double spreadSum = 0.0, sampleMeanErrorSum = 0.0;
  std::size_t sampledFrames = 0;
  // --audio-probe: each changed voice's output against the take's own-voice output, and
  // against the capture.
  bool probed = false;
  std::array<FingerScoreAccumulator, kProbes> probeChange;
  std::array<Scored, kProbes> probeScored;
};

Method methodNamed(std::string name, std::string arch) {
  Method method;
  method.name = std::move(name);
  method.arch = std::move(arch);
  return method;
}

Json numberOrNull(std::optional<double> value) {
  return value ? Json(*value) : Json(nullptr);
}

/// The rows of `set` whose label is `label` (every row when label is nullopt).
Embeddings rowsWithLabel(const Embeddings& set, const std::vector<std::uint32_t>& labels,
                         std::optional<std::uint32_t> label) {
  if (!label) return set;
  Embeddings out{set.dim, {}};
  for (std::size_t r = 0; r < labels.size(); ++r)
    if (labels[r] == *label)
      out.values.insert(out.values.end(), set.values.begin() + std::ptrdiff_t(r * set.dim),
                        set.values.begin() + std::ptrdiff_t((r + 1) * set.dim));
  return out;
}

/// A track of `frames` 10 fps frames cut from `source`, repeated from its start as often as
/// needed (a mismatched voice of the right length).
FeatureTrack loopedTrack(const FeatureTrack& source, std::size_t frames, std::size_t shift) {
  FeatureTrack out;
  out.period = source.period;
  if (source.size() == 0) return out;
  for (std::size_t i = 0; i < frames; ++i) {
    const std::size_t at = (i + shift) % source.size();
    out.loudness.push_back(source.loudness[at]);
    out.alphaRatio.push_back(source.alphaRatio[at]);
    out.loudnessSma3.push_back(source.loudnessSma3[at]);
    out.alphaRatioSma3.push_back(source.alphaRatioSma3[at]);
  }
  return out;
}

Result<FeatureTrack> modelRateFeatures(const Audio& audio, const std::string& file) {
  auto track = extractFeatures(audio);
  if (!track) return Error{file, 0, track.error().message};
  return resampleTrack(*track, int(kModelFps));
}

/// Participants of the takes in `folder` that may carry fingers (metadata does not exclude
/// them); the caller checks each one's capture.
Result<std::vector<TakeParticipant>> participantsIn(const fs::path& folder) {
  auto scan = scanTakes(folder);
  if (!scan) return scan.error();
  std::vector<TakeParticipant> out;
  for (const Take& take : scan->takes)
    for (const TakeParticipant& p : take.participants)
      if (p.fingers != FingerCapture::Excluded) out.push_back(p);
  return out;
}

/// The folder the baselines learn from: --train (which must exist), else the one every
/// model's training summary records when it is a folder here; nullopt (with a note) when
/// there is none.
Result<std::optional<fs::path>> trainingFolder(const EvalOptions& options,
                                               const std::vector<FingerSynthesizer>& models,
                                               std::vector<std::string>& notes) {
  if (options.train) {
    if (!fs::is_directory(*options.train))
      return Error{options.train->string(), 0, "is not a folder (--train)"};
    return options.train;
  }
  std::optional<std::string> folder;
  for (const FingerSynthesizer& model : models) {
    const Json summary = Json::parse(model.trainingJson, nullptr, false);
    const std::string data = summary.is_object() ? summary.value("data", "") : "";
    if (data.empty() || (folder && *folder != data)) {
      notes.push_back(
          "nearest_neighbour left out: the models record " +
          std::string(data.empty() ? "no training folder" : "different training folders") +
          " (give --train DIR for it)");
      return std::optional<fs::path>();
    }
    folder = data;
  }
  if (!folder || !fs::is_directory(*folder)) {
    notes.push_back("nearest_neighbour left out: the models' training folder " +
                    folder.value_or("") +
                    " is not here (give --train DIR with the takes they were trained on)");
    return std::optional<fs::path>();
  }
  return std::optional<fs::path>(*folder);
}

Result<FingerBaselines> loadBaselines(const fs::path& folder) {
  auto participants = participantsIn(folder);
  if (!participants) return participants.error();
  const FeatureCache cache(folder / ".twh-cache");
  FingerBaselines baselines;
  for (const TakeParticipant& p : *participants) {
    auto frames = cache.load(p.bvh, p.wav);
    if (!frames) frames = loadTakeFrames(p.bvh, p.wav); // e.g. a read-only training folder
    if (!frames) return frames.error();
    if (auto added = baselines.add(*frames); !added)
      return Error{p.bvh.string(), 0, added.error().message};
  }
  if (baselines.frames() == 0)
    return Error{folder.string(), 0, "no take with finger capture to build the baselines from"};
  baselines.finish();
  return baselines;
}

/// The mean pose a model file carries: its output normalisation's mean, decoded (the
/// rotations its training frames averaged to, proximal quaternions component by component).
std::vector<glm::dquat> modelMeanPose(const FingerSynthesizer& model) {
  std::vector<float> mean = model.outputs.mean;
  return decodeFingerRotations(mean, mean.size(), 1, model.skeleton.layout, model.axes);
}

class Evaluator {
public:
  Evaluator(const EvalOptions& options, const EvalEmbedding& embedding, std::ostream& notes)
      : options_(options), embedding_(embedding), notes_(notes) {}

  Result<Json> run() {
    const auto started = std::chrono::steady_clock::now();
    for (const std::string& file : options_.modelFiles) {
      auto model = loadModelFile(file);
      if (!model) return model.error();
      models_.push_back(methodNamed(fs::path(file).stem().string(),
                                    architectureName(model->model->spec().architecture)));
      synthesizers_.push_back(std::move(*model));
    }
    auto participants = participantsIn(options_.data);
    if (!participants) return participants.error();
    std::vector<std::string> trainingNotes;
    auto train = trainingFolder(options_, synthesizers_, trainingNotes);
    if (!train) return train.error();
    for (const std::string& text : trainingNotes)
      note(text);
    train_ = *train;
    baselines_.push_back(methodNamed("mean_pose", "baseline"));
    if (train_) {
      std::error_code same;
      if (fs::equivalent(*train_, options_.data, same))
        note(options_.data.string() +
             " is also the baselines' training folder: the nearest neighbour finds the "
             "captured frames themselves");
      auto trained = loadBaselines(*train_);
      if (!trained) return trained.error();
      trained_ = std::move(*trained);
      baselines_.push_back(methodNamed("nearest_neighbour", "baseline"));
    } else {
      meanPose_ = modelMeanPose(synthesizers_.front());
      note("mean_pose from " + options_.modelFiles.front() +
           "'s output normalisation (no training folder)");
    }
    if (options_.audioProbe)
      if (auto loaded = loadVoices(*participants); !loaded) return loaded.error();
    for (std::size_t i = 0; i < participants->size(); ++i) {
      const auto takeStarted = std::chrono::steady_clock::now();
      auto scored = scoreTake((*participants)[i], i);
      if (!scored) return scored.error();
      if (*scored)
        notes_
            << "eval: take " << i + 1 << "/" << participants->size() << " "
            << (*participants)[i].bvh.filename().string() << " in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - takeStarted).count()
            << " s\n";
    }
    if (perTake_.empty())
      return Error{options_.data.string(), 0, "no take with finger capture to evaluate on"};
    notes_ << "evaluated " << models_.size() << " models and " << baselines_.size()
           << " baselines on " << perTake_.size() << " takes";
    if (trained_)
      notes_ << "; nearest-neighbour search over " << trained_->referenceFrames() << " of "
             << trained_->frames() << " training frames took " << nearestSeconds_ << " s";
    notes_ << ", all "
           << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
           << " s\n";
    return document();
  }

private:
  void note(const std::string& text) {
    notes_list_.push_back(text);
    notes_ << "note: " << text << "\n";
  }

  /// Every take's own voice at the model rate, for the mismatched voice of another take.
  Result<Done> loadVoices(const std::vector<TakeParticipant>& participants) {
    for (const TakeParticipant& p : participants) {
      voices_.emplace_back();
      if (!p.wav) continue;
      auto audio = readAudio(*p.wav);
      if (!audio) return audio.error();
      auto track = modelRateFeatures(*audio, p.wav->string());
      if (!track) return track.error();
      voices_.back() = std::move(*track);
    }
    return Done{};
  }

  /// The voice of another take (the next one with audio, round the list) for take `index`,
  /// `frames` long; with no other take, its own voice shifted by half its length.
  FeatureTrack mismatchedVoice(std::size_t index, const FeatureTrack& own) const {
    for (std::size_t step = 1; step < voices_.size(); ++step) {
      const FeatureTrack& other = voices_[(index + step) % voices_.size()];
      if (other.size() > 0) return loopedTrack(other, own.size(), 0);
    }
    return loopedTrack(own, own.size(), own.size() / 2);
  }

  /// The take's own voice and the probe's changed ones at the model rate.
  struct Voices {
    std::optional<FeatureTrack> own;
    std::array<FeatureTrack, kProbes> changed;
  };

  Result<Voices> voicesOf(const TakeParticipant& p, std::size_t index) const {
    Voices out;
    if (!p.wav) return out;
    auto audio = readAudio(*p.wav);
    if (!audio) return audio.error();
    const std::string file = p.wav->string();
    if (index < voices_.size() && voices_[index].size() > 0) { // the probe loaded it already
      out.own = voices_[index];
    } else {
      auto own = modelRateFeatures(*audio, file);
      if (!own) return own.error();
      out.own = std::move(*own);
    }
    if (!options_.audioProbe) return out;
    out.changed[kMismatched] = mismatchedVoice(index, *out.own);
    Audio changed = *audio;
    std::fill(changed.samples.begin(), changed.samples.end(), 0.0f);
    auto silence = modelRateFeatures(changed, file);
    if (!silence) return silence.error();
    out.changed[kSilence] = std::move(*silence);
    for (auto [probe, decibels] :
         {std::pair{kLouder, kProbeDecibels}, {kQuieter, -kProbeDecibels}}) {
      const auto gain = float(std::pow(10.0, decibels / 20.0));
      for (std::size_t i = 0; i < audio->samples.size(); ++i)
        changed.samples[i] = audio->samples[i] * gain;
      auto track = modelRateFeatures(changed, file);
      if (!track) return track.error();
      out.changed[probe] = std::move(*track);
    }
    return out;
  }

  /// The frames of a take split by the --by-tier tier's labels (all unlabelled without a
  /// sidecar or without the tier, noted).
  Result<std::optional<TakeLabels>> labelsOf(const TakeParticipant& p, std::size_t frames,
                                             double fps) {
    if (!options_.byTier) return std::optional<TakeLabels>();
    Tier tier;
    const fs::path sidecar = annotationSidecarPath(p.bvh);
    if (fs::exists(sidecar)) {
      auto document = readAnnotationsJson(sidecar);
      if (!document) return document.error();
      if (auto found = document->findTier(*options_.byTier))
        tier = document->tier(*found);
      else
        note(p.bvh.filename().string() + ": no tier '" + *options_.byTier + "' in " +
             sidecar.filename().string() + ": all its frames are " + kUnlabelled);
    } else {
      note(p.bvh.filename().string() + ": no annotations (" + sidecar.filename().string() +
           "): all its frames are " + kUnlabelled);
    }
    const FrameLabels local = frameLabels(tier, frames, fps);
    TakeLabels out;
    std::vector<std::uint32_t> global;
    for (const std::string& label : local.labels) {
      auto at = std::find(labels_.begin(), labels_.end(), label);
      if (at == labels_.end()) at = labels_.insert(labels_.end(), label);
      global.push_back(std::uint32_t(at - labels_.begin()));
    }
    out.selections.resize(labels_.size());
    labelFrames_.resize(labels_.size(), 0);
    for (std::size_t l = 0; l < local.labels.size(); ++l)
      out.selections[global[l]] = local.selection(l);
    for (std::uint32_t l : local.ofFrame) {
      out.ofFrame.push_back(global[l]);
      ++labelFrames_[global[l]];
    }
    return std::optional<TakeLabels>(std::move(out));
  }

  Result<std::optional<TakeEmbeddings>> embed(const Motion& motion, const SynthesisLayout& layout) {
    if (!embedding_.embed || embeddingLeftOut_) return std::optional<TakeEmbeddings>();
    auto embedded = embedding_.embed(motion, layout);
    if (!embedded && embedding_.shipped) {
      note("FGD left out: " + embedded.error().text() + " (give --embedding FILE)");
      embeddingLeftOut_ = true;
      return std::optional<TakeEmbeddings>();
    }
    if (!embedded) return embedded.error();
    return std::optional<TakeEmbeddings>(std::move(*embedded));
  }

  /// The context of the take being scored.
  struct TakeContext {
    const Motion& captured;
    const SynthesisLayout& layout;
    const FingerKinematics& kinematics;
    const TakeLabels* labels;
    const std::string& file;
  };

  /// Adds one version of the take's fingers to `method`; returns its kinematics.
  Result<FingerKinematics> addVersion(Method& method, const Motion& fingers,
                                      const TakeContext& take) {
    auto kinematics = fingerKinematics(fingers, take.layout, take.file);
    if (!kinematics) return kinematics.error();
    auto embedded = embed(fingers, take.layout);
    if (!embedded) return embedded.error();
    method.scored.add(*kinematics, take.kinematics, *embedded ? &**embedded : nullptr, take.labels);
    auto perSecond = fingerErrorPerSecond(fingers, take.captured);
    if (!perSecond) return Error{take.file, 0, perSecond.error().message};
    method.errorPerSecond.push_back(std::move(*perSecond));
    return kinematics;
  }

  Result<Done> sampleModel(std::size_t m, const TakeContext& take, const FeatureTrack* voice,
                           FingerKinematics first) {
    Method& method = models_[m];
    std::vector<FingerKinematics> samples{std::move(first)};
    for (std::size_t s = 1; s < options_.samples; ++s) {
      auto sample =
          synthesizeFingers(synthesizers_[m], take.captured, voice, options_.seed + s, take.file);
      if (!sample) return sample.error();
      auto kinematics = fingerKinematics(*sample, take.layout, take.file);
      if (!kinematics) return kinematics.error();
      samples.push_back(std::move(*kinematics));
    }
    for (double spread : sampleSpreadPerFrame(samples))
      method.spreadSum += spread;
    method.sampleMeanErrorSum +=
        sampleMeanErrorDegrees(samples, take.kinematics) * double(take.kinematics.frames);
    method.sampledFrames += take.kinematics.frames;
    method.sampled = true;
    return Done{};
  }

  Result<Done> probeModel(std::size_t m, const TakeContext& take, const Voices& voices,
                          const FingerKinematics& own) {
    Method& method = models_[m];
    for (std::size_t probe = 0; probe < kProbes; ++probe) {
      auto changed = synthesizeFingers(synthesizers_[m], take.captured, &voices.changed[probe],
                                       options_.seed, take.file);
      if (!changed) return changed.error();
      auto kinematics = fingerKinematics(*changed, take.layout, take.file);
      if (!kinematics) return kinematics.error();
      auto embedded = embed(*changed, take.layout);
      if (!embedded) return embedded.error();
      method.probeChange[probe].add(*kinematics, own);
      method.probeScored[probe].add(*kinematics, take.kinematics, *embedded ? &**embedded : nullptr,
                                    nullptr);
    }
    method.probed = true;
    return Done{};
  }

  /// Scores every method on one take; false when it has no finger capture (noted).
  Result<bool> scoreTake(const TakeParticipant& p, std::size_t index) {
    const std::string file = p.bvh.string();
    auto bvh = readBvh(p.bvh);
    if (!bvh) return bvh.error();
    for (const std::string& warning : bvh->warnings)
      notes_ << "warning: " << warning << "\n";
    const Motion& captured = bvh->motion;
    auto voices = voicesOf(p, index);
    if (!voices) return voices.error();
    const FeatureTrack* voice = voices->own ? &*voices->own : nullptr;
    auto layout = loadSynthesisLayout(captured.skeleton, file);
    if (!layout) return layout.error();
    const TakeFrames frames = extractTakeFrames(captured, *layout, voice);
    if (!frames.hasFingers) {
      notes_ << "note: skipping " << p.bvh.filename().string() << ": no finger capture\n";
      return false;
    }
    auto kinematics = fingerKinematics(captured, *layout, file);
    if (!kinematics) return kinematics.error();
    auto labels = labelsOf(p, captured.frameCount, captured.fps());
    if (!labels) return labels.error();
    const TakeContext take{captured, *layout, *kinematics, *labels ? &**labels : nullptr, file};
    if (auto embedded = embed(captured, *layout); !embedded)
      return embedded.error();
    else if (*embedded)
      addCapturedWindows(**embedded, take.labels);

    for (std::size_t m = 0; m < models_.size(); ++m) {
      auto synthesized = synthesizeFingers(synthesizers_[m], captured, voice, options_.seed, file);
      if (!synthesized) return synthesized.error();
      auto own = addVersion(models_[m], *synthesized, take);
      if (!own) return own.error();
      if (options_.audioProbe && voices->own)
        if (auto probed = probeModel(m, take, *voices, *own); !probed) return probed.error();
      if (options_.samples >= 2 &&
          synthesizers_[m].model->spec().architecture == Architecture::Vrnn)
        if (auto sampled = sampleModel(m, take, voice, std::move(*own)); !sampled)
          return sampled.error();
    }
    if (options_.audioProbe && !voices->own)
      note(p.bvh.filename().string() + " has no audio: left out of the audio probe");
    if (auto added = addBaselines(take, frames); !added) return added.error();
    perTake_.push_back({p.bvh.stem().string(), captured.frameCount / captured.fps()});
    return true;
  }

  Result<Done> addBaselines(const TakeContext& take, const TakeFrames& frames) {
    std::vector<glm::dquat> meanPose;
    if (trained_) {
      if (frames.layoutFingerprint != trained_->layout())
        return Error{take.file, 0,
                     "its skeleton's joints differ from those of the baselines' training takes"};
      meanPose = trained_->meanPose(frames.frames);
    } else {
      if (!take.layout.sameJoints(synthesizers_.front().skeleton.layout))
        return Error{take.file, 0,
                     "its skeleton's joints differ from the model's, whose mean pose is the "
                     "baseline without a training folder: give --train DIR"};
      for (std::size_t f = 0; f < frames.frames; ++f)
        meanPose.insert(meanPose.end(), meanPose_.begin(), meanPose_.end());
    }
    std::vector<std::vector<glm::dquat>> rotations{std::move(meanPose)};
    if (trained_) {
      const auto started = std::chrono::steady_clock::now();
      rotations.push_back(trained_->nearestNeighbour(frames));
      nearestSeconds_ +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }
    for (std::size_t b = 0; b < rotations.size(); ++b) {
      auto written =
          writeFingerRotations(take.captured, take.layout.fingers, rotations[b], frames.frames);
      if (!written) return Error{take.file, 0, written.error().message};
      if (auto added = addVersion(baselines_[b], *written, take); !added) return added.error();
    }
    return Done{};
  }

  void addCapturedWindows(const TakeEmbeddings& embedded, const TakeLabels* labels) {
    const Embeddings& e = embedded.embeddings;
    captured_.dim = firstHalves_.dim = secondHalves_.dim = e.dim;
    captured_.values.insert(captured_.values.end(), e.values.begin(), e.values.end());
    for (std::size_t middle : embedded.middleFrames)
      capturedLabels_.push_back(labels ? labels->ofFrame[middle] : 0);
    // Alternate blocks of windows, each about a window long, so that both halves cover the
    // whole take (its first and second halves may differ in what is said and done) while
    // windows of different halves barely overlap.
    for (std::size_t w = 0; w < e.count(); ++w) {
      Embeddings& half = (w / kNoiseFloorBlock) % 2 == 0 ? firstHalves_ : secondHalves_;
      const auto row = e.values.begin() + std::ptrdiff_t(w * e.dim);
      half.values.insert(half.values.end(), row, row + std::ptrdiff_t(e.dim));
    }
  }

  /// FGD of a method's windows (with the label, only those) against the capture's, with its
  /// interval; nulls without an embedding or with too few windows.
  std::pair<Json, Json> fgdJson(const Scored& scored, std::optional<std::uint32_t> label) const {
    if (!embedding_.embed || embeddingLeftOut_) return {nullptr, nullptr};
    const Embeddings mine = rowsWithLabel(scored.windows, scored.windowLabels, label);
    const Embeddings theirs = rowsWithLabel(captured_, capturedLabels_, label);
    if (mine.count() < kWindowsPerDimension * mine.dim || mine.count() != theirs.count())
      return {nullptr, nullptr};
    const FrechetInterval f =
        frechetInterval(mine, theirs, BootstrapPairing::Paired, 200, options_.seed);
    return {f.value, Json::array({f.low, f.high})};
  }

  static Json histogramsJson(const MotionHistograms& histograms) {
    Json out = Json::object();
    for (std::size_t kind = 0; kind < kHistogramKinds; ++kind)
      out[kHistogramKindsInfo[kind].key] = histograms[kind];
    return out;
  }

  /// The measures of a label or of the whole: the keys every METHOD and by_label entry share.
  Json measuresJson(const FingerScores& s, const Scored& scored,
                    std::optional<std::uint32_t> label) const {
    auto [fgd, interval] = fgdJson(scored, label);
    return {{"frames", s.frames},
            {"angle_error_deg", s.angleErrorDegrees},
            {"tip_error_cm", s.tipErrorCm},
            {"jerk", s.jerk},
            {"acceleration", s.acceleration},
            {"hellinger", s.hellinger[0]},
            {"hellinger_angle_velocity", s.hellinger[2]},
            {"hellinger_acceleration", s.hellinger[1]},
            {"fgd", fgd},
            {"fgd_ci", interval}};
  }

  Json probeJson(const Method& m) const {
    if (!m.probed) return nullptr;
    Json out = Json::object();
    for (std::size_t probe = 0; probe < kProbes; ++probe)
      out[std::string(kProbeNames[probe]) + "_deg"] =
          m.probeChange[probe].scores().angleErrorDegrees;
    out["uses_audio"] = m.probeChange[kMismatched].scores().angleErrorDegrees >= kUsesAudioDegrees;
    Json metrics = Json::object();
    for (std::size_t probe = 0; probe < kProbes; ++probe) {
      const FingerScores s = m.probeScored[probe].all.scores();
      metrics[kProbeNames[probe]] = {{"angle_error_deg", s.angleErrorDegrees},
                                     {"hellinger", s.hellinger[0]},
                                     {"fgd", fgdJson(m.probeScored[probe], std::nullopt).first}};
    }
    out["metrics"] = std::move(metrics);
    return out;
  }

  Json methodJson(const Method& m) const {
    const FingerScores s = m.scored.all.scores();
    auto [fgd, interval] = fgdJson(m.scored, std::nullopt);
    Json out = {{"name", m.name},
                {"arch", m.arch},
                {"angle_error_deg", s.angleErrorDegrees},
                {"tip_error_cm", s.tipErrorCm},
                {"jerk", s.jerk},
                {"hellinger", s.hellinger[0]},
                {"captured_jerk", s.capturedJerk},
                {"frames", s.frames},
                {"fgd", fgd},
                {"fgd_ci", interval},
                {"acceleration", s.acceleration},
                {"hellinger_angle_velocity", s.hellinger[2]},
                {"hellinger_acceleration", s.hellinger[1]},
                {"hellinger_angle_acceleration", s.hellinger[3]}};
    const double sampled = double(std::max<std::size_t>(1, m.sampledFrames));
    out["diversity_deg"] =
        numberOrNull(m.sampled ? std::optional(m.spreadSum / sampled) : std::nullopt);
    out["sample_mean_error_deg"] =
        numberOrNull(m.sampled ? std::optional(m.sampleMeanErrorSum / sampled) : std::nullopt);
    out["audio_probe"] = probeJson(m);
    out["histograms"] = histogramsJson(s.histograms);
    if (!options_.byTier) {
      out["by_label"] = nullptr;
      return out;
    }
    Json byLabel = Json::object();
    for (std::uint32_t l = 0; l < labels_.size() && l < m.scored.byLabel.size(); ++l)
      byLabel[labels_[l]] = measuresJson(m.scored.byLabel[l].scores(), m.scored, l);
    out["by_label"] = std::move(byLabel);
    return out;
  }

  Json document() const {
    Json out;
    out["models"] = Json::array();
    for (const Method& m : models_)
      out["models"].push_back(methodJson(m));
    out["baselines"] = Json::array();
    for (const Method& m : baselines_)
      out["baselines"].push_back(methodJson(m));
    out["takes"] = perTake_.size();
    out["training_frames"] = trained_ ? trained_->frames() : 0;
    out["reference_frames"] = trained_ ? trained_->referenceFrames() : 0;
    out["data"] = fs::absolute(options_.data).lexically_normal().string();
    out["train"] = train_ ? Json(fs::absolute(*train_).lexically_normal().string()) : Json(nullptr);
    out["notes"] = notes_list_;
    out["embedding"] =
        embedding_.file.empty() || embeddingLeftOut_ ? Json(nullptr) : Json(embedding_.file);
    const FingerScores captured = baselines_.front().scored.all.scores();
    out["captured"] = {{"jerk", captured.capturedJerk},
                       {"acceleration", captured.capturedAcceleration},
                       {"histograms", histogramsJson(captured.capturedHistograms)}};
    if (embedding_.embed && !embeddingLeftOut_ && firstHalves_.count() >= 2 &&
        secondHalves_.count() >= 2) {
      const FrechetInterval floor = frechetInterval(
          firstHalves_, secondHalves_, BootstrapPairing::Independent, 200, options_.seed);
      out["fgd_noise_floor"] = floor.value;
      out["fgd_noise_floor_ci"] = {floor.low, floor.high};
    } else {
      out["fgd_noise_floor"] = nullptr;
      out["fgd_noise_floor_ci"] = nullptr;
    }
    Json bins = Json::object();
    for (const HistogramKind& kind : kHistogramKindsInfo)
      bins[kind.key] = {{"width", kind.binWidth}, {"bins", kHistogramBins}, {"unit", kind.unit}};
    out["histogram_bins"] = std::move(bins);
    out["per_take"] = Json::array();
    for (std::size_t t = 0; t < perTake_.size(); ++t) {
      Json errors = Json::object();
      for (const auto* group : {&models_, &baselines_})
        for (const Method& m : *group)
          errors[m.name] = m.errorPerSecond[t];
      out["per_take"].push_back({{"take", perTake_[t].first},
                                 {"seconds", perTake_[t].second},
                                 {"error_per_second", errors}});
    }
    out["label_tier"] = options_.byTier ? Json(*options_.byTier) : Json(nullptr);
    if (options_.byTier) {
      Json frames = Json::object();
      for (std::size_t l = 0; l < labels_.size(); ++l)
        frames[labels_[l]] = labelFrames_[l];
      out["label_frames"] = std::move(frames);
    } else {
      out["label_frames"] = nullptr;
    }
    return out;
  }

  const EvalOptions& options_;
  const EvalEmbedding& embedding_;
  std::ostream& notes_;
  std::vector<std::string> notes_list_;
  std::vector<FingerSynthesizer> synthesizers_;
  std::vector<Method> models_, baselines_;
  std::optional<fs::path> train_;
  std::optional<FingerBaselines> trained_;
  std::vector<glm::dquat> meanPose_; ///< one frame, from the model file (no training folder)
  std::vector<FeatureTrack> voices_; ///< per participant, for mismatched voices
  std::vector<std::string> labels_;
  std::vector<std::size_t> labelFrames_;
  Embeddings captured_, firstHalves_, secondHalves_;
  std::vector<std::uint32_t> capturedLabels_;
  std::vector<std::pair<std::string, double>> perTake_; ///< name and seconds
  double nearestSeconds_ = 0.0;
  bool embeddingLeftOut_ = false; ///< the shipped embedding model could not embed a take
};

} // namespace

Result<EvalEmbedding> loadEvalEmbedding(const fs::path& file) {
  auto loaded = loadEmbeddingFile(file);
  if (!loaded) return loaded.error();
  auto embedder = std::make_shared<FingerEmbedder>(std::move(*loaded));
  EvalEmbedding out;
  out.file = fs::absolute(file).lexically_normal().string();
  out.embed = [embedder, name = file.filename().string()](
                  const Motion& motion, const SynthesisLayout& layout) -> Result<TakeEmbeddings> {
    if (layout.fingerprint() != embedder->layoutFingerprint())
      return Error{name, 0, "was trained on a skeleton with other finger joints than the takes'"};
    const FingerWindows windows = fingerWindows(motion, layout);
    TakeEmbeddings out;
    out.embeddings = {embedder->dim(), embedder->embed(windows)};
    const double middle = double(kEmbeddingWindowFrames) / 2.0 / kEmbeddingFps;
    for (double start : windows.startSeconds)
      out.middleFrames.push_back(std::min(
          motion.frameCount - 1, std::size_t(std::lround((start + middle) * motion.fps()))));
    return out;
  };
  return out;
}

Result<EvalEmbedding> defaultEvalEmbedding() {
  const fs::path shipped = fs::path(TWH_MODEL_DIR) / "embedding-small.twhm";
  if (!fs::exists(shipped)) return EvalEmbedding{};
  auto embedding = loadEvalEmbedding(shipped);
  if (embedding) embedding->shipped = true;
  return embedding;
}

Result<nlohmann::ordered_json> evaluateModels(const EvalOptions& options,
                                              const EvalEmbedding& embedding, std::ostream& notes) {
  return Evaluator(options, embedding, notes).run();
}

} // namespace twh::cli
