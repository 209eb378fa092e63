# Core: the Locomotion Engine (gait generator + trajectory engine + command limits).
add_library(leggo_locomotion direction_table.cpp locomotion_model.cpp locomotion_engine.cpp walk_plane.cpp
  swing_adaptation.cpp stumble.cpp)
target_include_directories(leggo_locomotion PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_locomotion PUBLIC leggo_trajectory leggo_gait leggo_model
  PRIVATE leggo_warnings)
