# Two processes on loopback only: `leggo serve` runs simulated Bruce behind
# the DDS interface with its localization on; nav_client (tests/cli/
# nav_client.cpp: Fast-DDS and its own CDR, nothing of leggo's) publishes a
# plan and a SLAM's poses, a NaN, a pose a minute ahead and one 10 m off
# among them. The odometry must show the robot walked the plan to its end,
# and serve's summary must count the plan followed, good poses fused and
# each bad one refused. nav_client listens for 45 s, outliving serve (40 s:
# its start-up on a loaded machine, standing up, and 4.2 m at 0.5 m/s),
# then passes on the summary serve wrote into the pipe between them. (Not
# run in the sanitizer build: tests/CMakeLists.txt.)
# Domain 82: every DDS test has its own (serve_teleop: 81).
execute_process(
  COMMAND ${LEGGO} serve --sim ${SRC}/tests/data/scenarios/serve_nav.yaml --duration 40 --domain 82
  COMMAND ${CLIENT} 82 45
  RESULTS_VARIABLE rcs OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 180)
if(NOT rcs STREQUAL "0;0")
  message(FATAL_ERROR "serve/nav_client exited ${rcs}: ${out} ${err}")
endif()
if(NOT out MATCHES "last odometry x ([0-9.-]+) m y ([0-9.-]+) m")
  message(FATAL_ERROR "nav_client received no odometry: ${out} ${err}")
endif()
set(x ${CMAKE_MATCH_1})
set(y ${CMAKE_MATCH_2})
# The plan ends at (3.6, 1.2) m; the follower stops within its goal tolerance.
if(x LESS 3.2 OR y LESS 0.8 OR y GREATER 1.6)
  message(FATAL_ERROR "the robot ended at (${x}, ${y}) m, not at the plan's end (3.6, 1.2): ${out} ${err}")
endif()
if(NOT out MATCHES "goal_pose and plan: [0-9]+ samples received, 0 malformed; ([1-9][0-9]*) followed")
  message(FATAL_ERROR "serve printed no plan followed: ${out} ${err}")
endif()
if(NOT out MATCHES "slam/pose: ([0-9]+) samples received, 0 malformed; ([0-9]+) fused, [0-9]+ ignored \\(localization off\\), refused: ([0-9]+) not finite, 0 covariance not positive definite, ([0-9]+) from the future, [0-9]+ too old, ([0-9]+) jumps")
  message(FATAL_ERROR "serve printed no slam/pose counts: ${out} ${err}")
endif()
set(fused ${CMAKE_MATCH_2})
set(nan ${CMAKE_MATCH_3})
set(future ${CMAKE_MATCH_4})
set(jumps ${CMAKE_MATCH_5})
if(fused LESS 10 OR nan LESS 1 OR future LESS 1 OR jumps LESS 1)
  message(FATAL_ERROR "fused ${fused}, refused ${nan} NaN, ${future} from the future, ${jumps} jumps: ${out} ${err}")
endif()
message(STATUS "ok: walked the plan to (${x}, ${y}) m; ${fused} poses fused; refused ${nan} NaN, ${future} from the future, ${jumps} jumps")
