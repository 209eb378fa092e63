# Two processes on loopback only: `leggo serve` runs simulated Bruce behind
# the DDS interface, `leggo teleop` publishes a forward twist on cmd_vel; the
# odometry coming back shows the robot walked forward. The scenario breaks
# the rear-left tibia's linkage at 7 s: rt/diagnostics must say so (the leg
# failed and parked, the robot degraded) and the robot must walk on. (teleop should outlive
# serve, which writes its summary into the pipe between them; with a slow
# start under the sanitizers it may not, and serve then ignores the closed pipe.)
# teleop listens for 60 s: serve's start-up (model, controller tables, standing
# up) took 17 s under ASan on a loaded 2-core machine, and 32 s on one running
# two simulations beside the tests (teleop, then listening 40 s, missed the
# broken leg's diagnostics at 7 s of walking).
# Domain 81: every DDS test has its own (test_dds_bridge: 77–79), so tests run
# in parallel never hear each other.
execute_process(
  COMMAND ${LEGGO} serve --sim ${SRC}/tests/data/scenarios/serve_broken_tibia.yaml --duration 12 --domain 81
  COMMAND ${LEGGO} teleop --vx 0.3 --duration 60 --domain 81
  RESULTS_VARIABLE rcs OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 180)
if(NOT rcs STREQUAL "0;0")
  message(FATAL_ERROR "serve/teleop exited ${rcs}: ${out} ${err}")
endif()
if(NOT out MATCHES "last odometry x ([0-9.]+) m")
  message(FATAL_ERROR "teleop received no odometry: ${out} ${err}")
endif()
set(x ${CMAKE_MATCH_1})
if(x LESS 1.0)
  message(FATAL_ERROR "the robot moved only ${x} m forward")
endif()
# What rviz needs: the URDF (latched, so a late subscriber still gets it) and the frames.
if(NOT out MATCHES "robot_description [0-9]+ bytes of URDF")
  message(FATAL_ERROR "teleop received no robot_description: ${out} ${err}")
endif()
if(NOT out MATCHES "tf odom -> base_link at x [0-9.-]+ m y [0-9.-]+ m; tf_static 7 frames")
  message(FATAL_ERROR "teleop received no tf / tf_static: ${out} ${err}")
endif()
# Per-leg health on rt/diagnostics (diagnostic_msgs/DiagnosticArray).
if(NOT out MATCHES "diagnostics 6 of 8 ok; leggo: robot: degraded[^;]*; leggo: leg RL: failed at [0-9.]+ s: tibia, [a-z_]+; parked")
  message(FATAL_ERROR "teleop did not hear the broken leg on rt/diagnostics: ${out} ${err}")
endif()
message(STATUS "ok: walked ${x} m on cmd_vel; RL reported failed and parked")
