# Runtime layer: the real-time process setup (the 800 Hz loop, state machine
# and DDS bridge come here too). Depends on the core, never the reverse.
find_package(Threads REQUIRED)
find_package(fastrtps REQUIRED)
add_library(leggo_runtime realtime.cpp command_guard.cpp command_arbiter.cpp periodic_loop.cpp robot_state_machine.cpp
  ros_messages.cpp
  health_diagnostics.cpp
  dds_bridge.cpp)
target_include_directories(leggo_runtime PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(leggo_runtime PUBLIC Threads::Threads leggo_control leggo_locomotion PRIVATE fastrtps leggo_warnings)
