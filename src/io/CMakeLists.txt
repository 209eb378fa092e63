# Files that users keep: output files written atomically and checked, run
# folders that never replace what leggo did not create. Used by the sim layer
# and the apps; no MuJoCo, no core dependency.
find_package(nlohmann_json 3 REQUIRED)
add_library(leggo_io owner_lock.cpp output_file.cpp run_folder.cpp data_root.cpp mcap_writer.cpp)
target_compile_definitions(leggo_io PRIVATE LEGGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(leggo_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_io PRIVATE nlohmann_json::nlohmann_json leggo_warnings)
