# Diagnostics for programs, not for the core: a counting global operator new.
add_library(leggo_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(leggo_alloc_counter PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(leggo_alloc_counter PRIVATE leggo_warnings)
