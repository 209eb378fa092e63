add_executable(leggo
  main.cpp
  model_command.cpp
  gait_command.cpp
  bench_command.cpp
  run_command.cpp
  report_command.cpp
  plot_command.cpp
  suite_command.cpp
  suite_fault_phases.cpp
  run_pool.cpp
  progress_display.cpp
  campaign_plan.cpp
  campaign_command.cpp
  serve_command.cpp
  sim_driver_command.cpp
  teleop_command.cpp
  view_command.cpp
  view_overlay.cpp
  describe_command.cpp
  output_errors.cpp)
find_package(nlohmann_json 3 REQUIRED)
find_package(glfw3 REQUIRED)
target_link_libraries(leggo PRIVATE leggo_config leggo_control leggo_locomotion leggo_model leggo_alloc_counter leggo_runtime leggo_hardware leggo_experiment glfw lodepng CLI11::CLI11 nlohmann_json::nlohmann_json
  leggo_warnings)
# `cmake --install build --prefix P`: P/bin/leggo, and the data it finds
# beside itself in P/share/leggo (include/leggo/io/data_root.hpp).
include(GNUInstallDirs)
install(TARGETS leggo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/tools
  DESTINATION ${CMAKE_INSTALL_DATADIR}/leggo USE_SOURCE_PERMISSIONS
  PATTERN "__pycache__" EXCLUDE)

# docs/reference/: `leggo describe` of every file kind (cmake/LeggoReference.cmake;
# the test reference.up_to_date fails when the committed copy is stale).
add_custom_target(reference
  COMMAND ${CMAKE_COMMAND} -DLEGGO=$<TARGET_FILE:leggo> -DDIR=${PROJECT_SOURCE_DIR}/docs/reference -DMODE=write
          -P ${PROJECT_SOURCE_DIR}/cmake/LeggoReference.cmake
  DEPENDS leggo
  COMMENT "Writing docs/reference/ from leggo describe")
