# libFuzzer harnesses for every reader of untrusted input: meshes (PLY, OBJ, STL), markups,
# sessions, scripts and planner-cli's arguments. A build of its own (PLANNER_FUZZ=ON, clang, build-fuzz/): the readers'
# sources are compiled here with -fsanitize=fuzzer-no-link,address,undefined, without the
# geometry and physics (but the three small geometry files the mesh reader checks orientation
# with), so the build takes a minute. scripts/fuzz.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PLANNER_FUZZ=ON needs clang (CC=clang CXX=clang++; scripts/fuzz.sh sets them)")
endif()
find_package(assimp REQUIRED)
# planner_io's .vtk/.vtp reader (vtk_io.cpp) is VTK's own: linked as it is, not instrumented.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOLegacy IOXML)

set(PLANNER_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g -O1)
file(GLOB _core CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/common/src/core/*.cpp ${PROJECT_SOURCE_DIR}/common/src/text/*.cpp)
file(GLOB _io CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/thirdparty-wrappers/src/io/*.cpp)
add_library(planner_fuzz_inputs STATIC ${_core} ${_io}
  ${PROJECT_SOURCE_DIR}/common/src/files/write_file_atomically.cpp
  ${PROJECT_SOURCE_DIR}/common/src/geometry/markups.cpp
  ${PROJECT_SOURCE_DIR}/common/src/geometry/orientation.cpp
  ${PROJECT_SOURCE_DIR}/common/src/geometry/triangle_defects.cpp
  ${PROJECT_SOURCE_DIR}/common/src/geometry/is_closed_manifold.cpp
  ${PROJECT_SOURCE_DIR}/common/src/geometry/adjacency.cpp
  ${PROJECT_SOURCE_DIR}/common/src/geometry/area.cpp
  ${PROJECT_SOURCE_DIR}/host/app/session/session_file.cpp
  ${PROJECT_SOURCE_DIR}/host/core/src/script_file.cpp)
target_include_directories(planner_fuzz_inputs PUBLIC
  ${PROJECT_SOURCE_DIR}/common/include ${PROJECT_SOURCE_DIR}/thirdparty-wrappers/include
  ${PROJECT_SOURCE_DIR}/host/core/include ${PROJECT_SOURCE_DIR}/host/app/session)
target_link_libraries(planner_fuzz_inputs PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE assimp::assimp VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOLegacy VTK::IOXML)
target_compile_definitions(planner_fuzz_inputs PRIVATE PLANNER_VERSION="${PROJECT_VERSION}")
target_compile_options(planner_fuzz_inputs PUBLIC ${PLANNER_FUZZ_FLAGS})
target_compile_definitions(planner_fuzz_inputs PUBLIC FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)

# vtk and vtp: VTK's own readers behind readMesh. VTK 9.1's legacy reader crashed within seconds
# (SIGSEGV in vtkDataReader::ReadString: a NUL in a number, words after a POLYGONS header): the
# geometry is checked before it reads now (vtk_legacy_check.cpp) and fuzz_vtk is in the default
# list. vtp is not (`scripts/fuzz.sh 30 vtp`): VTK's XML reader leaks on malformed input.
foreach(name ply obj stl vtk vtp markups session script)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE planner_fuzz_inputs)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

# planner-cli's flag parser: pure, its one source file and the standard library only.
add_executable(fuzz_args fuzz_args.cpp ${PROJECT_SOURCE_DIR}/host/cli/cli_args.cpp)
target_include_directories(fuzz_args PRIVATE ${PROJECT_SOURCE_DIR}/host/cli)
target_compile_options(fuzz_args PRIVATE ${PLANNER_FUZZ_FLAGS})
target_link_options(fuzz_args PRIVATE -fsanitize=fuzzer,address,undefined)
