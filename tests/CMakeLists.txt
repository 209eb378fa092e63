find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(mujoco REQUIRED)
include(GoogleTest)

# Shared test helpers (headers): the shipped configuration, paths to test data.
add_library(leggo_test_support INTERFACE)
target_include_directories(leggo_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(leggo_test_support INTERFACE leggo_alloc_counter)

# In the sanitizer build, the two third-party findings that a suppressions
# file cannot name (tests/sanitizers/README.md), switched off only for the
# tests that reach that code: Fast-DDS 2.9's new-delete-type-mismatch, and
# leaks in Mesa's GL driver, which is unloaded before LeakSanitizer reports.
set(leggo_fastdds_env "ASAN_OPTIONS=string_append::new_delete_type_mismatch=0")
set(leggo_mesa_env "ASAN_OPTIONS=string_append::detect_leaks=0")

function(leggo_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE leggo_config leggo_control leggo_locomotion leggo_trajectory leggo_gait
    leggo_model leggo_test_support
    GTest::gtest GTest::gtest_main leggo_warnings)
  target_compile_definitions(${name} PRIVATE
    LEGGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LEGGO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(LEGGO_SANITIZE AND name MATCHES "^test_(dds_bridge|serve_loop)$")  # the tests that bring up DDS
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT_MODIFICATION "${leggo_fastdds_env}")
  elseif(LEGGO_SANITIZE AND name MATCHES "^test_(locomotion_engine|locomotion_model|climbing)$")
    # Their cases share one Locomotion Model (a static), whose tables take
    # about 10 s to build under the sanitizers: one process for all of them
    # builds it once instead of once per case (CI's 45 minutes).
    add_test(NAME ${name} COMMAND ${name})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

leggo_test(test_leg_kinematics model/test_leg_kinematics.cpp)
leggo_test(test_kinematics_kdl model/test_kinematics_kdl.cpp)
target_include_directories(test_kinematics_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_kinematics_kdl PRIVATE ${orocos_kdl_LIBRARIES})
leggo_test(test_capability model/test_capability.cpp)
leggo_test(test_robot_loader config/test_robot_loader.cpp)
leggo_test(test_gait_loader config/test_gait_loader.cpp)
leggo_test(test_controller_loader config/test_controller_loader.cpp)
leggo_test(test_physical_checks config/test_physical_checks.cpp)
leggo_test(test_hostile_numbers config/test_hostile_numbers.cpp)
leggo_test(test_curves trajectory/test_curves.cpp)
leggo_test(test_gait_generator gait/test_gait_generator.cpp)
leggo_test(test_five_leg_gaits gait/test_five_leg_gaits.cpp)
leggo_test(test_locomotion_engine locomotion/test_locomotion_engine.cpp)
leggo_test(test_locomotion_model locomotion/test_locomotion_model.cpp)
leggo_test(test_smooth_ramp locomotion/test_smooth_ramp.cpp)
leggo_test(test_walk_plane locomotion/test_walk_plane.cpp)
leggo_test(test_climbing locomotion/test_climbing.cpp)
leggo_test(test_stance_force_solver control/test_stance_force_solver.cpp)
leggo_test(test_dense_qp control/test_dense_qp.cpp)
leggo_test(test_centroidal_mpc control/test_centroidal_mpc.cpp)
leggo_test(test_mpc_worker control/test_mpc_worker.cpp)
leggo_test(test_contact_detector control/test_contact_detector.cpp)
leggo_test(test_leg_health control/test_leg_health.cpp)
leggo_test(test_state_estimator control/test_state_estimator.cpp control/test_foot_consensus.cpp)
leggo_test(test_invariant_ekf control/test_invariant_ekf.cpp)
leggo_test(test_body_feedback control/test_body_feedback.cpp)
leggo_test(test_elevation_map control/test_elevation_map.cpp)
leggo_test(test_track_hold control/test_track_hold.cpp)
leggo_test(test_path_follower control/test_path_follower.cpp)
leggo_test(test_map_localizer control/test_map_localizer.cpp)
leggo_test(test_tip_controller control/test_tip_controller.cpp)
leggo_test(test_leg_dynamics control/test_leg_dynamics.cpp)
target_link_libraries(test_leg_dynamics PRIVATE mujoco::mujoco)
leggo_test(test_sim_model sim/test_sim_model.cpp)
leggo_test(test_sea_actuator sim/test_sea_actuator.cpp)
leggo_test(test_height_scan_map sim/test_height_scan_map.cpp)
leggo_test(test_two_mass_sea sim/test_two_mass_sea.cpp)
leggo_test(test_plant_profile sim/test_plant_profile.cpp)
leggo_test(test_imu_model sim/test_imu_model.cpp)
leggo_test(test_slam_pose sim/test_slam_pose.cpp)
leggo_test(test_gain_bound sim/test_gain_bound.cpp)
leggo_test(test_terrain_features sim/test_terrain_features.cpp sim/test_tunnel_walls.cpp)
leggo_test(test_scenario_run experiment/test_scenario_run.cpp)
leggo_test(test_scenario_overrides experiment/test_scenario_overrides.cpp)
leggo_test(test_metrics experiment/test_metrics.cpp)
leggo_test(test_joint_speed_score experiment/test_joint_speed_score.cpp)
leggo_test(test_did_you_mean experiment/test_did_you_mean.cpp)
leggo_test(test_progress_estimate experiment/test_progress_estimate.cpp)
leggo_test(test_path_progress experiment/test_path_progress.cpp)
leggo_test(test_sim_inverse_dynamics sim/test_sim_inverse_dynamics.cpp)
leggo_test(test_contact_score experiment/test_contact_score.cpp)
leggo_test(test_estimation_score experiment/test_estimation_score.cpp)
leggo_test(test_fault_injection sim/test_fault_injection.cpp)
leggo_test(test_support_margin experiment/test_support_margin.cpp)
leggo_test(test_runtime runtime/test_runtime.cpp)
foreach(t test_hostile_numbers test_imu_model test_slam_pose test_sim_model test_sea_actuator test_height_scan_map test_two_mass_sea test_plant_profile test_gain_bound test_terrain_features test_scenario_run test_scenario_overrides test_metrics test_joint_speed_score test_did_you_mean test_path_progress test_sim_inverse_dynamics test_contact_score test_estimation_score test_fault_injection test_support_margin test_runtime)
  target_link_libraries(${t} PRIVATE leggo_experiment)
endforeach()
target_link_libraries(test_runtime PRIVATE leggo_runtime)
leggo_test(test_serve_loop runtime/test_serve_loop.cpp)
target_link_libraries(test_serve_loop PRIVATE leggo_runtime)
leggo_test(test_run_folder io/test_run_folder.cpp)
target_link_libraries(test_run_folder PRIVATE leggo_io)
leggo_test(test_ros_messages runtime/test_ros_messages.cpp)
target_link_libraries(test_ros_messages PRIVATE leggo_ros)
leggo_test(test_dds_bridge runtime/test_dds_bridge.cpp)
target_link_libraries(test_dds_bridge PRIVATE leggo_runtime)
leggo_test(test_plant_wire hardware/test_plant_wire.cpp)
target_link_libraries(test_plant_wire PRIVATE leggo_hardware)
# Over a real iceoryx RouDi, which the test program starts (one per machine:
# the lock keeps the tests that need one from running side by side).
find_package(iceoryx_posh CONFIG REQUIRED)
leggo_test(test_sender_watch hardware/test_sender_watch.cpp)
add_executable(test_shm_link hardware/test_shm_link.cpp)
target_link_libraries(test_shm_link PRIVATE leggo_hardware leggo_test_support iceoryx_posh::iceoryx_posh
  GTest::gtest GTest::gtest_main leggo_warnings)
set_source_files_properties(hardware/test_shm_link.cpp PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference")
gtest_discover_tests(test_shm_link DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK iceoryx_roudi)
add_executable(test_link_close hardware/test_link_close.cpp)
target_link_libraries(test_link_close PRIVATE leggo_hardware GTest::gtest GTest::gtest_main leggo_warnings)
gtest_discover_tests(test_link_close DISCOVERY_TIMEOUT 60)

# The command line: exit codes and output of `leggo model`.
# `leggo model --json`: its derived numbers recomputed from its inputs and
# the robot file (tests/cli/check_model_json.py).
# Test time limits are set for a slow, loaded 2-core CI machine (it ran the
# CLI tests about five times slower than a quiet one) and stretched again for
# the sanitizer build, where our code runs two to three times slower.
if(LEGGO_SANITIZE)
  set(leggo_time_scale 3)
else()
  set(leggo_time_scale 1)
endif()
function(leggo_test_timeout test seconds)
  math(EXPR scaled "${seconds} * ${leggo_time_scale}")
  set_tests_properties(${test} PROPERTIES TIMEOUT ${scaled})
endfunction()
add_test(NAME cli.model_json COMMAND sh -c
  "\"$1\" model --json --robot \"$2\" | /usr/bin/python3 \"$3\" \"$2\"" sh
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR}/config/robots/bruce.yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_model_json.py)
add_test(NAME cli.model_exports COMMAND ${CMAKE_COMMAND}
  -DLEGGO=$<TARGET_FILE:leggo> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/model_exports.cmake)
add_test(NAME cli.model_bad_robot COMMAND ${CMAKE_COMMAND}
  -DLEGGO=$<TARGET_FILE:leggo> -DROBOT=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_robots/negative_femur.yaml
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
add_test(NAME cli.gait_csv_and_plot COMMAND ${CMAKE_COMMAND}
  -DLEGGO=$<TARGET_FILE:leggo> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/gait_csv.cmake)
# `leggo bench tick --json` reports the documented keys and no allocation in a
# tick (a functional check: the timings are quoted, never asserted).
add_test(NAME cli.bench_tick_json COMMAND leggo bench tick --json --ticks 2000 --no-realtime
  --robot ${PROJECT_SOURCE_DIR}/config/robots/bruce.yaml --gaits ${PROJECT_SOURCE_DIR}/config/gaits.yaml
  --controller ${PROJECT_SOURCE_DIR}/config/controller.yaml)
set_tests_properties(cli.bench_tick_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"allocations_per_tick\": 0\\.0,[^}]*\"median_us\"[^}]*\"p999_us\"[^}]*\"p99_us\"")
# The same following a full path with pose corrections fused (issue 32).
add_test(NAME cli.bench_tick_path_json COMMAND leggo bench tick --json --ticks 2000 --no-realtime --path
  --robot ${PROJECT_SOURCE_DIR}/config/robots/bruce.yaml --gaits ${PROJECT_SOURCE_DIR}/config/gaits.yaml
  --controller ${PROJECT_SOURCE_DIR}/config/controller.yaml)
set_tests_properties(cli.bench_tick_path_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"allocations_per_tick\": 0\\.0,[^}]*\"correction_ticks\": [1-9]")
add_test(NAME cli.run_exit_codes COMMAND ${CMAKE_COMMAND}
  -DLEGGO=$<TARGET_FILE:leggo> -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_exit.cmake)
add_test(NAME cli.report_and_video COMMAND ${CMAKE_COMMAND}
  -DLEGGO=$<TARGET_FILE:leggo> -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_and_video.cmake)
add_test(NAME cli.serve_and_teleop_over_dds COMMAND ${CMAKE_COMMAND}
  -DLEGGO=$<TARGET_FILE:leggo> -DSRC=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_teleop.cmake)
leggo_test_timeout(cli.serve_and_teleop_over_dds 300)
# An independent navigation client (Fast-DDS and its own CDR, no leggo code)
# drives `leggo serve` by plan and SLAM poses. Not in the sanitizer build:
# the serve loop's plan and pose handling and the bridge's decoding run
# sanitized in test_serve_loop, and CI's 45 minutes are nearly spent.
if(NOT LEGGO_SANITIZE)
  find_package(fastrtps REQUIRED)
  add_executable(nav_client cli/nav_client.cpp)
  target_link_libraries(nav_client PRIVATE fastrtps leggo_warnings)
  add_test(NAME cli.serve_follows_a_plan_over_dds COMMAND ${CMAKE_COMMAND}
    -DLEGGO=$<TARGET_FILE:leggo> -DCLIENT=$<TARGET_FILE:nav_client> -DSRC=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_nav.cmake)
  leggo_test_timeout(cli.serve_follows_a_plan_over_dds 300)
endif()
# Every `leggo` command the README and the guides show: its subcommand, options and input
# files exist, and its synopses run as written in a short form (a run, its
# report, a campaign and its summary, gait, model, serve, teleop, view,
# sim-driver).
file(GLOB leggo_guides ${PROJECT_SOURCE_DIR}/docs/guide/*.md)
add_test(NAME cli.readme_commands COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_readme_commands.py
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/README.md ${leggo_guides})
leggo_test_timeout(cli.readme_commands 300)
# xvfb: two `xvfb-run -a` starting together can pick the same display.
set_tests_properties(cli.readme_commands PROPERTIES RESOURCE_LOCK "iceoryx_roudi;xvfb")
# `cmake --install` into a scratch prefix; the installed binary, run outside
# any checkout, finds its data in PREFIX/share/leggo and runs a scenario.
add_test(NAME cli.install_and_run_from_the_prefix COMMAND ${CMAKE_COMMAND}
  -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/install_prefix.cmake)
leggo_test_timeout(cli.install_and_run_from_the_prefix 300)
# A program of a team's own (examples/consumer) built out of tree against
# the installed prefix with find_package(leggo), and run.
add_test(NAME cli.consumer_out_of_tree COMMAND ${CMAKE_COMMAND}
  -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR} -DSANITIZE=${LEGGO_SANITIZE}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/consumer_out_of_tree.cmake)
leggo_test_timeout(cli.consumer_out_of_tree 900)
# The README's tour as written, from a scratch folder, with only an
# installed prefix on PATH.
add_test(NAME cli.readme_tour_from_the_prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_tour_from_prefix.sh
  ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.readme_tour_from_the_prefix PROPERTIES PASS_REGULAR_EXPRESSION "readme tour: all checks passed"
  RESOURCE_LOCK xvfb)
leggo_test_timeout(cli.readme_tour_from_the_prefix 900)
# leggo plot: the standard figures of a flat and a fault run, columns, bad input.
add_test(NAME cli.plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot.sh $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.plot PROPERTIES PASS_REGULAR_EXPRESSION "plot: all checks passed")
leggo_test_timeout(cli.plot 900)
# leggo run --log mcap, read back by Foxglove's npm libraries and compared with log.csv.
add_test(NAME cli.log_mcap COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/log_mcap.sh $<TARGET_FILE:leggo>
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.log_mcap PROPERTIES PASS_REGULAR_EXPRESSION "log mcap: all checks passed")
leggo_test_timeout(cli.log_mcap 900)
add_test(NAME cli.log_hdf5 COMMAND ${CMAKE_COMMAND}
  -DLEGGO=$<TARGET_FILE:leggo> -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/log_hdf5.cmake)
leggo_test_timeout(cli.log_hdf5 300)
add_test(NAME cli.view_screenshot_under_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/view_screenshot.sh
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.view_screenshot_under_xvfb PROPERTIES PASS_REGULAR_EXPRESSION "viewer: all checks passed")
leggo_test_timeout(cli.view_screenshot_under_xvfb 600)
set_tests_properties(cli.view_screenshot_under_xvfb PROPERTIES RESOURCE_LOCK xvfb)
# Issue 16's data-loss reproducers: nothing that leggo did not create is
# ever replaced; signals, a full disk and an interrupted publish lose nothing.
add_test(NAME cli.data_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/data_safety.sh
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
leggo_test_timeout(cli.data_safety 400)
set_tests_properties(cli.data_safety PROPERTIES PASS_REGULAR_EXPRESSION "data safety: all checks passed")
# The generated reference: docs/reference/ equals `leggo describe` now, and
# describe lists every key the loaders' sources read.
add_test(NAME reference.up_to_date COMMAND ${CMAKE_COMMAND} -DLEGGO=$<TARGET_FILE:leggo>
  -DDIR=${PROJECT_SOURCE_DIR}/docs/reference -DMODE=check -P ${PROJECT_SOURCE_DIR}/cmake/LeggoReference.cmake)
add_test(NAME reference.covers_every_key COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_describe.py
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR})
add_test(NAME reference.covers_every_metric COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_describe_metrics.py
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR})
# The layers' dependency rule (docs/ARCHITECTURE.md) on the include lines.
# Every results page (docs/results) names, above each table, the command that
# measured it (one that exists), the commit, seeds, machine and date.
# The batch's progress display: ETA half way through a 60-run campaign on a
# terminal, plain lines off one, none with --quiet.
add_test(NAME cli.progress_eta COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_progress_eta.py
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.progress_eta PROPERTIES PASS_REGULAR_EXPRESSION "progress: all checks passed")
leggo_test_timeout(cli.progress_eta 600)
# A path run with a SLAM fused in, its path metrics recomputed from the log (issue 32).
add_test(NAME cli.path_run COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_path_run.py
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.path_run PROPERTIES PASS_REGULAR_EXPRESSION "path run: all checks passed")
leggo_test_timeout(cli.path_run 300)
# tools/fault_phases.py: bad arguments, and a two-phase sweep of one case.
add_test(NAME cli.fault_phases COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fault_phases.sh $<TARGET_FILE:leggo>
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# The report's verdict rules on synthetic samples whose answer is known.
add_test(NAME report.verdict_rules COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_verdicts.py
  ${PROJECT_SOURCE_DIR})
add_test(NAME results.pages_name_commands COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_results.py
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR})
set_tests_properties(results.pages_name_commands PROPERTIES PASS_REGULAR_EXPRESSION "0 problems")
# No number in README, guides and design notes that no results page,
# reference, configuration or named test backs.
add_test(NAME docs.typed_numbers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_typed_numbers.py
  ${PROJECT_SOURCE_DIR})
# No function in src/, include/, apps/ or examples/ over 80 lines.
add_test(NAME architecture.function_length COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_function_length.py
  ${PROJECT_SOURCE_DIR})
# The serve loop without the simulator: the program built on the runtime
# alone (examples/serve_robot) holds no simulator symbol (nm, ldd).
add_test(NAME architecture.serve_without_simulator COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_serve_symbols.sh
  $<TARGET_FILE:leggo-serve-robot>)
set_tests_properties(architecture.serve_without_simulator PROPERTIES PASS_REGULAR_EXPRESSION "all checks passed")
add_test(NAME architecture.layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_layers.py
  ${PROJECT_SOURCE_DIR})
# One run per folder: a second `leggo run` into a folder being written is
# refused naming the first (ten tries); a killed run's lock is taken over.
add_test(NAME cli.run_folder_lock COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_folder_lock.sh
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
leggo_test_timeout(cli.run_folder_lock 600)
set_tests_properties(cli.run_folder_lock PROPERTIES PASS_REGULAR_EXPRESSION "run folder lock: all checks passed")
# The hardware boundary: RouDi, `leggo sim-driver` and `leggo serve --plant
# shm` as separate processes, teleop over DDS; each side killed in turn.
add_test(NAME cli.hardware_boundary COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hardware_boundary.sh
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
leggo_test_timeout(cli.hardware_boundary 400)
set_tests_properties(cli.hardware_boundary PROPERTIES PASS_REGULAR_EXPRESSION "hardware boundary: all checks passed"
  RESOURCE_LOCK iceoryx_roudi PROCESSORS 2)
# Issue 16's bad-input reproducers: exit 2 (or 1) with a message, no crash,
# traceback, hang or silently wrong value.
add_test(NAME cli.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
leggo_test_timeout(cli.bad_input 400)
set_tests_properties(cli.bad_input PROPERTIES PASS_REGULAR_EXPRESSION "bad input: all checks passed")
# leggo campaign: locally and on a single-node Slurm cluster the test starts
# and stops (identical metrics run by run), and its bad input.
add_test(NAME cli.campaign_local_and_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign.sh
  $<TARGET_FILE:leggo> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
leggo_test_timeout(cli.campaign_local_and_slurm 600)
# It runs two simulations at a time (locally and on Slurm): CTest gives it
# both cores rather than timing other tests beside it.
set_tests_properties(cli.campaign_local_and_slurm PROPERTIES PASS_REGULAR_EXPRESSION "campaign: all checks passed" PROCESSORS 2)

if(LEGGO_SANITIZE)
  set_tests_properties(cli.serve_and_teleop_over_dds cli.hardware_boundary PROPERTIES
    ENVIRONMENT_MODIFICATION "${leggo_fastdds_env}")
  set_tests_properties(cli.report_and_video cli.view_screenshot_under_xvfb PROPERTIES
    ENVIRONMENT_MODIFICATION "${leggo_mesa_env}")
  # The README's commands reach both: serve (Fast-DDS) and view and a video (Mesa).
  set_tests_properties(cli.readme_commands PROPERTIES
    ENVIRONMENT_MODIFICATION "${leggo_mesa_env};${leggo_fastdds_env}")
endif()
