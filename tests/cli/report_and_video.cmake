# A short run with video, then `leggo report` on it: every figure as PNG and
# SVG, a well-formed report.html that links them, and the video; the log's
# header against the README's documented columns.
file(REMOVE_RECURSE ${WORK}/report_run ${WORK}/report_out)
file(READ ${SRC}/scenarios/flat_tripod.yaml text)
string(REPLACE "duration: 60.0" "duration: 5.0" text "${text}")
string(REPLACE "../config" "${SRC}/config" text "${text}")
file(WRITE ${WORK}/report_short.yaml "${text}")
execute_process(COMMAND ${LEGGO} run ${WORK}/report_short.yaml --out ${WORK}/report_run --video
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo run --video failed (${rc}): ${out} ${err}")
endif()
# The log's header is the schema the README documents (not the code's own header function).
execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_log_schema.py ${SRC}/README.md
                ${WORK}/report_run/log.csv RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "log.csv schema: ${out} ${err}")
endif()
file(SIZE ${WORK}/report_run/video.mp4 size)
if(size LESS 10000)
  message(FATAL_ERROR "video.mp4 is only ${size} bytes")
endif()
execute_process(COMMAND ${LEGGO} report ${WORK}/report_run --out ${WORK}/report_out
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo report failed (${rc}): ${out} ${err}")
endif()
foreach(figure tip_tracking_main torques_main body_height_main velocity_main)
  foreach(ext png svg)
    if(NOT EXISTS ${WORK}/report_out/${figure}.${ext})
      message(FATAL_ERROR "missing figure ${figure}.${ext}")
    endif()
  endforeach()
endforeach()
# Well-formed: Python's HTML parser sees every tag closed, the figures and the video linked.
execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_html.py ${WORK}/report_out/report.html
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "report.html: ${out} ${err}")
endif()
message(STATUS "ok: ${out}")
