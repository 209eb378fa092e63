# Sim layer: the simulated plant — MuJoCo, the model builder (MJCF, URDF),
# terrains, the two-mass SEAs, latency, encoders, noise, model error and
# faults. Depends on the core and the config layer; the experiment layer
# (src/experiment) is built on it, never the reverse.
find_package(mujoco REQUIRED)
add_library(leggo_sim
  sea_actuator.cpp
  two_mass_sea.cpp
  plant_loader.cpp
  model_error.cpp
  terrain.cpp
  terrain_features.cpp
  model_builder.cpp
  mujoco_warnings.cpp
  simulator.cpp
  imu_model.cpp
  slam_pose.cpp
  height_scanner.cpp
  fault.cpp)
target_include_directories(leggo_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_sim PUBLIC leggo_control leggo_config leggo_io leggo_model mujoco::mujoco yaml-cpp PRIVATE leggo_warnings)
