add_library(twh_audio STATIC Audio.cpp)
target_include_directories(twh_audio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_audio PRIVATE PkgConfig::SNDFILE)
