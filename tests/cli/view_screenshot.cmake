# `leggo view` under Xvfb: a real window renders Bruce; its screenshot is not blank.
file(REMOVE ${WORK}/view_test.png)
execute_process(COMMAND xvfb-run -a ${LEGGO} view ${SRC}/scenarios/flat_tripod.yaml --seconds 3
                        --screenshot ${WORK}/view_test.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 180)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo view failed (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_screenshot.py ${WORK}/view_test.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${out} ${err}")
endif()
message(STATUS "${out}")
