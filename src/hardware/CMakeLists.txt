# Hardware layer: the process boundary to a drive driver over iceoryx shared
# memory (include/leggo/hardware). The wire format and the conversions to the
# plant interface need nothing but the core; only shm_link.cpp sees iceoryx.
find_package(iceoryx_posh CONFIG REQUIRED)
find_package(iceoryx_hoofs CONFIG REQUIRED)
add_library(leggo_hardware shm_link.cpp plant_wire.cpp)
target_include_directories(leggo_hardware PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_hardware PUBLIC leggo_model PRIVATE leggo_io iceoryx_posh::iceoryx_posh leggo_warnings)
# iceoryx 2.0's own templates (cxx::expected, unique_ptr), instantiated in
# this file, trip GCC 12's -Wnull-dereference flow analysis: their code, not
# ours, and the only file that includes them.
set_source_files_properties(shm_link.cpp PROPERTIES COMPILE_OPTIONS "-Wno-null-dereference")
