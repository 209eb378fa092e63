# Short runs of the paper's controller and the closed loop on the realistic
# plant and the paper's controller on the ideal one (two seeds each where the
# report takes a spread, one with video), then `leggo report` on them:
#  - the log's header against the README's documented columns;
#  - metrics.json recomputed from log.csv by an independent Python script;
#  - report.html well-formed, every figure and the video linked;
#  - its table recomputed from metrics.json (means, N, verdicts);
#  - the page rendered in headless Chromium: every image and the video
#    loaded, no script or console error; the screenshot is kept in
#    report_screenshot.png beside this test's build folder for a person.
file(REMOVE_RECURSE ${WORK}/report_runs ${WORK}/report_out)
file(READ ${SRC}/scenarios/flat_tripod.yaml text)
string(REPLACE "duration: 60.0" "duration: 5.0" text "${text}")
string(REPLACE "../config" "${SRC}/config" text "${text}")
file(WRITE ${WORK}/report_short.yaml "${text}")
string(REPLACE "plants/realistic.yaml" "plants/ideal.yaml" ideal "${text}")
file(WRITE ${WORK}/report_short_ideal.yaml "${ideal}")
string(REPLACE "name: flat_tripod" "name: flat_tripod_0.75hz" slow "${text}")
string(REPLACE "step_frequency: 1.0" "step_frequency: 0.75" slow "${slow}")
file(WRITE ${WORK}/report_short_075.yaml "${slow}")

set(folders)
function(short_run name scenario mode seed)
  set(folder ${WORK}/report_runs/${name})
  execute_process(COMMAND ${LEGGO} run ${WORK}/${scenario} --out ${folder} --mode ${mode} --seed ${seed} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "leggo run ${name} failed (${rc}): ${out} ${err}")
  endif()
  set(folders ${folders} ${folder} PARENT_SCOPE)
endfunction()
short_run(paper_1 report_short.yaml paper 1 --video)
short_run(paper_2 report_short.yaml paper 2)
short_run(closed_1 report_short.yaml closed_loop 1)
short_run(closed_2 report_short.yaml closed_loop 2)
short_run(ideal_1 report_short_ideal.yaml paper 1)
short_run(paper_075 report_short_075.yaml paper 1)
short_run(closed_075 report_short_075.yaml closed_loop 1)

function(check what)
  execute_process(COMMAND /usr/bin/python3 ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: ${out} ${err}")
  endif()
  message(STATUS "ok, ${what}: ${out}")
endfunction()
# The log's header is the schema the README documents (not the code's own header function).
check("log.csv schema" ${CMAKE_CURRENT_LIST_DIR}/check_log_schema.py ${SRC}/docs/guide/running-scenarios.md ${WORK}/report_runs/paper_1/log.csv)
check("metrics.json from log.csv" ${CMAKE_CURRENT_LIST_DIR}/check_metrics_from_log.py ${folders})
file(SIZE ${WORK}/report_runs/paper_1/video.mp4 size)
if(size LESS 10000)
  message(FATAL_ERROR "video.mp4 is only ${size} bytes")
endif()
# Frames 1.5 s apart (0.75 m at 0.5 m/s, most of a 1 m square): the ground
# moves past, and each carries the overlay.
check("video shows motion and its overlay" ${CMAKE_CURRENT_LIST_DIR}/check_video_frames.py
  ${WORK}/report_runs/paper_1/video.mp4 2.0 3.5)
execute_process(COMMAND ${LEGGO} report ${folders} --out ${WORK}/report_out
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo report failed (${rc}): ${out} ${err}")
endif()
foreach(figure tip_tracking_main torques_main lateral_velocity estimation_flat_tripod_closed_loop_realistic
               contact_flat_tripod_closed_loop_realistic)
  foreach(ext png svg)
    if(NOT EXISTS ${WORK}/report_out/${figure}.${ext})
      message(FATAL_ERROR "missing figure ${figure}.${ext}")
    endif()
  endforeach()
endforeach()
# Well-formed: Python's HTML parser sees every tag closed, the figures and the video linked.
check("report.html" ${CMAKE_CURRENT_LIST_DIR}/check_html.py ${WORK}/report_out/report.html)
check("report table" ${CMAKE_CURRENT_LIST_DIR}/check_report_table.py ${WORK}/report_out/report.html ${folders})
check("report in Chromium" ${CMAKE_CURRENT_LIST_DIR}/check_report_in_browser.py ${WORK}/report_out/report.html
      ${WORK}/report_screenshot.png)
