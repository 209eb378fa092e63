# `leggo model --robot BAD.yaml` must exit 2 and name the file, line and key.
execute_process(COMMAND ${LEGGO} model --robot ${ROBOT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "negative_femur.yaml:[0-9]+: key 'legs.links.femur'")
  message(FATAL_ERROR "message does not name file, line and key: ${err}")
endif()
message(STATUS "ok: ${err}")
