#pragma once

#include "render/Camera.h"
#include "render/Scene.h"

#include <optional>
#include <string_view>

namespace twh::render {

/// The named cameras: front and side (the body's left) of the characters' facing, top
/// down, a close-up framing both hands, and follow (a fixed world direction, the target
/// on the first character's hips).
enum class CameraPreset { Front, Side, Top, Hands, Follow };

/// "front", "side", "top", "hands", "follow"; nullopt for anything else.
std::optional<CameraPreset> parseCameraPreset(std::string_view name);
std::string_view cameraPresetName(CameraPreset preset);

/// The preset camera for the scene's poses and an image of width / height `aspect`.
/// Deterministic: the same poses give the same numbers. An empty scene gives Camera{}.
Camera presetCamera(CameraPreset preset, const Scene& scene, float aspect);

} // namespace twh::render
