find_package(benchmark REQUIRED)
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE leggo_config leggo_control leggo_model benchmark::benchmark
  leggo_warnings)
target_compile_definitions(bench_kinematics PRIVATE LEGGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_locomotion bench_locomotion.cpp)
target_link_libraries(bench_locomotion PRIVATE leggo_config leggo_locomotion benchmark::benchmark
  leggo_warnings)
target_compile_definitions(bench_locomotion PRIVATE LEGGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_dense_qp bench_dense_qp.cpp)
target_link_libraries(bench_dense_qp PRIVATE leggo_control benchmark::benchmark leggo_warnings)

add_executable(bench_centroidal_mpc bench_centroidal_mpc.cpp)
target_link_libraries(bench_centroidal_mpc PRIVATE leggo_config leggo_control benchmark::benchmark leggo_warnings)
target_compile_definitions(bench_centroidal_mpc PRIVATE LEGGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_centroidal_mpc PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # the tests' MPC set-up
