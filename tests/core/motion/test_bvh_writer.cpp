#include "core/motion/BvhReader.h"
#include "core/motion/BvhWriter.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace twh;
namespace fs = std::filesystem;

namespace {

fs::path scratchDir() {
  const fs::path dir = fs::temp_directory_path() / ("twh-writer-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

} // namespace

TEST_CASE("read -> write -> read reproduces every value exactly (shortest round-trip text)") {
  for (const char* name : {"wild_crlf_lowercase.bvh", "cmu_style_xyz.bvh"}) {
    auto first = readBvh(std::string(TWH_TEST_DATA) + "/bvh/" + name);
    REQUIRE(first.ok());
    std::ostringstream text;
    writeBvh(text, first->motion);
    auto second = parseBvh(text.str(), "written.bvh");
    REQUIRE(second.ok());
    CHECK(second->warnings.empty());
    CHECK(second->motion.skeleton.names == first->motion.skeleton.names);
    CHECK(second->motion.skeleton.parents == first->motion.skeleton.parents);
    CHECK(second->motion.skeleton.offsets == first->motion.skeleton.offsets);
    CHECK(second->motion.skeleton.endSites.size() == first->motion.skeleton.endSites.size());
    CHECK(second->motion.values == first->motion.values);
    CHECK(second->motion.frameTime == first->motion.frameTime);
  }
}

TEST_CASE("fixed decimals reproduce values to the printed precision") {
  auto first = readBvh(std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(first.ok());
  std::ostringstream text;
  writeBvh(text, first->motion, {6});
  CHECK_THAT(text.str(), Catch::Contains("9.372200 17.869300 -17.319800"));
  auto second = parseBvh(text.str(), "written.bvh");
  REQUIRE(second.ok());
  for (std::size_t i = 0; i < first->motion.values.size(); ++i)
    CHECK(second->motion.values[i] == Approx(first->motion.values[i]).margin(5e-7));
}

TEST_CASE("a written file is atomic and loads in Assimp with the same joints and frames") {
  auto motion = readBvh(std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(motion.ok());
  const fs::path path = scratchDir() / "written.bvh";
  REQUIRE(writeBvhFile(path, motion->motion).ok());
  for (const auto& entry : fs::directory_iterator(path.parent_path()))
    CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  REQUIRE(scene != nullptr);
  REQUIRE(scene->mNumAnimations == 1);
  CHECK(scene->mAnimations[0]->mNumChannels == motion->motion.skeleton.jointCount());
  CHECK(scene->mAnimations[0]->mChannels[0]->mNumPositionKeys == motion->motion.frameCount);
  CHECK(scene->mRootNode->FindNode("LeftLeg") != nullptr);
  fs::remove_all(path.parent_path());
}

TEST_CASE("writing into a missing folder fails with the path and leaves nothing") {
  auto motion = readBvh(std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(motion.ok());
  auto result = writeBvhFile("/nonexistent-folder/x.bvh", motion->motion);
  REQUIRE_FALSE(result.ok());
  CHECK_THAT(result.error().text(), Catch::StartsWith("/nonexistent-folder/x.bvh: cannot write"));
}
