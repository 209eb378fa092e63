# Diagnostics for programs, not for the core: a counting global operator new.
add_library(leggo_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(leggo_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(leggo_alloc_counter PRIVATE leggo_warnings)
