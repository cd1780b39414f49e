cmake_minimum_required(VERSION 3.20)
# C is required by Debian's VTK (its MPI target probes the C compiler).
project(SurgeryPlanner VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Only what is marked for export leaves a shared library (module entry, SDK API).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(PLANNER_BUILD_GUI "Build the Qt/VTK desktop host" ON)
option(PLANNER_BUILD_TESTS "Build the tests" ON)
option(PLANNER_BUILD_BENCHMARKS "Build the benchmarks" ON)
# CI (scripts/test.sh) turns this on: a GUI or panel test that cannot run (no node, no chromium,
# no X display) fails instead of skipping, so a green run means every test ran.
option(PLANNER_REQUIRE_ALL_TESTS "Fail, not skip, the tests whose tools are missing" OFF)
set(PLANNER_SANITIZE "" CACHE STRING "address|thread: build everything with that sanitizer")

if(PLANNER_SANITIZE)
  # -O1 -g1 (after the build type's flags, so they win): compiles in half the time of -O2 -g
  # (measured on markups.cpp under ASan: 15 s against 35 s), and line tables are all a
  # sanitizer's report needs.
  # gcc 12 at -O1 under ASan warns "may be used uninitialized" inside libstdc++'s std::regex
  # (std::function moved in regex_automaton.h, script_runner.cpp): a known false positive in the
  # library's code, not ours; the release build keeps the warning.
  add_compile_options(-fsanitize=${PLANNER_SANITIZE} -fno-omit-frame-pointer -O1 -g1 -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=${PLANNER_SANITIZE})
endif()

# Unity builds: each target's sources compiled in batches of eight, one translation unit a batch.
# Eigen, nlohmann/json and gtest are then parsed and instantiated once a batch instead of once a
# file: planner_common builds in 171 s of CPU instead of 319 s (measured, gcc 12, Release). The
# price: a file-local helper (anonymous namespace, static) needs a name of its own within its
# target. Turn it off while editing one file over and over (-DPLANNER_UNITY_BUILD=OFF): a change
# then rebuilds that file alone, not its batch.
option(PLANNER_UNITY_BUILD "Compile each target's sources in batches (faster clean builds)" ON)
set(CMAKE_UNITY_BUILD ${PLANNER_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

set(PLANNER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(PLANNER_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # gcc takes a .cpp included into a unity batch for a header, and warns that a test class
  # derives from a fixture in an anonymous namespace "in a header": true of headers, not of these.
  list(APPEND PLANNER_WARNINGS -Wno-subobject-linkage)
endif()

# Every binary into bin/, every module into bin/modules/: the host finds its modules
# next to itself, in the build tree as in an install.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(PLANNER_MODULE_OUTPUT_DIR ${CMAKE_BINARY_DIR}/bin/modules)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# The fuzz harnesses are a build of their own (clang, build-fuzz/): nothing else is built there.
option(PLANNER_FUZZ "Build only the libFuzzer harnesses (tests/fuzz; needs clang)" OFF)
if(PLANNER_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

if(PLANNER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The module SDK's CMake helpers; installed with the SDK for out-of-tree modules.
include(common/cmake/PlannerModule.cmake)

# VTK once for the whole build, before any folder asks for it: its imported targets are made by
# the first find_package and live in that folder's scope, so the dependencies of every component
# any folder links (X11, GLEW, Qt's OpenGL for the desktop and the benchmark plots) must be
# found with them. The headless build needs only IO and the data model.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOLegacy IOXML
  OPTIONAL_COMPONENTS FiltersSources FiltersModeling RenderingCore RenderingOpenGL2 InteractionStyle
  RenderingAnnotation RenderingFreeType GUISupportQt IOImage ChartsCore ViewsContext2D RenderingContextOpenGL2)

# planner_test_unavailable(): the modules' test folders use it too, so it is defined first.
include(tests/unavailable_test.cmake)
add_subdirectory(common)
add_subdirectory(thirdparty-wrappers)
add_subdirectory(host)
add_subdirectory(modules)
# The Python binding (pybind11; optional): docs/PYTHON.md.
add_subdirectory(python)
add_subdirectory(resources)
if(PLANNER_BUILD_TESTS)
  add_subdirectory(tests)  # the benchmarks too, when they are on
elseif(PLANNER_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()

# After every install() rule: CPack collects them (the Debian package).
include(cmake/Packaging.cmake)
