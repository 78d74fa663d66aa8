#include "core/motion/FingerDetection.h"
#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/CameraPresets.h"
#include "render/CpuFxaa.h"
#include "render/FxaaRegion.h"
#include "render/OffscreenRenderer.h"

#include <QGuiApplication>
#include <QImage>
#include <array>
#include <catch2/catch.hpp>
#include <cstdlib>

using namespace twh;
using namespace twh::render;

namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 360;
constexpr std::size_t kFrame = 150;
constexpr glm::vec3 kGhostColour{1.0f, 0.0f, 1.0f};

/// The Qt application and one offscreen renderer for the whole test process.
struct Gl {
  int argc = 1;
  char name[16] = "test_render";
  char* argv[2] = {name, nullptr};
  QGuiApplication application{argc, argv};
  std::unique_ptr<OffscreenRenderer> renderer = OffscreenRenderer::create(4).value();
};

OffscreenRenderer& renderer() {
  static Gl gl;
  return *gl.renderer;
}

const Motion& demo() {
  static const Motion motion = generateDemoMotion({.seconds = 2.0, .seed = 7});
  return motion;
}

std::shared_ptr<const CharacterMesh> demoMesh() {
  static const auto mesh = CharacterMesh::build(demo().skeleton, inferJointRoles(demo().skeleton),
                                                bindFloor(demo().skeleton, {0, 1, 0}))
                               .value();
  return mesh;
}

/// The demo take with every finger joint of both hands bent by `degrees` about its
/// curl (Z) axis, or unchanged for 0.
std::vector<Transform> posed(double curlDegrees) {
  Motion motion = demo();
  for (int j : inferJointRoles(motion.skeleton).fingerJoints()) {
    const JointChannels& channels = motion.skeleton.channels[std::size_t(j)];
    for (int c = 0; c < channels.count; ++c)
      if (channels.types[std::size_t(c)] == ChannelType::Zrotation)
        motion.frame(kFrame)[channels.first + std::size_t(c)] += curlDegrees;
  }
  return worldPose(motion, kFrame);
}

Scene demoScene() {
  Scene scene;
  scene.characters.push_back({demoMesh(), posed(0.0), {0.80f, 0.69f, 0.60f}, {}});
  return scene;
}

QImage draw(const Scene& scene, const Camera& camera, int width = kWidth, int height = kHeight) {
  const SceneView view{camera, ""};
  auto image = renderer().render(scene, Layout::Single, {&view, 1}, width, height);
  REQUIRE(image.ok());
  return image.value();
}

Camera preset(CameraPreset which, const Scene& scene, int width = kWidth, int height = kHeight) {
  return presetCamera(which, scene, float(width) / float(height));
}

int channelDistance(QRgb a, QRgb b) {
  return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
         std::abs(qBlue(a) - qBlue(b));
}

/// Pixels that differ by more than `threshold` (sum over R, G, B) inside the rectangle.
int differing(const QImage& a, const QImage& b, QRect area = {}, int threshold = 24) {
  if (area.isNull()) area = a.rect();
  int count = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x)
      count += channelDistance(a.pixel(x, y), b.pixel(x, y)) > threshold;
  return count;
}

/// Magenta-ish pixels (the ghost colour over any body colour) inside the rectangle.
int ghostPixels(const QImage& image, QRect area) {
  int count = 0;
  for (int y = std::max(area.top(), 0); y <= std::min(area.bottom(), image.height() - 1); ++y)
    for (int x = std::max(area.left(), 0); x <= std::min(area.right(), image.width() - 1); ++x) {
      const QRgb p = image.pixel(x, y);
      count += qRed(p) > qGreen(p) + 50 && qBlue(p) > qGreen(p) + 50;
    }
  return count;
}

QRect around(glm::vec3 projected, int radius) {
  return {int(projected.x) - radius, int(projected.y) - radius, 2 * radius + 1, 2 * radius + 1};
}

} // namespace

TEST_CASE("front view: the character stands centred and covers a plausible area") {
  const Scene scene = demoScene();
  const Camera camera = preset(CameraPreset::Front, scene);
  Scene empty = scene;
  empty.characters.front().pose.clear(); // not drawn, but the floor stays
  const QImage image = draw(scene, camera);
  const QImage background = draw(empty, camera);
  int count = 0, top = kHeight, bottom = 0;
  double sumX = 0.0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (channelDistance(image.pixel(x, y), background.pixel(x, y)) > 24) {
        ++count, sumX += x;
        top = std::min(top, y), bottom = std::max(bottom, y);
      }
  const double coverage = double(count) / (kWidth * kHeight);
  CHECK(coverage > 0.04);
  CHECK(coverage < 0.35);
  CHECK(sumX / count == Approx(kWidth / 2.0).margin(kWidth * 0.08));
  CHECK(bottom - top > kHeight * 0.6);

  // The head and both wrists are drawn where forward kinematics and the camera put them.
  const auto& character = scene.characters.front();
  for (int joint : {demo().skeleton.find("b_head"), demo().skeleton.find("b_l_wrist"),
                    demo().skeleton.find("b_r_wrist")}) {
    INFO(demo().skeleton.names[std::size_t(joint)]);
    const glm::vec3 p =
        camera.project(glm::vec3(character.pose[std::size_t(joint)].translation), kWidth, kHeight);
    CHECK(differing(image, background, around(p, 2)) > 0);
  }
}

TEST_CASE("skeleton and mesh modes draw different pictures") {
  Scene scene = demoScene();
  const Camera camera = preset(CameraPreset::Front, scene);
  Scene empty = scene;
  empty.characters.clear();
  const QImage background = draw(empty, camera);
  const QImage mesh = draw(scene, camera);
  scene.mode = DrawMode::Skeleton;
  const QImage skeleton = draw(scene, camera);
  scene.mode = DrawMode::Both;
  const QImage both = draw(scene, camera);
  CHECK(differing(mesh, skeleton) > kWidth * kHeight / 50);
  CHECK(differing(skeleton, background) > 500);
  CHECK(differing(skeleton, background) < differing(mesh, background) / 2);
  CHECK(differing(both, mesh) > 500);
  CHECK(differing(both, skeleton) > 500);
}

TEST_CASE("bending the fingers changes the hands close-up") {
  const Scene scene = demoScene();
  const Camera camera = preset(CameraPreset::Hands, scene);
  Scene curled = scene;
  curled.characters.front().pose = posed(45.0);
  const QImage open = draw(scene, camera);
  const QImage closed = draw(curled, camera);
  CHECK(differing(open, closed) > kWidth * kHeight / 100);

  // Readable size: a finger (knuckle to fingertip) spans tens of pixels in this view.
  const auto& pose = scene.characters.front().pose;
  const glm::vec3 knuckle =
      camera.project(glm::vec3(pose[std::size_t(demo().skeleton.find("b_r_middle1"))].translation),
                     kWidth, kHeight);
  const glm::vec3 tip =
      camera.project(glm::vec3(pose[std::size_t(demo().skeleton.find("b_r_middle3"))].translation),
                     kWidth, kHeight);
  CHECK(glm::length(glm::vec2(tip) - glm::vec2(knuckle)) > 20.0f);
}

TEST_CASE("ghost hands add the model's colour around the wrists, only when shown") {
  Scene scene = demoScene();
  scene.characters.front().ghosts.push_back({posed(40.0), kGhostColour, "model"});
  const Camera camera = preset(CameraPreset::Hands, scene);
  const auto& pose = scene.characters.front().pose;
  int near = 0;
  const QImage with = draw(scene, camera);
  for (const char* wrist : {"b_l_wrist", "b_r_wrist"}) {
    const glm::vec3 p = camera.project(
        glm::vec3(pose[std::size_t(demo().skeleton.find(wrist))].translation), kWidth, kHeight);
    near += ghostPixels(with, around(p, 60));
  }
  CHECK(near > 200);
  scene.ghosts = false;
  CHECK(ghostPixels(draw(scene, camera), QRect(0, 0, kWidth, kHeight)) < 5);
  scene.ghosts = true;
  scene.characters.front().ghosts.clear();
  CHECK(ghostPixels(draw(scene, camera), QRect(0, 0, kWidth, kHeight)) < 5);
}

TEST_CASE("all four panes of a grid are drawn and differ") {
  const Scene scene = demoScene();
  Scene empty = scene;
  empty.characters.clear();
  const int width = 640, height = 480;
  const auto panes = layoutPanes(Layout::Grid, width, height);
  std::vector<SceneView> views;
  for (auto which :
       {CameraPreset::Front, CameraPreset::Side, CameraPreset::Top, CameraPreset::Hands})
    views.push_back({preset(which, scene, panes[0].width, panes[0].height),
                     std::string(cameraPresetName(which))});
  const auto grid = renderer().render(scene, Layout::Grid, views, width, height);
  const auto bare = renderer().render(empty, Layout::Grid, views, width, height);
  REQUIRE(grid.ok());
  REQUIRE(bare.ok());
  std::vector<QImage> cut;
  for (const Pane& pane : panes) {
    const QRect rect(pane.x, pane.y, pane.width, pane.height);
    CHECK(differing(grid.value(), bare.value(), rect) > pane.width * pane.height / 50);
    cut.push_back(grid.value().copy(rect));
  }
  for (std::size_t a = 0; a < cut.size(); ++a)
    for (std::size_t b = a + 1; b < cut.size(); ++b)
      CHECK(differing(cut[a], cut[b]) > cut[a].width() * cut[a].height() / 20);
}

TEST_CASE("the same scene renders to identical pixels") {
  const Scene scene = demoScene();
  const Camera camera = preset(CameraPreset::Side, scene);
  CHECK(draw(scene, camera) == draw(scene, camera));
}

TEST_CASE("still cameras get the backdrop copied with the pixels it is drawn with") {
  const Scene scene = demoScene();
  renderer();                                      // starts the QGuiApplication
  auto still = OffscreenRenderer::create(0, true); // as export
  REQUIRE(still.ok());
  auto frame = [&](OffscreenRenderer& gl, const Camera& camera, Layout layout) {
    std::vector<SceneView> views(std::size_t(paneCount(layout)), SceneView{camera, ""});
    auto image = gl.render(scene, layout, views, kWidth, kHeight);
    REQUIRE(image.ok());
    return image.value();
  };
  const Camera camera = preset(CameraPreset::Side, scene);
  const QImage drawn = frame(*still.value(), camera, Layout::Single);
  CHECK(still.value()->backdropBuilds() == 0); // seen once: drawn directly
  const QImage built = frame(*still.value(), camera, Layout::Single);
  const QImage copied = frame(*still.value(), camera, Layout::Single);
  CHECK(still.value()->backdropBuilds() == 1);
  CHECK(still.value()->backdropCopies() == 2);
  CHECK(differing(built, drawn, QRect(0, 0, kWidth, kHeight), 0) == 0);
  CHECK(differing(copied, drawn, QRect(0, 0, kWidth, kHeight), 0) == 0);

  // A camera that moves gets its own backdrop, never the kept one.
  Camera turned = camera;
  turned.orbit(25.0f, 10.0f);
  const QImage moved = frame(*still.value(), turned, Layout::Single);
  auto fresh = OffscreenRenderer::create(0, true);
  REQUIRE(fresh.ok());
  CHECK(differing(moved, frame(*fresh.value(), turned, Layout::Single),
                  QRect(0, 0, kWidth, kHeight), 0) == 0);
  CHECK(differing(moved, copied, QRect(0, 0, kWidth, kHeight), 0) > kWidth * kHeight / 20);
  CHECK(still.value()->backdropBuilds() == 1);

  // A grid's four panes are kept as one image: the gaps between them included.
  const QImage grid = frame(*still.value(), camera, Layout::Grid);
  frame(*still.value(), camera, Layout::Grid);
  const QImage gridCopied = frame(*still.value(), camera, Layout::Grid);
  CHECK(still.value()->backdropBuilds() == 2);
  CHECK(differing(gridCopied, grid, QRect(0, 0, kWidth, kHeight), 0) == 0);
}

TEST_CASE("frames submitted two at a time read back as the same pictures as one at a time") {
  Scene straight = demoScene();
  Scene bent = demoScene();
  bent.characters.front().pose = posed(60.0);
  const Camera camera = preset(CameraPreset::Hands, straight);
  const QImage straightAlone = draw(straight, camera);
  const QImage bentAlone = draw(bent, camera);
  REQUIRE(straightAlone != bentAlone);
  const SceneView view{camera, "hands"};
  OffscreenRenderer& gl = renderer();
  REQUIRE(gl.submit({&straight, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  REQUIRE(gl.submit({&bent, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  CHECK(gl.inFlight() == 2);
  // A third frame would draw into the first one's framebuffer before it is read.
  CHECK_FALSE(gl.submit({&bent, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  CHECK_FALSE(gl.render(straight, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  auto first = gl.collect();
  auto second = gl.collect();
  REQUIRE(first.ok());
  REQUIRE(second.ok());
  // The labels are painted at collection too: the views carry one here.
  CHECK(differing(first.value(), straightAlone, QRect(0, 40, kWidth, kHeight - 40), 0) == 0);
  CHECK(differing(second.value(), bentAlone, QRect(0, 40, kWidth, kHeight - 40), 0) == 0);
  CHECK_FALSE(gl.collect().ok());
}

TEST_CASE("frames still in flight are dropped cleanly: discarded or when the renderer goes") {
  Scene straight = demoScene();
  Scene bent = demoScene();
  bent.characters.front().pose = posed(60.0);
  const Camera camera = preset(CameraPreset::Front, straight);
  const SceneView view{camera, ""};
  renderer(); // starts the QGuiApplication
  {
    auto gl = OffscreenRenderer::create(0, true);
    REQUIRE(gl.ok());
    REQUIRE(gl.value()->submit({&straight, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
    REQUIRE(gl.value()->submit({&bent, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  } // destroyed with two frames being read back
  auto gl = OffscreenRenderer::create(0, true);
  REQUIRE(gl.ok());
  const QImage straightAlone =
      gl.value()->render(straight, Layout::Single, {&view, 1}, kWidth, kHeight).value();
  REQUIRE(gl.value()->submit({&straight, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  REQUIRE(gl.value()->submit({&straight, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  gl.value()->discardInFlight();
  CHECK(gl.value()->inFlight() == 0);
  // The next frames draw into the framebuffers the discarded ones were read from.
  REQUIRE(gl.value()->submit({&bent, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  REQUIRE(gl.value()->submit({&straight, 1}, Layout::Single, {&view, 1}, kWidth, kHeight).ok());
  const QImage bentThen = gl.value()->collect().value();
  const QImage straightThen = gl.value()->collect().value();
  CHECK(differing(bentThen, straightAlone) > 100);
  CHECK(differing(straightThen, straightAlone, QRect(0, 0, kWidth, kHeight), 0) == 0);
}

TEST_CASE("resizing and re-creating the renderer keeps the pictures") {
  const Scene scene = demoScene();
  const Camera camera = preset(CameraPreset::Front, scene, 200, 150);
  const QImage small = draw(scene, camera, 200, 150);
  const QImage large = draw(scene, camera, 640, 360);
  CHECK(small.size() == QSize(200, 150));
  CHECK(large.size() == QSize(640, 360));
  CHECK(draw(scene, camera, 200, 150) == small);
  for (int round = 0; round < 2; ++round) {
    auto fresh = OffscreenRenderer::create(4);
    REQUIRE(fresh.ok());
    const SceneView view{camera, ""};
    auto image = fresh.value()->render(scene, Layout::Single, {&view, 1}, 200, 150);
    REQUIRE(image.ok());
    CHECK(image.value() == small);
  }
}

TEST_CASE("requests the renderer cannot honour are refused") {
  const Scene scene = demoScene();
  const SceneView view{preset(CameraPreset::Front, scene), ""};
  CHECK_FALSE(renderer().render(scene, Layout::Grid, {&view, 1}, 320, 240).ok());
  CHECK_FALSE(renderer().render(scene, Layout::Single, {&view, 1}, 8, 240).ok());
  CHECK_FALSE(renderer().render(scene, Layout::Single, {&view, 1}, 320, 9000).ok());
}

TEST_CASE("FXAA smooths the character's edges as 4x MSAA does") {
  Scene scene = demoScene();
  scene.floor = false; // its grid lines are smoothed in floor.frag already
  const Camera camera = preset(CameraPreset::Front, scene);
  const QImage multisampled = draw(scene, camera); // also starts the QGuiApplication
  auto plain = OffscreenRenderer::create(0, false);
  auto smoothed = OffscreenRenderer::create(0, true);
  REQUIRE(plain.ok());
  REQUIRE(smoothed.ok());
  const SceneView view{camera, ""};
  const QImage aliased =
      plain.value()->render(scene, Layout::Single, {&view, 1}, kWidth, kHeight).value();
  const QImage fxaa =
      smoothed.value()->render(scene, Layout::Single, {&view, 1}, kWidth, kHeight).value();
  // Jagged edges are steps between neighbours: smoothing lowers the sum of the steps.
  auto steps = [](const QImage& image) {
    long total = 0;
    for (int y = 0; y + 1 < image.height(); ++y)
      for (int x = 0; x + 1 < image.width(); ++x)
        total += channelDistance(image.pixel(x, y), image.pixel(x + 1, y)) +
                 channelDistance(image.pixel(x, y), image.pixel(x, y + 1));
    return total;
  };
  const long jagged = steps(aliased), fxaaSteps = steps(fxaa), msaaSteps = steps(multisampled);
  INFO("steps: aliased " << jagged << ", FXAA " << fxaaSteps << ", MSAA " << msaaSteps);
  CHECK(msaaSteps < jagged * 98 / 100);
  CHECK(fxaaSteps < jagged * 98 / 100);
  // It changes edges only: most pixels are as drawn.
  CHECK(differing(fxaa, aliased, {}, 12) > 100);
  CHECK(differing(fxaa, aliased, {}, 12) < kWidth * kHeight / 20);
}

TEST_CASE("FXAA changes only its regions, each read from the picture as drawn") {
  Scene scene = demoScene();
  scene.floor = false;
  const Camera camera = preset(CameraPreset::Front, scene);
  renderer(); // starts the QGuiApplication
  auto plain = OffscreenRenderer::create(0, false);
  REQUIRE(plain.ok());
  const SceneView view{camera, ""};
  // FXAA regions are in OpenGL's rows (bottom first).
  const QImage aliased =
      plain.value()->render(scene, Layout::Single, {&view, 1}, kWidth, kHeight).value().mirrored();
  REQUIRE(aliased.format() == QImage::Format_RGBX8888);
  // Two regions 2 px apart through the middle of the character (as neighbouring panes'),
  // the second off the origin and reaching past the image.
  const std::array<FxaaRegion, 2> regions{
      {{0, 0, kWidth / 2 - 1, kHeight}, {kWidth / 2 + 1, 20, kWidth / 2 + 40, kHeight - 20}}};

  QImage onCpu = aliased;
  CpuFxaa().apply(onCpu, regions);

  // Outside the regions the picture stays as drawn; inside, the edges are smoothed.
  long changed = 0, outside = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool inside = std::any_of(regions.begin(), regions.end(), [&](const FxaaRegion& r) {
        return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
      });
      (inside ? changed : outside) += onCpu.pixel(x, y) != aliased.pixel(x, y);
    }
  INFO("smoothed " << changed << " pixels");
  CHECK(changed > 500);
  CHECK(outside == 0);
  // Each region reads the picture as it was before the call, not its neighbour's result.
  QImage firstAlone = aliased, secondAlone = aliased;
  CpuFxaa().apply(firstAlone, {&regions[0], 1});
  CpuFxaa().apply(secondAlone, {&regions[1], 1});
  long unlikeAlone = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      unlikeAlone += onCpu.pixel(x, y) != (x < kWidth / 2 ? firstAlone : secondAlone).pixel(x, y);
  CHECK(unlikeAlone == 0);
}
