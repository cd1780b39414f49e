# The house installs: `cmake --install` into a temporary prefix, and the Debian package unpacked,
# each run the phantom job and must give the build tree's report. Neither compiles anything: they
# install or pack the tree already built (so run them after a full build, as scripts/test.sh does).
# Python (stdlib only) compares the reports.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  planner_test_unavailable(Install.TheInstalledTreeRunsAnywhereAsTheBuildTree "no python3 (scripts/install-deps.sh)")
  return()
endif()

set(_reference ${CMAKE_CURRENT_BINARY_DIR}/build-tree-run)
# The build tree's own run, once, for both to compare against (~1.5 s).
add_test(NAME Install.BuildTreeReferenceRun
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_phantom.sh $<TARGET_FILE:planner-cli>
          ${PROJECT_SOURCE_DIR}/resources/models ${_reference})
set_tests_properties(Install.BuildTreeReferenceRun PROPERTIES FIXTURES_SETUP install_reference TIMEOUT 120)

# ~3 s: install (~0.3 s), move, list modules, the phantom job, compare.
add_test(NAME Install.TheInstalledTreeRunsAnywhereAsTheBuildTree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_tree_test.sh ${CMAKE_BINARY_DIR} ${Python3_EXECUTABLE} ${_reference})
set_tests_properties(Install.TheInstalledTreeRunsAnywhereAsTheBuildTree PROPERTIES
  FIXTURES_REQUIRED install_reference TIMEOUT 300)

find_program(PLANNER_DPKG_DEB dpkg-deb)
if(PLANNER_DPKG_DEB)
  # ~3 s: cpack without dpkg-shlibdeps (deb_package_test.sh says why), unpack, the phantom job.
  add_test(NAME Install.TheDebianPackageRunsAsTheBuildTree
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_package_test.sh ${CMAKE_BINARY_DIR} ${Python3_EXECUTABLE}
            ${_reference} ${PROJECT_VERSION})
  set_tests_properties(Install.TheDebianPackageRunsAsTheBuildTree PROPERTIES
    FIXTURES_REQUIRED install_reference TIMEOUT 300)
else()
  planner_test_unavailable(Install.TheDebianPackageRunsAsTheBuildTree "no dpkg-deb (not a Debian system)")
endif()
