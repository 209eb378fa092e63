# A program of a robot team's own that links leggo from an installed prefix,
# as any CMake package: build it out of leggo's tree with
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build consumer-build
#   consumer-build/leggo-consumer
# where PREFIX is what `cmake --install build --prefix PREFIX` wrote.
cmake_minimum_required(VERSION 3.22)
project(leggo_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(leggo 0.1 REQUIRED)

add_executable(leggo-consumer consumer.cpp)
target_link_libraries(leggo-consumer PRIVATE leggo::config leggo::control)
# The robot, controller and gait files the installed prefix carries.
target_compile_definitions(leggo-consumer PRIVATE LEGGO_DATA_DIR="${leggo_DATA_DIR}")
target_compile_options(leggo-consumer PRIVATE -Wall -Wextra -Werror)
