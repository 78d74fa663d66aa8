# The real TWH hierarchy, embedded so the demo generator needs no file at run time.
file(READ ${PROJECT_SOURCE_DIR}/resources/twh-skeleton-hierarchy.bvh TWH_HIERARCHY_TEXT)
configure_file(TwhHierarchy.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/TwhHierarchy.cpp @ONLY)

add_library(twh_takes STATIC
  DemoTakeGenerator.cpp
  SpeechSynthesizer.cpp
  TakeScanner.cpp
  GeneaMetadata.cpp
  Transcript.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/TwhHierarchy.cpp
)
target_include_directories(twh_takes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_takes PUBLIC twh_motion twh_audio PRIVATE PkgConfig::SNDFILE)
