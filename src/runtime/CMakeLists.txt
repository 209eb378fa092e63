# Runtime layer: what runs a robot — the periodic loop and real-time setup,
# the robot state machine, the command guard and arbiter, the DDS bridge
# with ROS 2's wire types, and the serve loop (serve_loop.hpp) with its
# plants (a driver over shared memory: shm_plant.hpp). Depends on the core,
# config and hardware; never on the simulator.
find_package(Threads REQUIRED)
find_package(fastrtps REQUIRED)
add_library(leggo_runtime realtime.cpp command_guard.cpp command_arbiter.cpp periodic_loop.cpp robot_state_machine.cpp
  health_diagnostics.cpp
  dds_bridge.cpp
  serve_publisher.cpp
  serve_loop.cpp
  shm_plant.cpp)
target_include_directories(leggo_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_runtime PUBLIC Threads::Threads leggo_ros leggo_control leggo_locomotion leggo_config leggo_hardware
  PRIVATE fastrtps leggo_warnings)
