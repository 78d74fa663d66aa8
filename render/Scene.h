#pragma once

#include "core/motion/Transform.h"
#include "render/Camera.h"
#include "render/CharacterMesh.h"
#include "render/Layout.h"

#include <array>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

namespace twh::render {

/// How characters are drawn: the skinned body, bones and joints, or the skeleton seen
/// through a translucent body.
enum class DrawMode { Mesh, Skeleton, Both };

/// Ghost-hand colours of up to four models, in order (sRGB, 0 to 1): Okabe and Ito's
/// vermillion, blue, bluish green and reddish purple, told apart with every common colour
/// vision deficiency and from the skin-coloured body.
inline constexpr std::array<glm::vec3, 4> kGhostColours = {{
    {0.835f, 0.369f, 0.000f},
    {0.000f, 0.447f, 0.698f},
    {0.000f, 0.620f, 0.451f},
    {0.800f, 0.475f, 0.655f},
}};
/// The captured hands drawn faintly under a model's in a compare pane (sRGB).
inline constexpr glm::vec3 kReferenceGhostColour{0.97f, 0.97f, 0.97f};
inline constexpr float kGhostOpacity = 0.55f;
inline constexpr float kReferenceGhostOpacity = 0.35f;
/// Body colours of the first and second character of a scene (sRGB).
inline constexpr std::array<glm::vec3, 2> kBodyColours = {
    {{0.80f, 0.69f, 0.60f}, {0.58f, 0.68f, 0.82f}}};

/// Another pose of a character whose hands alone are drawn, translucent, over the
/// character: the fingers a model synthesised, beside the captured ones.
struct GhostHands {
  std::vector<Transform> pose;        ///< world transforms, one per joint
  glm::vec3 colour{0.9f, 0.2f, 0.7f}; ///< sRGB, 0 to 1
  std::string label;                  ///< shown in the legend
  float opacity = kGhostOpacity;
};

/// One posed character.
struct SceneCharacter {
  std::shared_ptr<const CharacterMesh> mesh;
  std::vector<Transform> pose;           ///< world transforms, one per joint
  glm::vec3 colour{0.80f, 0.69f, 0.60f}; ///< sRGB body colour
  std::vector<GhostHands> ghosts;
};

/// Everything a frame shows, independent of camera and layout. Characters whose pose
/// does not match their mesh's joint count are not drawn.
struct Scene {
  std::vector<SceneCharacter> characters;
  DrawMode mode = DrawMode::Mesh;
  bool floor = true;
  bool ghosts = true;
};

/// One pane of a layout: what camera it looks through and the label it carries.
struct SceneView {
  Camera camera;
  std::string label;
};

/// One view drawn into a frame: the scene (an index into the frame's scenes) through a
/// camera, in an area of the image, with its label.
struct FrameView {
  Pane area;
  Camera camera;
  std::string label;
  std::size_t scene = 0;
  bool legend = true; ///< the ghost legend in its corner (once for a pane split in halves)
};

} // namespace twh::render
