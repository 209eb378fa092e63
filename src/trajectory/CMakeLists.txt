# Core: the Trajectory Engine's curves (stance flow, swing Béziers). Eigen only.
add_library(leggo_trajectory stance_motion.cpp swing_plan.cpp)
target_include_directories(leggo_trajectory PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_trajectory PUBLIC leggo_gait PRIVATE leggo_warnings)
