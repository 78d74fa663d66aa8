#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/CameraPresets.h"

#include <catch2/catch.hpp>

using namespace twh;
using namespace twh::render;

namespace {

Scene demoScene(std::size_t frame) {
  static const Motion motion = generateDemoMotion({.seconds = 2.0, .seed = 5});
  static const auto mesh = CharacterMesh::build(motion.skeleton, inferJointRoles(motion.skeleton),
                                                bindFloor(motion.skeleton, {0, 1, 0}))
                               .value();
  Scene scene;
  scene.characters.push_back({mesh, worldPose(motion, frame), {0.8f, 0.7f, 0.6f}, {}});
  return scene;
}

bool same(const Camera& a, const Camera& b) {
  return a.target == b.target && a.yaw == b.yaw && a.pitch == b.pitch && a.distance == b.distance &&
         a.fovY == b.fovY;
}

} // namespace

TEST_CASE("camera presets are parsed by name and refuse others") {
  for (const char* name : {"front", "side", "top", "hands", "follow"}) {
    const auto preset = parseCameraPreset(name);
    REQUIRE(preset);
    CHECK(cameraPresetName(*preset) == name);
  }
  CHECK_FALSE(parseCameraPreset("Front"));
  CHECK_FALSE(parseCameraPreset(""));
}

TEST_CASE("presets are numeric and reproducible") {
  const Scene scene = demoScene(60);
  for (auto preset : {CameraPreset::Front, CameraPreset::Side, CameraPreset::Top,
                      CameraPreset::Hands, CameraPreset::Follow})
    CHECK(same(presetCamera(preset, scene, 16.0f / 9.0f),
               presetCamera(preset, demoScene(60), 16.0f / 9.0f)));
  const Camera front = presetCamera(CameraPreset::Front, scene, 16.0f / 9.0f);
  const Camera side = presetCamera(CameraPreset::Side, scene, 16.0f / 9.0f);
  const Camera top = presetCamera(CameraPreset::Top, scene, 16.0f / 9.0f);
  // The demo character faces +Z: the front camera stands on +Z, the side one on +X (its left).
  CHECK(front.position().z > front.target.z + 200.0f);
  CHECK(std::abs(front.yaw) < 20.0f);
  CHECK(side.yaw == Approx(front.yaw + 90.0f));
  CHECK(side.position().x > side.target.x + 200.0f);
  CHECK(top.pitch == Approx(89.0f));
  CHECK(top.position().y > 300.0f);
  // Front frames the whole body: about mid-height, far enough for 180 cm to fit in 30 degrees.
  CHECK(front.target.y == Approx(90.0f).margin(15.0));
  CHECK(front.distance > 300.0f);
  CHECK(front.distance < 700.0f);
}

TEST_CASE("the hands camera frames both wrists closely") {
  const Scene scene = demoScene(90);
  const Camera hands = presetCamera(CameraPreset::Hands, scene, 4.0f / 3.0f);
  const Camera front = presetCamera(CameraPreset::Front, scene, 4.0f / 3.0f);
  CHECK(hands.distance < 0.6f * front.distance);
  const auto& character = scene.characters.front();
  for (int wrist : {character.mesh->landmarks().leftHand.front(),
                    character.mesh->landmarks().rightHand.front()}) {
    const glm::vec3 p =
        hands.project(glm::vec3(character.pose[std::size_t(wrist)].translation), 640, 480);
    CHECK(p.z > 0.0f);
    CHECK(p.x > 0.0f);
    CHECK(p.x < 640.0f);
    CHECK(p.y > 0.0f);
    CHECK(p.y < 480.0f);
  }
}

TEST_CASE("orbit, pan and zoom change the camera by the numbers given") {
  Camera camera;
  camera.target = {10.0f, 100.0f, -5.0f};
  camera.yaw = 0.0f;
  camera.pitch = 0.0f;
  camera.distance = 300.0f;
  CHECK(camera.position().x == Approx(10.0f));
  CHECK(camera.position().z == Approx(295.0f));
  const glm::vec3 centre = camera.project(camera.target, 640, 480);
  CHECK(centre.x == Approx(320.0f));
  CHECK(centre.y == Approx(240.0f));

  camera.orbit(90.0f, 0.0f);
  CHECK(camera.position().x == Approx(310.0f));
  CHECK(camera.position().z == Approx(-5.0f).margin(1e-3));
  camera.orbit(0.0f, 500.0f);
  CHECK(camera.pitch == Approx(89.5f));

  camera.zoom(2.0f);
  CHECK(camera.distance == Approx(150.0f));
  camera.zoom(0.0f);
  CHECK(camera.distance == Approx(150.0f));

  Camera flat;
  flat.yaw = 0.0f;
  flat.pitch = 0.0f;
  const glm::vec3 before = flat.target;
  flat.pan(0.5f, 0.0f); // half the visible height to the right (+X seen from +Z)
  const float height = 2.0f * flat.distance * std::tan(glm::radians(flat.fovY) * 0.5f);
  CHECK(flat.target.x - before.x == Approx(0.5f * height));
  CHECK(flat.target.y == Approx(before.y));
}

TEST_CASE("an empty scene gives the default camera") {
  CHECK(same(presetCamera(CameraPreset::Hands, Scene{}, 1.0f), Camera{}));
}
