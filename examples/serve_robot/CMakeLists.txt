# The serve loop as a robot team's own program (examples/serve_robot): the
# runtime library on a shared-memory driver, configured from the robot's
# files. It links no simulator library; architecture.serve_without_simulator
# checks that its binary holds no simulator symbol.
add_executable(leggo-serve-robot serve_robot.cpp)
target_link_libraries(leggo-serve-robot PRIVATE leggo_runtime leggo_config leggo_hardware leggo_warnings)
