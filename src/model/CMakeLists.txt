# Core layer: Eigen only. No MuJoCo, DDS, file or logging headers here.
add_library(leggo_model
  robot_model.cpp
  actuator_linkage.cpp
  joint_speed_envelope.cpp
  convex_hull.cpp
  leg_kinematics.cpp
  capability.cpp)
add_library(leggo::model ALIAS leggo_model)
target_include_directories(leggo_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_model PUBLIC Eigen3::Eigen PRIVATE leggo_warnings)
