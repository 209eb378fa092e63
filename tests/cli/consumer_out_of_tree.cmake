# issue 35: a team's own program links leggo from an installed prefix.
# `cmake --install` of the build into a scratch prefix, then
# examples/consumer configured out of tree with find_package(leggo) against
# that prefix alone, built, and run: it walks the controller on a plant of
# its own and checks the odometry against the command (consumer.cpp).
# SANITIZE: the build is the sanitizers' (its static libraries need them
# at link time, so the consumer is built with them too).
set(prefix ${WORK}/consumer_prefix)
set(consumer ${WORK}/consumer_build)
file(REMOVE_RECURSE ${prefix} ${consumer})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install exited ${rc}: ${out} ${err}")
endif()
foreach(f lib/cmake/leggo/leggoConfig.cmake lib/cmake/leggo/leggoConfigVersion.cmake lib/libleggo_control.a
          lib/libleggo_runtime.a lib/libleggo_hardware.a include/leggo/control/controller.hpp
          include/leggo/plant/plant_state.hpp bin/leggo-example-driver)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()
set(flags)
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
# Only the prefix to search: not this build, not the source tree.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC}/examples/consumer -B ${consumer} -G Ninja
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${flags}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring examples/consumer against ${prefix} exited ${rc}: ${out} ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${consumer}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building examples/consumer exited ${rc}: ${out} ${err}")
endif()
execute_process(COMMAND ${consumer}/leggo-consumer WORKING_DIRECTORY ${consumer}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc EQUAL 0 OR NOT out MATCHES "odometry [0-9.]+ m forward")
  message(FATAL_ERROR "leggo-consumer exited ${rc}: ${out} ${err}")
endif()
file(REMOVE_RECURSE ${prefix} ${consumer})
message(STATUS "ok: ${out}")
