# Experiment layer: what is done with the simulated plant — scenarios, the
# runner, logs (CSV, HDF5), metrics, the scorers of the estimator and the
# contact detector, the fault report, video. Depends on the plant (src/sim),
# never the reverse.
find_package(nlohmann_json 3 REQUIRED)
# log.h5 (hdf5_log.hpp): Debian's serial HDF5 through pkg-config (CMake's
# FindHDF5 would need the C language enabled for its probe).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
add_library(leggo_experiment
  contact_score.cpp
  stumble_score.cpp
  joint_speed_score.cpp
  support_margin.cpp
  estimation_score.cpp
  hdf5_log.cpp
  mcap_log.cpp
  fault_report.cpp
  scenario.cpp
  scenario_path.cpp
  run_log.cpp
  metrics.cpp
  path_progress.cpp
  path_score.cpp
  scenario_runner.cpp
  run_recorder.cpp
  run_observers.cpp
  fall_detector.cpp
  video_recorder.cpp)
target_include_directories(leggo_experiment PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_experiment PUBLIC Threads::Threads OpenGL::EGL leggo_sim leggo_io leggo_ros nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HDF5 leggo_warnings)
