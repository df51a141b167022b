# ctest python.install: cmake --install the python component into PREFIX, then import grl from
# there with a clean PYTHONPATH and build an environment.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --component python --prefix ${PREFIX}
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${SITE}
          ${PYTHON} -c "import grl, os; assert grl.__file__.startswith(os.environ['PYTHONPATH']), grl.__file__; print(len(grl.catalogue()), 'types from', grl.__file__)"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc)
  message(FATAL_ERROR "import grl from the installed module failed")
endif()
