# `leggo gait` writes the documented CSV (and a PNG plot), and rejects bad input with 2.
set(csv ${WORK}/gait_test.csv)
set(png ${WORK}/gait_test.png)
file(REMOVE ${csv} ${png})
execute_process(COMMAND ${LEGGO} gait --gait tripod --vx 0.4 --wz 0.1 --frequency 1.0 --cycles 2
                        --csv ${csv} --plot ${png}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo gait failed (${rc}): ${out} ${err}")
endif()
file(STRINGS ${csv} lines)
list(LENGTH lines n)
list(GET lines 0 header)
if(NOT header STREQUAL "t,leg,signal,x,y,z,vx,vy,vz,ax,ay,az")
  message(FATAL_ERROR "unexpected header: ${header}")
endif()
# 2 cycles at 1 Hz and 800 Hz: 1600 ticks plus the standing start, six legs each.
math(EXPR expected "1 + 6 * 1601")
if(NOT n EQUAL expected)
  message(FATAL_ERROR "expected ${expected} lines, got ${n}")
endif()
file(READ ${png} magic LIMIT 4 HEX)
if(NOT magic STREQUAL "89504e47")
  message(FATAL_ERROR "plot is not a PNG (${magic})")
endif()
foreach(bad "--gait;trot" "--frequency;9")
  execute_process(COMMAND ${LEGGO} gait --vx 0.3 ${bad} --csv ${WORK}/bad.csv
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "'${bad}' should exit 2, got ${rc}: ${err}")
  endif()
endforeach()
if(EXISTS ${WORK}/bad.csv)
  message(FATAL_ERROR "a rejected run left an output file")
endif()
message(STATUS "ok: ${n} lines")
# --wide: one row per tick, the legs side by side, the same numbers.
execute_process(COMMAND ${LEGGO} gait --gait tripod --vx 0.4 --wz 0.1 --frequency 1.0 --cycles 2 --wide
                        --csv ${WORK}/gait_wide.csv RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo gait --wide failed (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND /usr/bin/python3 -c "
import csv, sys
long_rows = list(csv.DictReader(open(sys.argv[1])))
wide = list(csv.DictReader(open(sys.argv[2])))
assert len(wide) == 1601, len(wide)
codes = {'stance': 0, 'liftoff': 1, 'midswing': 2, 'touchdown': 3}
for k, row in enumerate(long_rows):
    w = wide[k // 6]
    assert w['t'] == row['t'], (k, w['t'], row['t'])
    leg = row['leg']
    assert int(w[leg + '_signal']) == codes[row['signal'].lower()], (k, row['signal'], w[leg + '_signal'])
    for c in ('x', 'y', 'z', 'vx', 'vy', 'vz', 'ax', 'ay', 'az'):
        assert w[leg + '_' + c] == row[c], (k, leg, c)
print('wide CSV agrees with the long one,', len(wide), 'rows')
" ${csv} ${WORK}/gait_wide.csv RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo gait --wide: ${out} ${err}")
endif()
