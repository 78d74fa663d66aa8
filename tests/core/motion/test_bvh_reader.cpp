#include "core/motion/BvhReader.h"
#include "tests/support/MalformedCorpus.h"
#include "tests/support/TextFiles.h"

#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace twh;
namespace fs = std::filesystem;

namespace {

const std::string kData = TWH_TEST_DATA;

std::string twhFile(std::size_t frames, std::size_t rows) {
  std::string text = test::readText(fs::path(TWH_RESOURCE_DIR) / "twh-skeleton-hierarchy.bvh");
  text += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.0111111\n";
  for (std::size_t r = 0; r < rows; ++r) {
    for (int c = 0; c < 498; ++c) {
      text += std::to_string(r * 0.5 + c * 0.001);
      text += c == 497 ? '\n' : ' ';
    }
  }
  return text;
}

} // namespace

TEST_CASE("the real TWH hierarchy: 83 joints, 6 channels each, ZXY, 27 end sites") {
  auto file = parseBvh(twhFile(5, 5), "twh.bvh");
  REQUIRE(file.ok());
  const Motion& motion = file->motion;
  CHECK(motion.skeleton.jointCount() == 83);
  CHECK(motion.skeleton.channelCount == 498);
  CHECK(motion.skeleton.endSites.size() == 27);
  CHECK(motion.frameCount == 5);
  CHECK(motion.fps() == Approx(90.0).epsilon(1e-5));
  CHECK(motion.skeleton.names[0] == "body_world");
  CHECK(motion.skeleton.names[1] == "b_root");
  const int pelvis = motion.skeleton.find("b_root");
  CHECK(motion.skeleton.offsets[pelvis].y == Approx(91.5));
  for (const JointChannels& ch : motion.skeleton.channels) {
    REQUIRE(ch.count == 6);
    CHECK(ch.types[3] == ChannelType::Zrotation);
    CHECK(ch.types[4] == ChannelType::Xrotation);
    CHECK(ch.types[5] == ChannelType::Yrotation);
  }
  CHECK(motion.frame(2)[497] == Approx(2 * 0.5 + 497 * 0.001));
  const int wrist = motion.skeleton.find("b_l_wrist");
  REQUIRE(wrist > 0);
  CHECK(motion.skeleton.names[motion.skeleton.parents[wrist]] == "b_l_wrist_twist");
}

TEST_CASE("the multi-threaded MOTION parse equals the single-threaded one") {
  const std::string text = twhFile(3000, 3000);
  auto one = parseBvh(text, "a.bvh", {1});
  auto many = parseBvh(text, "a.bvh", {4});
  REQUIRE(one.ok());
  REQUIRE(many.ok());
  CHECK(one->motion.values == many->motion.values);
  CHECK(one->motion.frameCount == 3000);
}

TEST_CASE("an error in a later chunk names its own line when parsing in parallel") {
  std::string text = twhFile(3000, 3000);
  const std::size_t header = text.find("Frame Time:");
  const std::size_t headerLine = std::count(text.begin(), text.begin() + header, '\n') + 1;
  // Damage row 2500 (0-based): line = headerLine + 1 + 2500.
  std::size_t pos = header;
  for (int i = 0; i < 2501; ++i)
    pos = text.find('\n', pos) + 1;
  text[pos] = 'x';
  auto file = parseBvh(text, "a.bvh", {4});
  REQUIRE_FALSE(file.ok());
  CHECK(file.error().line == headerLine + 2501);
  CHECK_THAT(file.error().message, Catch::StartsWith("expected a number, found 'x"));
}

TEST_CASE("BVH in the wild: CRLF, tabs, lower-case keywords, ':' '.' and spaces in names") {
  auto file = readBvh(kData + "/bvh/wild_crlf_lowercase.bvh");
  REQUIRE(file.ok());
  const Skeleton& s = file->motion.skeleton;
  REQUIRE(s.jointCount() == 3);
  CHECK(s.names[0] == "mixamorig:Hips");
  CHECK(s.names[1] == "mixamorig:Spine.001");
  CHECK(s.names[2] == "Left Arm");
  CHECK(s.channelCount == 12);
  CHECK(s.channels[2].types[0] == ChannelType::Yrotation);
  CHECK(s.endSites.size() == 1);
  CHECK(s.endSites[0].offset.x == 20.0);
  CHECK(file->motion.frameCount == 3);
  CHECK(file->motion.frame(2)[10] == 90.0);
  CHECK(file->warnings.empty());
}

TEST_CASE("rows past Frames: are ignored with a warning, as other tools do") {
  auto file = readBvh(kData + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(file.ok());
  CHECK(file->motion.frameCount == 2);
  REQUIRE(file->warnings.size() == 1);
  CHECK_THAT(file->warnings[0], Catch::Contains("1 row(s) after the 2 frames"));
  CHECK(file->motion.skeleton.channels[0].types[3] == ChannelType::Zrotation);
  CHECK(file->motion.skeleton.channels[0].types[5] == ChannelType::Xrotation);
}

TEST_CASE("a brace on the joint's own line, one-line End Sites and blank rows are accepted") {
  const std::string text = "HIERARCHY\nROOT a {\n OFFSET 1 2 3\n CHANNELS 3 Xrotation Yrotation "
                           "Zrotation\n End Site { OFFSET 0 0 5 }\n}\n"
                           "MOTION\n\nFrames:   2\nFrame Time:0.5\n1 2 3\n\n  4 5 6  \n\n";
  auto file = parseBvh(text, "brace.bvh");
  REQUIRE(file.ok());
  CHECK(file->motion.frameCount == 2);
  CHECK(file->motion.frameTime == 0.5);
  CHECK(file->motion.frame(1)[2] == 6.0);
  REQUIRE(file->motion.skeleton.endSites.size() == 1);
  CHECK(file->motion.skeleton.endSites[0].offset.z == 5.0);
}

TEST_CASE("every file of the malformed corpus is refused with its expected message") {
  const int checked = test::checkMalformedCorpus(
      "bvh", ".bvh", [](const fs::path& file) { return test::errorText(readBvh(file)); });
  CHECK(checked >= 30);
}

TEST_CASE("a missing file and a folder are refused by name") {
  auto missing = readBvh(kData + "/bvh/does-not-exist.bvh");
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.error().text(), Catch::Contains("does-not-exist.bvh: cannot open"));
  auto folder = readBvh(kData + "/bvh");
  REQUIRE_FALSE(folder.ok());
  CHECK_THAT(folder.error().message, Catch::Contains("not a regular file"));
}

TEST_CASE("the hierarchy alone parses for the demo generator") {
  auto skeleton = parseBvhHierarchy(
      test::readText(fs::path(TWH_RESOURCE_DIR) / "twh-skeleton-hierarchy.bvh"), "twh");
  REQUIRE(skeleton.ok());
  CHECK(skeleton->jointCount() == 83);
}

TEST_CASE("numbers parse to the same doubles as std::from_chars, fast path or not") {
  const std::vector<std::string> samples = {"0",
                                            "-0.000000",
                                            "91.500000",
                                            "-179.999999",
                                            "0.0111111",
                                            "123456789.012345",
                                            "1234567890123456.5",
                                            "1e-3",
                                            "-2.5E+2",
                                            "+7.25",
                                            "3.",
                                            ".5",
                                            "0.1",
                                            "0.30000000000000004",
                                            "9007199254740993",
                                            "-1.7976931348623157e308",
                                            "4.9406564584124654e-324",
                                            "0.000000000000000000001"};
  std::string text =
      "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 1 Xposition\n}\nMOTION\nFrames: " +
      std::to_string(samples.size()) + "\nFrame Time: 0.1\n";
  for (const std::string& s : samples)
    text += s + "\n";
  auto file = parseBvh(text, "numbers.bvh");
  REQUIRE(file.ok());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const char* begin = samples[i].data() + (samples[i][0] == '+' ? 1 : 0);
    double expected = 0;
    std::from_chars(begin, samples[i].data() + samples[i].size(), expected);
    INFO(samples[i]);
    CHECK(file->motion.values[i] == expected);
    CHECK(std::signbit(file->motion.values[i]) == std::signbit(expected));
  }
}
