add_executable(leggo
  main.cpp
  model_command.cpp
  gait_command.cpp
  bench_command.cpp
  run_command.cpp
  report_command.cpp
  suite_command.cpp
  run_pool.cpp
  campaign_plan.cpp
  campaign_command.cpp
  serve_command.cpp
  teleop_command.cpp
  view_command.cpp)
find_package(nlohmann_json 3 REQUIRED)
find_package(glfw3 REQUIRED)
target_link_libraries(leggo PRIVATE leggo_config leggo_control leggo_locomotion leggo_model leggo_alloc_counter leggo_runtime leggo_sim glfw lodepng CLI11::CLI11 nlohmann_json::nlohmann_json
  leggo_warnings)
# Where `leggo` looks for config/ when no --robot is given and it is run from
# outside the source tree.
target_compile_definitions(leggo PRIVATE LEGGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
