cmake_minimum_required(VERSION 3.22)
project(leggo VERSION 0.1.0 LANGUAGES CXX)

# Anything timed is measured in Release; a plain `cmake -B build` gets it too.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LEGGO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LEGGO_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(LEGGO_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LEGGO_FUZZ "Build the libFuzzer targets (clang only; implies the sanitizers on our code)" OFF)

include(GNUInstallDirs)
include(cmake/LeggoWarnings.cmake)
include(cmake/LeggoSanitizers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

# Layers (docs/ARCHITECTURE.md), one target each; arrows only point down.
add_subdirectory(src/model)        # core: robot model and leg kinematics (Eigen only)
add_subdirectory(src/gait)         # core: gait generator
add_subdirectory(src/trajectory)   # core: stance flow and swing Bézier curves
add_subdirectory(src/locomotion)   # core: the Locomotion Engine
add_subdirectory(src/control)      # core: the Tip Controller and the whole controller
add_subdirectory(src/diagnostics)  # allocation counting for tests and benchmarks
add_subdirectory(src/io)           # output files and run folders that never lose data
add_subdirectory(src/ros)          # ROS 2 message types and their CDR encoding (std only)
add_subdirectory(src/config)   # validated YAML parameters -> core model types
add_subdirectory(src/sim)          # sim: the simulated plant (MuJoCo, SEAs, terrains)
add_subdirectory(src/experiment)   # experiment: scenarios, runs, logs, metrics, video
add_subdirectory(src/hardware)     # hardware: the shared-memory boundary to a drive driver
add_subdirectory(src/runtime)      # runtime: the serve loop, state machine, DDS
add_subdirectory(apps/leggo)   # the `leggo` command line
add_subdirectory(examples/driver)  # a drive driver template for a robot team (docs/guide/hardware-driver.md)
add_subdirectory(examples/serve_robot)  # the serve loop in a program of its own, without the simulator
include(cmake/LeggoInstall.cmake)  # the libraries, headers and leggoConfig.cmake (examples/consumer links them)

if(LEGGO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LEGGO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LEGGO_FUZZ)
  add_subdirectory(fuzz)
endif()
