# Validated YAML parameter files -> core model types. Depends on the core.
add_library(leggo_config consistency.cpp
  config_error.cpp
  overrides.cpp
  yaml_section.cpp
  nearest_name.cpp
  robot_loader.cpp
  gait_loader.cpp
  controller_loader.cpp
  robot_urdf.cpp
  robot_setup.cpp)
add_library(leggo::config ALIAS leggo_config)
target_include_directories(leggo_config PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_config PUBLIC leggo_model leggo_gait leggo_locomotion leggo_control yaml-cpp PRIVATE leggo_warnings)
