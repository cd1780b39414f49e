# ctest: the checked-in phantom files are exactly what make-phantom generates today.
# -DGENERATOR=path/to/make-phantom -DMODELS=resources/models -DWORK=scratch folder
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${GENERATOR}" "${WORK}" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make-phantom failed (${rc})")
endif()
foreach(name phantom-head.ply phantom-left-cheek.mrk.json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/${name}" "${MODELS}/${name}"
                  RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "resources/models/${name} is stale: run `ninja phantom-models` and commit it")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
message(STATUS "phantom models are up to date")
