#include "core/motion/BvhReader.h"
#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/CameraPresets.h"
#include "render/ImportedCharacter.h"
#include "render/OffscreenRenderer.h"

#include <QGuiApplication>
#include <QImage>
#include <catch2/catch.hpp>
#include <filesystem>

using namespace twh;
using namespace twh::render;

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

const std::filesystem::path kData = std::filesystem::path(TWH_TEST_DATA) / "character";

/// The Qt application and one offscreen renderer for the whole test process.
struct Gl {
  int argc = 1;
  char name[32] = "test_imported_character";
  char* argv[2] = {name, nullptr};
  QGuiApplication application{argc, argv};
  std::unique_ptr<OffscreenRenderer> renderer = OffscreenRenderer::create(0, true).value();
};

OffscreenRenderer& renderer() {
  static Gl gl;
  return *gl.renderer;
}

const Motion& column() {
  static const Motion motion = readBvh(kData / "three-joint.bvh").value().motion;
  return motion;
}

QImage draw(const Scene& scene, const Camera& camera) {
  const SceneView view{camera, ""};
  auto image = renderer().render(scene, Layout::Single, {&view, 1}, kWidth, kHeight);
  REQUIRE(image.ok());
  return image.value();
}

bool differsAround(const QImage& a, const QImage& b, glm::vec3 projected) {
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const QRgb p = a.pixel(int(projected.x) + dx, int(projected.y) + dy);
      const QRgb q = b.pixel(int(projected.x) + dx, int(projected.y) + dy);
      if (std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) +
              std::abs(qBlue(p) - qBlue(q)) >
          24)
        return true;
    }
  return false;
}

/// The middle of the head segment (from the Head joint to its end site, 50 cm up) in a pose.
glm::vec3 headMiddle(const std::vector<Transform>& pose) {
  const Transform& head = pose[std::size_t(column().skeleton.find("Head"))];
  return glm::vec3(head.translation + head.rotation * glm::dvec3(0.0, 25.0, 0.0));
}

} // namespace

TEST_CASE("joint names are matched without namespaces, case and punctuation") {
  CHECK(jointNameKey("mixamorig:LeftArm") == "leftarm");
  CHECK(jointNameKey("Armature|b_l_arm") == "blarm");
  CHECK(jointNameKey("mixamorigHips") == "hips");
  CHECK(jointNameKey("LEFT_ARM") == "leftarm");
  CHECK(jointNameKey("rig:head") == jointNameKey("Head"));
  CHECK(jointNameKey("Spine1") != jointNameKey("Spine2"));
}

TEST_CASE("a skinned glTF binds by name, is retargeted and follows the pose") {
  auto mesh =
      importCharacter(kData / "three-joint.gltf", column().skeleton,
                      inferJointRoles(column().skeleton), bindFloor(column().skeleton, {0, 1, 0}));
  REQUIRE(mesh.ok());
  // 7 square rings and two caps: 28 vertices, 52 triangles, plus the generated skeleton view.
  CHECK(mesh.value()->body().count == 52 * 3);
  CHECK(mesh.value()->skeleton().count > 0);

  // The model is in metres, 0.5 m to the side; at the bind pose each joint's vertices come
  // out around the skeleton's joint (centimetres, on the axis).
  std::vector<glm::mat4> skin(mesh.value()->jointCount());
  REQUIRE(mesh.value()->skinMatrices(worldPose(column(), 0), skin));
  const SkinnedVertex& top = mesh.value()->vertices()[27];
  const glm::vec3 placed = glm::vec3(skin[top.bones[0]] * glm::vec4(top.position, 1.0f));
  CHECK(placed.y == Approx(150.0f).margin(0.5f));
  CHECK(std::abs(placed.x) == Approx(15.0f).margin(0.5f));

  const std::vector<Transform> upright = worldPose(column(), 0), bent = worldPose(column(), 1);
  Scene framing;
  framing.characters.push_back({mesh.value(), upright, kBodyColours[0], {}});
  framing.characters.push_back({mesh.value(), bent, kBodyColours[0], {}});
  // The preset frames the joints; step back so the whole column (to 150 cm) is in view.
  Camera camera = presetCamera(CameraPreset::Front, framing, float(kWidth) / kHeight);
  camera.distance *= 2.0f;
  Scene scene, empty;
  scene.floor = empty.floor = false;
  scene.characters.push_back({mesh.value(), upright, kBodyColours[0], {}});
  const QImage background = draw(empty, camera);
  const QImage first = draw(scene, camera);
  scene.characters.front().pose = bent;
  const QImage second = draw(scene, camera);
  const glm::vec3 headUp = camera.project(headMiddle(upright), kWidth, kHeight);
  const glm::vec3 headDown = camera.project(headMiddle(bent), kWidth, kHeight);
  REQUIRE(glm::length(glm::vec2(headUp) - glm::vec2(headDown)) > 40.0f);
  CHECK(differsAround(first, background, headUp));
  CHECK_FALSE(differsAround(first, background, headDown));
  CHECK(differsAround(second, background, headDown));
  CHECK_FALSE(differsAround(second, background, headUp));
}

TEST_CASE("a model that misses the body's joints is refused with the file and the joints") {
  const Motion demo = generateDemoMotion({.seconds = 0.5, .seed = 3});
  auto mesh = importCharacter(kData / "three-joint.gltf", demo.skeleton,
                              inferJointRoles(demo.skeleton), bindFloor(demo.skeleton, {0, 1, 0}));
  REQUIRE_FALSE(mesh.ok());
  const std::string text = mesh.error().text();
  INFO(text);
  CHECK(text.find("three-joint.gltf") != std::string::npos);
  CHECK(text.find("b_l_forearm") != std::string::npos);
  CHECK(text.find("rig:HIPS") != std::string::npos);
}

TEST_CASE("files without a skinned mesh are refused") {
  auto plain =
      importCharacter(kData / "plain-triangle.obj", column().skeleton,
                      inferJointRoles(column().skeleton), bindFloor(column().skeleton, {0, 1, 0}));
  REQUIRE_FALSE(plain.ok());
  CHECK(plain.error().text() == (kData / "plain-triangle.obj").string() +
                                    ": has no skinned mesh: a character model needs a mesh "
                                    "bound to named bones");
  auto missing =
      importCharacter(kData / "no-such-model.gltf", column().skeleton,
                      inferJointRoles(column().skeleton), bindFloor(column().skeleton, {0, 1, 0}));
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().text().find("no-such-model.gltf") != std::string::npos);
}
