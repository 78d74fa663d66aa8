#pragma once

// The GLSL of resources/shaders, compiled into the library (the source is generated at
// build time from those files by render/cmake/EmbedShaders.cmake).
namespace twh::render::shaders {

extern const char* const kSkinnedVert;
extern const char* const kSurfaceFrag;
extern const char* const kFloorVert;
extern const char* const kFloorFrag;
extern const char* const kBackgroundVert;
extern const char* const kBackgroundFrag;
extern const char* const kShadowFrag;

} // namespace twh::render::shaders
