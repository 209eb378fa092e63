# Numbers the prose of README.md, docs/guide and docs/design may carry that
# no results page holds, because something fails when they stop being
# true: `by` names the test (or the compile-time check) that holds the
# number, and check_typed_numbers.py verifies that the file exists and has
# the number in it. Measured figures do not belong here: they go on a
# results page (docs/results).
- {number: "128", by: tests/cli/data_safety.sh, what: "a stopped run exits 128 + the signal's number"}
- {number: "129", by: tests/cli/data_safety.sh, what: "exit status after SIGHUP"}
- {number: "130", by: tests/cli/data_safety.sh, what: "exit status after SIGINT"}
- {number: "131", by: tests/cli/data_safety.sh, what: "exit status after SIGQUIT"}
- {number: "138", by: tests/cli/data_safety.sh, what: "exit status after SIGUSR1"}
- {number: "140", by: tests/cli/data_safety.sh, what: "exit status after SIGUSR2"}
- {number: "143", by: tests/cli/data_safety.sh, what: "exit status after SIGTERM"}
- {number: "552", by: include/leggo/hardware/wire_format.hpp, what: "the state message's size in bytes (static_assert)"}
- {number: "176", by: include/leggo/hardware/wire_format.hpp, what: "the command message's size in bytes (static_assert)"}
- {number: "450", by: tests/cli/view_screenshot.sh, what: "the video's height in pixels (ffprobe)"}
- {number: "0.6174", by: tests/sim/test_imu_model.cpp, what: "a Gauss-Markov wander's Allan peak over its spread (the Allan test fails without it)"}
- {number: "1.89", by: tests/sim/test_imu_model.cpp, what: "where that peak lies, in correlation times"}
- {number: "886", by: tests/sim/test_sea_actuator.cpp, what: "the actuator's peak force times its top speed, W (Table III reads swapped against it)"}
- {number: "24", by: include/leggo/locomotion/locomotion_model.hpp, what: "the joint-speed table's frequencies (kJointTableSize)"}
- {number: "180", by: tests/cli/bad_input.sh, what: "a path waypoint's heading range, deg (a heading of 270 is refused naming it)"}
- {number: "4096", by: include/leggo/control/path_follower.hpp, what: "the most points a path holds (PathFollowerData::kCapacity)"}
