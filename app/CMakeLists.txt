add_executable(twh
  cli/main.cpp
  cli/CommandLine.cpp
  cli/BvhInput.cpp
  cli/BenchCommand.cpp
  cli/BenchBvhCommand.cpp
  cli/DemoCommand.cpp
  cli/InfoCommand.cpp
  cli/PoseCommand.cpp
  cli/ScanCommand.cpp
  cli/FeaturesCommand.cpp
  cli/BenchFeaturesCommand.cpp
)
target_link_libraries(twh PRIVATE twh_motion twh_audio twh_features twh_takes nlohmann_json::nlohmann_json assimp::assimp)
