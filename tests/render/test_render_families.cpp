// The generated body of skeletons from other naming families (tests/data/bvh/families):
// joined from the pelvis to the feet, standing on the floor, hands framed by the hands camera.
#include "core/motion/BvhReader.h"
#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"
#include "render/CameraPresets.h"
#include "render/OffscreenRenderer.h"

#include <QGuiApplication>
#include <QImage>
#include <catch2/catch.hpp>
#include <filesystem>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

using namespace twh;
using namespace twh::render;

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
const std::filesystem::path kFamilies = std::filesystem::path(TWH_TEST_DATA) / "bvh" / "families";

OffscreenRenderer& renderer() {
  static int argc = 1;
  static char name[] = "test_render_families";
  static char* argv[] = {name, nullptr};
  static QGuiApplication application(argc, argv);
  static const auto instance = OffscreenRenderer::create(0).value();
  return *instance;
}

struct Family {
  Motion motion;
  SkeletonRoles roles;
  std::shared_ptr<const CharacterMesh> mesh;
};

Family load(const std::string& stem) {
  auto file = readBvh(kFamilies / (stem + ".bvh"));
  REQUIRE(file.ok());
  Family family{std::move(file->motion), {}, {}};
  family.roles = inferJointRoles(family.motion.skeleton);
  auto mesh = CharacterMesh::build(family.motion.skeleton, family.roles,
                                   groundHeight(family.motion, family.roles));
  REQUIRE(mesh.ok());
  family.mesh = mesh.value();
  return family;
}

Scene sceneOf(const Family& family, std::size_t frame) {
  Scene scene;
  scene.floor = false;
  scene.characters.push_back(
      {family.mesh, worldPose(family.motion, frame), {0.80f, 0.69f, 0.60f}, {}});
  return scene;
}

/// Pixels of the body: those that differ from the same view without it.
std::vector<char> bodyMask(const QImage& image, const QImage& empty) {
  std::vector<char> mask(std::size_t(image.width() * image.height()), 0);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb a = image.pixel(x, y), b = empty.pixel(x, y);
      mask[std::size_t(y * image.width() + x)] = std::abs(qRed(a) - qRed(b)) +
                                                     std::abs(qGreen(a) - qGreen(b)) +
                                                     std::abs(qBlue(a) - qBlue(b)) >
                                                 12;
    }
  return mask;
}

/// Sizes of the 8-connected regions of the mask, largest first.
std::vector<std::size_t> regions(std::vector<char> mask, int width, int height) {
  std::vector<std::size_t> sizes;
  std::vector<int> stack;
  for (int start = 0; start < width * height; ++start) {
    if (!mask[std::size_t(start)]) continue;
    std::size_t size = 0;
    stack.push_back(start);
    mask[std::size_t(start)] = 0;
    while (!stack.empty()) {
      const int at = stack.back();
      stack.pop_back();
      ++size;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = at % width + dx, y = at / width + dy;
          if (x < 0 || y < 0 || x >= width || y >= height || !mask[std::size_t(y * width + x)])
            continue;
          mask[std::size_t(y * width + x)] = 0;
          stack.push_back(y * width + x);
        }
    }
    sizes.push_back(size);
  }
  std::sort(sizes.rbegin(), sizes.rend());
  return sizes;
}

} // namespace

TEST_CASE("every family's body is one piece from the head to the feet and stands on the floor") {
  for (const char* stem : {"twh", "mixamo", "cmu", "biovision", "humanik", "optitrack", "xsens",
                           "blender", "renamed"}) {
    INFO(stem);
    const Family family = load(stem);
    const Scene scene = sceneOf(family, 0);
    // The lowest skinned vertex of the body at the first frame, against the floor.
    std::vector<glm::mat4> matrices(family.mesh->jointCount());
    REQUIRE(family.mesh->skinMatrices(scene.characters.front().pose, matrices));
    float lowest = 1e30f;
    const IndexRange body = family.mesh->body();
    for (std::uint32_t i = body.first; i < body.first + body.count; ++i) {
      const SkinnedVertex& v = family.mesh->vertices()[family.mesh->indices()[i]];
      glm::vec4 p(0.0f);
      for (int k = 0; k < 4; ++k)
        p += v.weights[std::size_t(k)] *
             (matrices[v.bones[std::size_t(k)]] * glm::vec4(v.position, 1.0f));
      lowest = std::min(lowest, p.y);
    }
    const float cm = family.mesh->frame().unit;
    CHECK(std::abs(lowest - family.mesh->frame().floor) < 1.0f * cm);

    const SceneView view{presetCamera(CameraPreset::Front, scene, float(kWidth) / kHeight), ""};
    auto image = renderer().render(scene, Layout::Single, {&view, 1}, kWidth, kHeight);
    REQUIRE(image.ok());
    Scene empty = scene;
    empty.characters.front().pose.clear(); // not drawn
    auto background = renderer().render(empty, Layout::Single, {&view, 1}, kWidth, kHeight);
    REQUIRE(background.ok());
    const std::vector<std::size_t> sizes =
        regions(bodyMask(image.value(), background.value()), kWidth, kHeight);
    REQUIRE_FALSE(sizes.empty());
    std::size_t all = 0;
    for (std::size_t size : sizes)
      all += size;
    INFO("regions: " << sizes.size() << ", largest " << sizes.front() << " of " << all
                     << " pixels");
    CHECK(sizes.front() > 2000);
    CHECK(double(sizes.front()) >= 0.995 * double(all));
  }
}

TEST_CASE("each hand camera fills its view with that hand, in every family") {
  for (const char* stem :
       {"mixamo", "biovision", "optitrack", "cmu", "humanik", "blender", "xsens"}) {
    for (bool stabilised : {false, true}) {
      INFO(stem << (stabilised ? ", wrist-stabilised" : ""));
      const Family family = load(stem);
      const Scene scene = sceneOf(family, 0);
      for (std::size_t side : {kLeft, kRight}) {
        const std::vector<FrameView> views =
            presetViews(side == kLeft ? CameraPreset::LeftHand : CameraPreset::RightHand, scene,
                        {0, 0, 1280, 720}, {stabilised});
        REQUIRE(views.size() == 1);
        const Camera& camera = views[0].camera;
        glm::vec2 low(1e9f), high(-1e9f);
        std::vector<int> joints{family.roles.hands[side]};
        for (const auto& finger : family.roles.fingers[side])
          joints.insert(joints.end(), finger.begin(), finger.end());
        for (int joint : joints) {
          const glm::vec3 p = camera.project(
              glm::vec3(scene.characters.front().pose[std::size_t(joint)].translation), 1280, 720);
          low = glm::min(low, glm::vec2(p)), high = glm::max(high, glm::vec2(p));
        }
        CHECK(low.x >= 0.0f);
        CHECK(low.y >= 0.0f);
        CHECK(high.x <= 1280.0f);
        CHECK(high.y <= 720.0f);
        CHECK(std::max(high.x - low.x, high.y - low.y) >= 360.0f);
        // A close-up of that hand: the other one, an arm span away, is out of the picture.
        const glm::vec3 other =
            camera.project(glm::vec3(scene.characters.front()
                                         .pose[std::size_t(family.roles.hands[1 - side])]
                                         .translation),
                           1280, 720);
        CHECK((other.z < 0.0f || other.x < 0.0f || other.x > 1280.0f || other.y < 0.0f ||
               other.y > 720.0f));
      }
    }
  }
}
