add_library(twh_motion STATIC
  BvhHierarchy.cpp
  BvhMotion.cpp
  BvhReader.cpp
  BvhText.cpp
  BvhWriter.cpp
  FingerDetection.cpp
  ForwardKinematics.cpp
  JointRoleFile.cpp
  JointRoles.cpp
  Resample.cpp
  Rotation.cpp
  Skeleton.cpp
  Transform.cpp
)
target_include_directories(twh_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twh_motion PUBLIC glm::glm twh_io PRIVATE Threads::Threads nlohmann_json::nlohmann_json)
