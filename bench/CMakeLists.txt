find_package(benchmark REQUIRED)
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE leggo_config leggo_model benchmark::benchmark
  leggo_warnings)
target_compile_definitions(bench_kinematics PRIVATE LEGGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
