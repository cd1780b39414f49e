# The Python binding (docs/PYTHON.md): `surgery_planner`, a pybind11 extension that runs the
# modules' logic libraries in-process. Built when pybind11 is found (Debian: pybind11-dev);
# with PLANNER_REQUIRE_ALL_TESTS its absence is an error, as for every other test tool.
option(PLANNER_BUILD_PYTHON "Build the Python binding (needs pybind11)" ON)
if(NOT PLANNER_BUILD_PYTHON)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(PLANNER_REQUIRE_ALL_TESTS)
    message(FATAL_ERROR "The Python binding needs pybind11 and Python's headers (apt install pybind11-dev python3-dev), "
                        "or configure with -DPLANNER_BUILD_PYTHON=OFF")
  endif()
  message(STATUS "Python binding: skipped (no pybind11 or no Python headers)")
  return()
endif()

# The runs of each module apart: both modules' headers are "logic/*.h" under their own folder,
# so no file sees both include paths.
add_library(planner_python_host STATIC src/embedded_host.cpp src/view_scalars.cpp)
target_include_directories(planner_python_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(planner_python_host PUBLIC planner_common PRIVATE planner_host_core)  # view events: its parser
add_library(planner_python_fat_grafting STATIC src/fat_grafting_run.cpp)
target_link_libraries(planner_python_fat_grafting PUBLIC planner_python_host PRIVATE fat_grafting_logic)
add_library(planner_python_compare STATIC src/compare_run.cpp)
target_link_libraries(planner_python_compare PUBLIC planner_python_host PRIVATE compare_logic)
foreach(_lib planner_python_host planner_python_fat_grafting planner_python_compare)
  target_compile_options(${_lib} PRIVATE ${PLANNER_WARNINGS})
endforeach()

pybind11_add_module(surgery_planner MODULE NO_EXTRAS src/module.cpp src/arrays.cpp src/keyword_flags.cpp src/model_files.cpp)
target_link_libraries(surgery_planner PRIVATE planner_python_fat_grafting planner_python_compare planner_io planner_common)
target_compile_options(surgery_planner PRIVATE ${PLANNER_WARNINGS})
# NO_EXTRAS: no LTO and no strip (link time; the project builds hidden-visibility anyway).
# Importable from the build tree: PYTHONPATH=build/python python3 -c "import surgery_planner".
set_target_properties(surgery_planner PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# Installed under PREFIX's site-packages as a virtual environment lays it out (lib/python3.X/
# site-packages), so `cmake --install build --prefix "$VIRTUAL_ENV"` makes it importable there;
# elsewhere, PYTHONPATH=PREFIX/lib/python3.X/site-packages. It finds libplanner-*.so in PREFIX/lib.
set(PLANNER_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the Python binding, relative to the prefix")
file(RELATIVE_PATH _to_lib "/prefix/${PLANNER_PYTHON_INSTALL_DIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(surgery_planner PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_lib}")
install(TARGETS surgery_planner LIBRARY DESTINATION ${PLANNER_PYTHON_INSTALL_DIR} COMPONENT python)

if(PLANNER_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${CMAKE_BINARY_DIR}/tests/python)
endif()
