# The example drive driver (docs/guide/hardware-driver.md): a template that needs
# only leggo's hardware library. Built with leggo so that it keeps compiling.
add_executable(leggo-example-driver example_driver.cpp)
target_link_libraries(leggo-example-driver PRIVATE leggo_hardware leggo_warnings)
install(TARGETS leggo-example-driver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
