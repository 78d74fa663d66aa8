#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/CameraPresets.h"

#include <catch2/catch.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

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

/// The hand's joints all project inside the view's area, and its larger extent spans at
/// least half the area's height.
void checkHandFills(const Scene& scene, const FrameView& view, std::size_t side) {
  const SceneCharacter& character = scene.characters.front();
  const HandLandmarks& hand = character.mesh->landmarks().hands[side];
  REQUIRE(hand.wrist >= 0);
  std::vector<int> joints{hand.wrist};
  for (const auto& finger : hand.fingers)
    joints.insert(joints.end(), finger.begin(), finger.end());
  glm::vec2 low(1e9f), high(-1e9f);
  for (int joint : joints) {
    const glm::vec3 p =
        view.camera.project(glm::vec3(character.pose[std::size_t(joint)].translation),
                            view.area.width, view.area.height);
    CHECK(p.z > 0.0f);
    low = glm::min(low, glm::vec2(p)), high = glm::max(high, glm::vec2(p));
  }
  CHECK(low.x >= 0.0f);
  CHECK(low.y >= 0.0f);
  CHECK(high.x <= float(view.area.width));
  CHECK(high.y <= float(view.area.height));
  const glm::vec2 extent = high - low;
  CHECK(std::max(extent.x, extent.y) >= 0.5f * float(view.area.height));
}

bool same(const Camera& a, const Camera& b) {
  return a.target == b.target && a.yaw == b.yaw && a.pitch == b.pitch && a.distance == b.distance &&
         a.fovY == b.fovY;
}

} // namespace

TEST_CASE("camera presets are parsed by name and refuse others") {
  for (const char* name : {"front", "side", "top", "hands", "left-hand", "right-hand", "follow"}) {
    const auto preset = parseCameraPreset(name);
    REQUIRE(preset);
    CHECK(cameraPresetName(*preset) == name);
  }
  CHECK_FALSE(parseCameraPreset("Front"));
  CHECK_FALSE(parseCameraPreset(""));
}

TEST_CASE("presets are numeric and reproducible") {
  const Scene scene = demoScene(60);
  for (auto preset :
       {CameraPreset::Front, CameraPreset::Side, CameraPreset::Top, CameraPreset::Hands,
        CameraPreset::LeftHand, CameraPreset::RightHand, CameraPreset::Follow})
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

TEST_CASE("each hand camera fills its view with its hand at every frame of a moving take") {
  // 720p: a hand camera alone, and the two halves of the hands view.
  const Pane full{0, 0, 1280, 720};
  for (bool stabilised : {false, true}) {
    for (std::size_t frame : {0u, 45u, 90u, 135u, 179u}) {
      INFO("frame " << frame << (stabilised ? ", wrist-stabilised" : ""));
      const Scene scene = demoScene(frame);
      for (CameraPreset preset : {CameraPreset::LeftHand, CameraPreset::RightHand}) {
        const std::vector<FrameView> views = presetViews(preset, scene, full, {stabilised});
        REQUIRE(views.size() == 1);
        checkHandFills(scene, views[0], preset == CameraPreset::LeftHand ? kLeft : kRight);
      }
      const std::vector<FrameView> halves =
          presetViews(CameraPreset::Hands, scene, full, {stabilised});
      REQUIRE(halves.size() == 2);
      CHECK(halves[0].label == "right hand");
      CHECK(halves[1].label == "left hand");
      CHECK(halves[0].area.x + halves[0].area.width <= halves[1].area.x);
      checkHandFills(scene, halves[0], kRight);
      checkHandFills(scene, halves[1], kLeft);
    }
  }
}

TEST_CASE("the wrist-stabilised camera turns with the wrist, fingers up") {
  for (std::size_t frame : {20u, 100u, 160u}) {
    INFO("frame " << frame);
    const Scene scene = demoScene(frame);
    const SceneCharacter& character = scene.characters.front();
    const HandLandmarks& hand = character.mesh->landmarks().hands[kRight];
    const FrameView view = presetViews(CameraPreset::RightHand, scene, {0, 0, 640, 720}, {true})[0];
    const auto at = [&](int joint) {
      return glm::vec2(
          view.camera.project(glm::vec3(character.pose[std::size_t(joint)].translation), 640, 720));
    };
    // From the wrist to the knuckles is straight up the picture (y grows downwards),
    // whatever the forearm does.
    glm::vec2 knuckles(0.0f);
    for (const auto& finger : hand.fingers)
      knuckles += at(finger.front()) / float(hand.fingers.size());
    const glm::vec2 along = glm::normalize(knuckles - at(hand.wrist));
    CHECK(along.y < -0.95f);
  }
}

TEST_CASE("a user's adjustment turns, zooms and pans any camera the same way") {
  const Camera base = presetCamera(CameraPreset::Front, demoScene(10), 16.0f / 9.0f);
  CameraAdjustment adjustment;
  CHECK_FALSE(adjustment.moved());
  CHECK(adjustment.appliedTo(base) == base);
  adjustment.yaw = 30.0f;
  adjustment.zoom = 2.0f;
  CHECK(adjustment.moved());
  const Camera moved = adjustment.appliedTo(base);
  CHECK(moved.yaw == Approx(base.yaw + 30.0f));
  CHECK(moved.distance == Approx(base.distance / 2.0f));
  CHECK(moved.target == base.target);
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
