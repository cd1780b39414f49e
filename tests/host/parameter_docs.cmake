# docs/PARAMETERS.md is the parameter tables of the modules, as `planner-cli run MODULE
# --parameters-md` prints them. The check (CTest Docs.ParametersMatchTheTables, ~1 s):
#   cmake -DCLI=build/bin/planner-cli -DDOC=docs/PARAMETERS.md -P tests/host/parameter_docs.cmake
# writes it again instead with -DUPDATE=ON.
set(_modules fat-grafting compare)
set(_text "# Parameters\n\nEvery parameter of each module: its `params.set` key (the panel, scripts, Python), its\n")
string(APPEND _text "`planner-cli` flag, unit, accepted values and default. Generated from the modules' parameter\n")
string(APPEND _text "tables (`modules/*/logic/parameter_table.cpp`) by\n")
string(APPEND _text "`cmake -DCLI=build/bin/planner-cli -DDOC=docs/PARAMETERS.md -DUPDATE=ON -P tests/host/parameter_docs.cmake`;\n")
string(APPEND _text "CTest's `Docs.ParametersMatchTheTables` fails when this file and the tables disagree. Group\n")
string(APPEND _text "`region`: changing it needs the region confirmed again; `advanced`: folded away in the panel.\n")
string(APPEND _text "Numbers may be given as decimal text (`\"12.5\"`, as the CLI passes them); on/off as booleans or\n")
string(APPEND _text "`on`/`off`. A value outside its range is refused with a message naming the key, the range and the unit.\n")
foreach(_m ${_modules})
  execute_process(COMMAND ${CLI} run ${_m} --parameters-md RESULT_VARIABLE _rc OUTPUT_VARIABLE _out
                  ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "planner-cli run ${_m} --parameters-md failed (${_rc}): ${_err}")
  endif()
  string(APPEND _text "\n${_out}")
endforeach()
if(UPDATE)
  file(WRITE ${DOC} "${_text}")
  message(STATUS "wrote ${DOC}")
  return()
endif()
file(READ ${DOC} _doc)
if(NOT _doc STREQUAL _text)
  set(_generated ${CMAKE_CURRENT_BINARY_DIR}/PARAMETERS.md.generated)
  file(WRITE ${_generated} "${_text}")
  message(FATAL_ERROR "${DOC} and the modules' parameter tables disagree: compare it with ${_generated}, "
                      "or write it again with -DUPDATE=ON (see the top of tests/host/parameter_docs.cmake)")
endif()
