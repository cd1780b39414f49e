# planner_add_module(<id> SOURCES ... [WEB_DIR dir] [NO_INSTALL]): a module shared library in the
# host's modules folder, exporting nothing but the entry symbol, with its panel copied beside it.
set(_PLANNER_MODULE_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})
function(planner_add_module id)
  cmake_parse_arguments(M "NO_INSTALL" "WEB_DIR;TARGET" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT M_TARGET)
    set(M_TARGET module_${id})
    string(REPLACE "-" "_" M_TARGET ${M_TARGET})
  endif()
  add_library(${M_TARGET} MODULE ${M_SOURCES})
  set_property(GLOBAL APPEND PROPERTY PLANNER_MODULE_TARGETS ${M_TARGET})
  target_link_libraries(${M_TARGET} PRIVATE Planner::common ${M_LIBRARIES})
  if(DEFINED PLANNER_MODULE_OUTPUT_DIR)
    set(_out ${PLANNER_MODULE_OUTPUT_DIR})
  else()
    set(_out ${CMAKE_BINARY_DIR}/modules)
  endif()
  set_target_properties(${M_TARGET} PROPERTIES
    OUTPUT_NAME ${id} PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${_out}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${M_TARGET} PRIVATE
    -Wl,--version-script=${_PLANNER_MODULE_CMAKE_DIR}/module.map -Wl,--no-undefined)
  if(PLANNER_WARNINGS)
    target_compile_options(${M_TARGET} PRIVATE ${PLANNER_WARNINGS})
  endif()
  # Installed as in the build tree: bin/modules/ beside the executables, which look there
  # (host::moduleSearchPath), the panel in bin/modules/<id>/web; the libraries it links in lib/.
  # NO_INSTALL: a test fixture.
  include(GNUInstallDirs)
  set_target_properties(${M_TARGET} PROPERTIES INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
  if(NOT M_NO_INSTALL)
    install(TARGETS ${M_TARGET} LIBRARY DESTINATION ${CMAKE_INSTALL_BINDIR}/modules COMPONENT runtime)
    if(M_WEB_DIR)
      install(DIRECTORY ${M_WEB_DIR}/ DESTINATION ${CMAKE_INSTALL_BINDIR}/modules/${id}/web COMPONENT runtime)
    endif()
  endif()
  if(M_WEB_DIR)
    # Copied whenever a panel file changes (not only when the library relinks).
    file(GLOB_RECURSE _web_files CONFIGURE_DEPENDS ${M_WEB_DIR}/*)
    set(_stamp ${CMAKE_CURRENT_BINARY_DIR}/${M_TARGET}-web.stamp)
    add_custom_command(OUTPUT ${_stamp}
      COMMAND ${CMAKE_COMMAND} -E copy_directory ${M_WEB_DIR} ${_out}/${id}/web
      COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
      DEPENDS ${_web_files}
      COMMENT "Copying the ${id} panel")
    add_custom_target(${M_TARGET}_web DEPENDS ${_stamp})
    add_dependencies(${M_TARGET} ${M_TARGET}_web)
  endif()
endfunction()
