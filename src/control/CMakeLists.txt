# Core: the Tip Controller and the whole controller. Eigen and orocos-KDL
# (inverse dynamics); no files, no logging.
find_package(orocos_kdl REQUIRED)
find_package(Threads REQUIRED)  # the MPC's worker thread (mpc_worker.cpp)
add_library(leggo_control
  stance_force_solver.cpp
  dense_qp.cpp
  centroidal_mpc.cpp
  mpc_worker.cpp
  leg_dynamics.cpp
  kdl_leg_dynamics.cpp
  contact_detector.cpp
  elevation_map.cpp
  perceived_ground.cpp
  state_estimator.cpp
  invariant_ekf.cpp
  body_feedback.cpp
  track_hold.cpp
  path_follower.cpp
  map_localizer.cpp
  leg_health.cpp
  tip_controller.cpp
  controller.cpp)
target_include_directories(leggo_control PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(leggo_control SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(leggo_control PUBLIC leggo_locomotion leggo_model ${orocos_kdl_LIBRARIES} Threads::Threads
  PRIVATE leggo_warnings)
