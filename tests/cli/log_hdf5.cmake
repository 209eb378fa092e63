# `leggo run --log both`: log.h5 beside log.csv, checked value by value with
# h5py (check_hdf5_log.py); `--log hdf5` writes no log.csv, and `leggo report`
# draws from its log.h5.
file(REMOVE_RECURSE ${WORK}/log_hdf5_both ${WORK}/log_hdf5_only)
execute_process(COMMAND ${LEGGO} run ${SRC}/tests/data/scenarios/tunnel_short.yaml --out ${WORK}/log_hdf5_both --log both
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo run --log both failed (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_hdf5_log.py ${WORK}/log_hdf5_both
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${out} ${err}")
endif()
message(STATUS "${out}")
execute_process(COMMAND ${LEGGO} run ${SRC}/tests/data/scenarios/tunnel_short.yaml --out ${WORK}/log_hdf5_only --log hdf5
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0 OR EXISTS ${WORK}/log_hdf5_only/log.csv OR NOT EXISTS ${WORK}/log_hdf5_only/log.h5)
  message(FATAL_ERROR "leggo run --log hdf5 (${rc}): wanted log.h5 and no log.csv: ${out} ${err}")
endif()
message(STATUS "ok: --log hdf5 wrote log.h5 and no log.csv")
# `leggo report` reads the figures' columns from log.h5 where a run has no log.csv.
file(REMOVE_RECURSE ${WORK}/log_hdf5_report)
execute_process(COMMAND ${LEGGO} report ${WORK}/log_hdf5_only --out ${WORK}/log_hdf5_report
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/log_hdf5_report/report.html)
  message(FATAL_ERROR "leggo report of an HDF5-only run (${rc}): ${out} ${err}")
endif()
file(GLOB figures ${WORK}/log_hdf5_report/*.png)
list(LENGTH figures n)
if(n LESS 2)
  message(FATAL_ERROR "the report of an HDF5-only run has ${n} figures: ${out} ${err}")
endif()
message(STATUS "ok: leggo report drew ${n} figures from log.h5")
