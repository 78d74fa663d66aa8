#include "core/features/ExtractFeatures.h"
#include "core/models/Synthesize.h"
#include "core/models/Trainer.h"
#include "core/motion/BvhWriter.h"
#include "core/synthesis/FingerMetrics.h"
#include "core/synthesis/FingerWriter.h"
#include "tests/core/synthesis/MixamoTakes.h"

#include <nlohmann/json.hpp>

using namespace twh;
using namespace twh::test;
namespace fs = std::filesystem;

namespace {

/// Two demo takes on the Mixamo skeleton at 30 fps, written as BVH files.
struct MixamoSet {
  fs::path dir = fs::temp_directory_path() / ("twh-mixamo-" + std::to_string(::getpid()));
  std::vector<TrainingTake> takes;
  MixamoSet() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (std::uint64_t seed : {11, 12}) {
      const fs::path bvh = dir / ("mixamo" + std::to_string(seed) + ".bvh");
      REQUIRE(writeBvhFile(bvh, mixamoTake(12, seed, 30)).ok());
      takes.push_back({bvh, std::nullopt});
    }
  }
  ~MixamoSet() { fs::remove_all(dir); }
};

const MixamoSet& mixamoSet() {
  static const MixamoSet set;
  return set;
}

} // namespace

TEST_CASE("a model trained on Mixamo takes records their skeleton and synthesizes on them") {
  TrainOptions options;
  options.architecture = Architecture::Tcn;
  options.epochs = 2;
  options.cacheFolder = mixamoSet().dir / "cache";
  auto trained = trainFingerModel(mixamoSet().takes, options);
  REQUIRE(trained.ok());
  const SynthesisLayout& layout = trained->skeleton.layout;
  CHECK(layout.fingerNames.front() == "mixamorig:LeftHandThumb1");
  CHECK(trained->model->spec().inputDim == int(layout.inputDim()));
  CHECK(trained->model->spec().outputDim == 120);

  const fs::path file = mixamoSet().dir / "mixamo.twhm";
  REQUIRE(saveModelFile(file, *trained).ok());
  auto loaded = loadModelFile(file);
  INFO((loaded.ok() ? "" : loaded.error().text()));
  REQUIRE(loaded.ok());
  CHECK(sameSkeleton(loaded->skeleton, trained->skeleton));

  auto take = readBvh(mixamoSet().takes[0].bvh);
  REQUIRE(take.ok());
  auto synthesized = synthesizeFingers(*trained, take->motion, nullptr, 1, "mixamo11.bvh");
  auto again = synthesizeFingers(*loaded, take->motion, nullptr, 1, "mixamo11.bvh");
  REQUIRE(synthesized.ok());
  REQUIRE(again.ok());
  CHECK(synthesized->values == again->values);
  const auto [body, fingers] = changedChannels(take->motion, *synthesized);
  CHECK(body == 0);
  CHECK(fingers > take->motion.frameCount);
}

TEST_CASE("training refuses takes of two skeletons, naming the file") {
  const fs::path dir = mixamoSet().dir / "mixed";
  fs::create_directories(dir);
  DemoTakeOptions options;
  options.seconds = 6;
  const fs::path twh = dir / "twh.bvh";
  REQUIRE(writeBvhFile(twh, generateDemoMotion(options)).ok());
  TrainOptions train;
  train.epochs = 1;
  train.cacheFolder = dir / "cache";
  auto trained = trainFingerModel({mixamoSet().takes[0], {twh, std::nullopt}}, train);
  REQUIRE_FALSE(trained.ok());
  CHECK(trained.error().text() == twh.string() + ": its skeleton's joints differ from those of " +
                                      mixamoSet().takes[0].bvh.string() +
                                      ": a model is trained on takes of one skeleton");
}

TEST_CASE("the shipped TWH models synthesize on a Mixamo take through the retargeting") {
  DemoTakeOptions options;
  options.seconds = 20;
  options.seed = 4242; // held out: the demo models were trained on seed 1
  const DemoTake demo = generateDemoTake(options);
  auto features = extractFeatures(demo.voice);
  REQUIRE(features.ok());
  const FeatureTrack audio10 = resampleTrack(*features, 10);
  const Motion take = mixamoTake(20, 4242, 30);
  for (const char* name : {"tcn", "lstm", "vrnn"}) {
    INFO(name);
    auto synthesizer =
        loadModelFile(fs::path(TWH_RESOURCE_DIR) / "models" / (std::string(name) + "-small.twhm"));
    REQUIRE(synthesizer.ok());
    auto synthesized = synthesizeFingers(*synthesizer, take, &audio10, 1, "mixamo.bvh");
    REQUIRE(synthesized.ok());
    const auto [body, fingers] = changedChannels(take, *synthesized);
    CHECK(body == 0); // byte for byte as captured
    CHECK(fingers > take.frameCount);
    // The fingers stay plausible: near the mean pose carried over the same way (the Mixamo
    // take lacks the twist and fourth spine joints the models read, so this is no match
    // for synthesis on the TWH take itself).
    auto mapping = mapSkeletons(synthesizer->skeleton, take.skeleton,
                                inferJointRoles(take.skeleton), "mixamo.bvh");
    REQUIRE(mapping.ok());
    std::vector<float> mean;
    for (int f = 0; f < 10; ++f)
      mean.insert(mean.end(), synthesizer->outputs.mean.begin(), synthesizer->outputs.mean.end());
    const SynthesisLayout& layout = synthesizer->skeleton.layout;
    const auto meanFingers = fingersToTake(
        decodeFingerRotations(mean, layout.outputDim(), 10, layout, synthesizer->axes), 10,
        synthesizer->skeleton, take.skeleton, *mapping);
    auto meanPose = writeFingerRotations(take, mapping->takeFingers, meanFingers, 10);
    REQUIRE(meanPose.ok());
    const double model = *fingerAngleErrorDegrees(*synthesized, take);
    const double baseline = *fingerAngleErrorDegrees(*meanPose, take);
    CAPTURE(model, baseline);
    CHECK(model < 3.0 * baseline);
  }
}

TEST_CASE("retargeting onto the model's own skeleton under other names changes nothing") {
  DemoTakeOptions options;
  options.seconds = 12;
  options.seed = 77;
  const Motion take = generateDemoMotion(options);
  Motion renamed = take;
  for (std::string& name : renamed.skeleton.names)
    name = "rig:" + name;
  auto synthesizer = loadModelFile(fs::path(TWH_RESOURCE_DIR) / "models" / "lstm-small.twhm");
  REQUIRE(synthesizer.ok());
  auto direct = synthesizeFingers(*synthesizer, take, nullptr, 1, "take.bvh");
  auto retargeted = synthesizeFingers(*synthesizer, renamed, nullptr, 1, "renamed.bvh");
  REQUIRE(direct.ok());
  REQUIRE(retargeted.ok());
  Motion back = *retargeted;
  back.skeleton.names = take.skeleton.names;
  CHECK(changedChannels(take, back).first == 0);
  CHECK(*fingerAngleErrorDegrees(back, *direct) < 0.01);
}
