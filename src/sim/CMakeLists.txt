# Sim layer: the MuJoCo plant, terrains, scenarios and runs. Depends on the
# core and the config layer, never the reverse.
find_package(mujoco REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# log.h5 (hdf5_log.hpp): Debian's serial HDF5 through pkg-config (CMake's
# FindHDF5 would need the C language enabled for its probe).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
add_library(leggo_sim
  contact_score.cpp
  data_root.cpp
  support_margin.cpp
  estimation_score.cpp
  sea_actuator.cpp
  two_mass_sea.cpp
  plant_loader.cpp
  model_error.cpp
  terrain.cpp
  terrain_features.cpp
  model_builder.cpp
  mujoco_warnings.cpp
  simulator.cpp
  hdf5_log.cpp
  fault.cpp
  fault_report.cpp
  scenario.cpp
  run_log.cpp
  metrics.cpp
  scenario_runner.cpp
  run_recorder.cpp
  fall_detector.cpp
  video_recorder.cpp)
target_compile_definitions(leggo_sim PRIVATE LEGGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(leggo_sim PUBLIC ${PROJECT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
target_link_libraries(leggo_sim PUBLIC Threads::Threads OpenGL::EGL leggo_control leggo_config leggo_io leggo_model mujoco::mujoco yaml-cpp nlohmann_json::nlohmann_json PRIVATE PkgConfig::HDF5 leggo_warnings)
