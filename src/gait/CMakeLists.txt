# Core: the Gait Generator. Eigen only.
add_library(leggo_gait gait_generator.cpp gait_support.cpp five_leg_gaits.cpp)
target_include_directories(leggo_gait PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_gait PUBLIC leggo_model PRIVATE leggo_warnings)
