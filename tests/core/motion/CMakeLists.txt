twh_add_test(test_motion
  SOURCES test_bvh_reader.cpp test_bvh_writer.cpp test_finger_detection.cpp
          test_forward_kinematics.cpp test_joint_roles.cpp test_resample.cpp test_rotation.cpp
  LIBS twh_motion assimp::assimp)
