# `cmake --install build --prefix P` for a team that links leggo into its
# own program: the core libraries and the runtime's, their headers, and
# P/lib/cmake/leggo/leggoConfig.cmake, so that
#     find_package(leggo 0.1 REQUIRED)
#     target_link_libraries(my_robot PRIVATE leggo::control leggo::config)
# works against the prefix (examples/consumer builds that way; the test
# cli.consumer_out_of_tree checks it). The simulator and the experiment
# layer are not installed as libraries: they are leggo's own (MuJoCo).
include(CMakePackageConfigHelpers)

set(leggo_installed_layers model gait trajectory locomotion control config io ros hardware runtime)
set(leggo_installed_targets)
foreach(layer IN LISTS leggo_installed_layers)
  set_target_properties(leggo_${layer} PROPERTIES EXPORT_NAME ${layer} VERSION ${PROJECT_VERSION})
  if(NOT TARGET leggo::${layer})
    add_library(leggo::${layer} ALIAS leggo_${layer})
  endif()
  list(APPEND leggo_installed_targets leggo_${layer})
endforeach()
# Our warnings are private to our build; a static library still names its
# private link items (as link-only), so the target travels, options unused.
set_target_properties(leggo_warnings PROPERTIES EXPORT_NAME build_warnings)

install(TARGETS ${leggo_installed_targets} leggo_warnings EXPORT leggoTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The headers of the installed layers, and the plant interface they share.
foreach(dir IN LISTS leggo_installed_layers ITEMS plant)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/leggo/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/leggo)
endforeach()

set(leggo_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/leggo)
install(EXPORT leggoTargets NAMESPACE leggo:: DESTINATION ${leggo_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/leggoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/leggoConfig.cmake INSTALL_DESTINATION ${leggo_cmake_dir}
  PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a minor version may change the interface, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/leggoConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/leggoConfig.cmake ${PROJECT_BINARY_DIR}/leggoConfigVersion.cmake
  DESTINATION ${leggo_cmake_dir})
