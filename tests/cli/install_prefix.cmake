# `cmake --install` of the build into a scratch prefix, then the installed
# binary run from a folder that is no leggo checkout: it must report the
# robot file under PREFIX/share/leggo (not the source tree), and run a short
# scenario whose config paths resolve only through that data folder. Limits
# for a CI machine several times slower than ours, under the sanitizers too.
set(prefix ${WORK}/install_prefix)
set(outside ${WORK}/install_elsewhere)
file(REMOVE_RECURSE ${prefix} ${outside})
file(MAKE_DIRECTORY ${outside})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install exited ${rc}: ${out} ${err}")
endif()
foreach(f bin/leggo share/leggo/config/robots/bruce.yaml share/leggo/config/controller.yaml
          share/leggo/scenarios/flat_tripod.yaml share/leggo/scenarios/paper/suite.yaml
          share/leggo/tools/report/report.py share/leggo/tools/fault_matrix.py)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()

execute_process(COMMAND ${prefix}/bin/leggo model WORKING_DIRECTORY ${outside}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT out MATCHES "bruce \\(${prefix}/share/leggo/config/robots/bruce.yaml\\)")
  message(FATAL_ERROR "installed leggo model did not use the installed robot file (exit ${rc}): ${out} ${err}")
endif()

# A scenario written from the data folder's root: found only through it.
file(READ ${prefix}/share/leggo/scenarios/flat_tripod.yaml text)
string(REPLACE "../config/" "config/" text "${text}")
string(REGEX REPLACE "distance: [^\n]*\n" "" text "${text}")
string(REGEX REPLACE "duration: [^\n]*\n" "duration: 1.5\n" text "${text}")
file(WRITE ${outside}/short.yaml "${text}")
execute_process(COMMAND ${prefix}/bin/leggo run short.yaml --out run WORKING_DIRECTORY ${outside}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 0 OR NOT EXISTS ${outside}/run/metrics.json)
  message(FATAL_ERROR "installed leggo run failed (exit ${rc}): ${out} ${err}")
endif()
file(READ ${outside}/run/scenario.yaml dumped)
if(NOT dumped MATCHES "${prefix}/share/leggo/config/robots/bruce.yaml")
  message(FATAL_ERROR "the run did not load the installed robot file: ${dumped}")
endif()
file(REMOVE_RECURSE ${prefix} ${outside})
message(STATUS "ok: installed to ${prefix}; model and run found their data in share/leggo")
