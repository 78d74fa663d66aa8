# render/: OpenGL 3.3 core drawing of posed characters into any framebuffer (a widget's or
# an offscreen one). Knows core's types, nothing of widgets.
set(TWH_SHADERS
  ${PROJECT_SOURCE_DIR}/resources/shaders/skinned.vert
  ${PROJECT_SOURCE_DIR}/resources/shaders/surface.frag
  ${PROJECT_SOURCE_DIR}/resources/shaders/floor.vert
  ${PROJECT_SOURCE_DIR}/resources/shaders/floor.frag
  ${PROJECT_SOURCE_DIR}/resources/shaders/background.vert
  ${PROJECT_SOURCE_DIR}/resources/shaders/background.frag
  ${PROJECT_SOURCE_DIR}/resources/shaders/shadow.frag
)
set(TWH_SHADER_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/ShaderSources.cpp)
add_custom_command(
  OUTPUT ${TWH_SHADER_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${TWH_SHADER_SOURCE} "-DSHADERS=${TWH_SHADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${TWH_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(twh_render STATIC
  Backdrop.cpp
  BodyParts.cpp
  BodyShapes.cpp
  Camera.cpp
  CameraPresets.cpp
  CharacterMesh.cpp
  ContactShadow.cpp
  DyadPlacement.cpp
  CpuFxaa.cpp
  FxaaRegion.cpp
  HeadlessDisplay.cpp
  HeapRetention.cpp
  ImportedCharacter.cpp
  Layout.cpp
  OffscreenRenderer.cpp
  PaneOverlay.cpp
  ReadbackThread.cpp
  SceneRenderer.cpp
  SegmentShape.cpp
  ShaderProgram.cpp
  ${TWH_SHADER_SOURCE}
)
target_include_directories(twh_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_render PUBLIC twh_motion glm::glm Qt6::Gui Qt6::OpenGL)
target_link_libraries(twh_render PRIVATE assimp::assimp)
