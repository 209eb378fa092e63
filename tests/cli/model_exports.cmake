# `leggo model --mjcf/--urdf`: each export says what it wrote; MuJoCo's own
# tools (Debian's libmujoco-samples) compile the MJCF and step it with noisy
# controls on its motors; the URDF parses as XML with *_joint joints and the
# imu frame.
file(REMOVE ${WORK}/export_bruce.xml ${WORK}/export_bruce.mjb ${WORK}/export_bruce.urdf)
execute_process(COMMAND ${LEGGO} model --mjcf ${WORK}/export_bruce.xml --urdf ${WORK}/export_bruce.urdf
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "leggo model --mjcf --urdf failed (${rc}): ${out} ${err}")
endif()
if(NOT out MATCHES "wrote .*export_bruce.xml: MJCF" OR NOT out MATCHES "wrote .*export_bruce.urdf: URDF")
  message(FATAL_ERROR "the exports do not say what they wrote: ${out}")
endif()
if(out MATCHES "Kinematic top speed")
  message(FATAL_ERROR "an export printed the capability table too: ${out}")
endif()
find_program(MJ_COMPILE mujoco-compile)
find_program(MJ_TESTSPEED mujoco-testspeed)
if(NOT MJ_COMPILE OR NOT MJ_TESTSPEED)
  message(FATAL_ERROR "MuJoCo's tools are missing (scripts/install-deps installs libmujoco-samples)")
endif()
execute_process(COMMAND ${MJ_COMPILE} ${WORK}/export_bruce.xml ${WORK}/export_bruce.mjb
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/export_bruce.mjb)
  message(FATAL_ERROR "mujoco-compile refused the exported MJCF (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND ${MJ_TESTSPEED} ${WORK}/export_bruce.xml 400 1 0.01
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "Degrees of freedom +: 24")
  message(FATAL_ERROR "mujoco-testspeed could not step the exported MJCF (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND /usr/bin/python3 -c "
import sys, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
joints = [j.get('name') for j in r.iter('joint') if j.get('type') == 'revolute']
links = {l.get('name') for l in r.iter('link')}
assert len(joints) == 18 and all(j.endswith('_joint') for j in joints), joints
assert not links & set(joints), 'a joint shares its name with a link'
assert 'imu' in links, 'no imu frame'
print(len(joints), 'revolute joints,', len(links), 'links')
" ${WORK}/export_bruce.urdf RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the exported URDF: ${out} ${err}")
endif()
message(STATUS "ok: ${out}")
