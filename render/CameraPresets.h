#pragma once

#include "render/Camera.h"
#include "render/Layout.h"
#include "render/Scene.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace twh::render {

/// The named cameras: front and side (the body's left) of the characters' facing, top
/// down, close-ups of one hand (left, right) from the palm's side, both hands side by side
/// (each in its own half of the pane), and follow (a fixed world direction, the target on
/// the first character's hips).
enum class CameraPreset { Front, Side, Top, Hands, LeftHand, RightHand, Follow };

/// How the hand cameras move. By default a hand camera follows the hand's position from a
/// direction fixed to the body (in front, toward the midline, from above): the hand turns
/// in the picture as the forearm turns. Wrist-stabilised, it also turns with the wrist,
/// fingers up, so that only the fingers move.
struct CameraOptions {
  bool stabilised = false;
};

/// "front", "side", "top", "hands", "left-hand", "right-hand", "follow"; nullopt for
/// anything else.
std::optional<CameraPreset> parseCameraPreset(std::string_view name);
std::string_view cameraPresetName(CameraPreset preset);
/// Whether the preset's camera follows the pose (follow and the hand cameras): it is
/// recomputed at every frame rather than framed once.
bool followsPose(CameraPreset preset);

/// The preset camera for the scene's poses and an image of width / height `aspect`.
/// Deterministic: the same poses give the same numbers. An empty scene gives Camera{}, as
/// does a hand camera on a skeleton without that hand. Hands is two views (presetViews);
/// alone it gives the first, the right hand's.
Camera presetCamera(CameraPreset preset, const Scene& scene, float aspect,
                    const CameraOptions& options = {});

/// The views of a pane through a preset: the pane itself, or for Hands its two halves, the
/// right hand on the left as seen from the front. Labelled with the preset's name ("right
/// hand", "left hand" for the halves) after `prefix` and ", " when it is not empty; the
/// halves of a prefixed pane carry the prefix alone, in the first.
std::vector<FrameView> presetViews(CameraPreset preset, const Scene& scene, const Pane& pane,
                                   const CameraOptions& options = {},
                                   const std::string& prefix = {});

} // namespace twh::render
