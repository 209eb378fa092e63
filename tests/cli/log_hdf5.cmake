# `leggo run --log both`: log.h5 beside log.csv, checked value by value with
# h5py (check_hdf5_log.py); `--log hdf5` writes no log.csv.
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
