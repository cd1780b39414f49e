# The Debian package: `cpack -G DEB` in the build folder (scripts/package.sh builds what it needs
# first). One package, surgery-planner, with the `runtime` component: the executables, the
# modules and their panels, the two shared libraries and the project's own phantom model. The
# SDK (headers, CMake package, the libraries' .so links) stays out: a clinic runs the planner,
# it does not build modules. The shared head scan is never installed, so the package carries
# neither it nor its credit.
#
# Where: /opt/surgery-planner, the whole install tree as `cmake --install` lays it out (the host
# looks for modules in bin/modules/ beside its executable; /usr/bin must hold executables only),
# with links from /usr/bin to the executables (the host resolves /proc/self/exe, so a link finds
# the modules of the tree it points into).
set(PLANNER_PACKAGE_PREFIX /opt/surgery-planner)

set(_links ${CMAKE_BINARY_DIR}/package-links)
file(MAKE_DIRECTORY ${_links})
set(_linked planner-cli)
if(PLANNER_BUILD_GUI)
  list(APPEND _linked planner)
endif()
foreach(_exe ${_linked})
  file(CREATE_LINK ${PLANNER_PACKAGE_PREFIX}/${CMAKE_INSTALL_BINDIR}/${_exe} ${_links}/${_exe} SYMBOLIC)
  # EXCLUDE_FROM_ALL: `cmake --install` into a prefix must not write to /usr/bin; only the
  # package asks for this component.
  install(FILES ${_links}/${_exe} DESTINATION /usr/bin COMPONENT package-links EXCLUDE_FROM_ALL)
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME surgery-planner)
set(CPACK_PACKAGE_VENDOR "surgery-planner project")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Surgery planning on 3D scans: fat-grafting simulation in the face")
set(CPACK_PACKAGE_DESCRIPTION
  "A modular surgery-planning platform. A surgeon outlines a region with markers on a 3D scan,
enters a volume in cm3, and a soft-body solve shows the grafted result. Headless runner
planner-cli (and the desktop planner when built with the GUI), the fat-grafting, compare and
physics-scenarios modules with their panels, and a synthetic phantom head to try it on.
Installed in /opt/surgery-planner.")
set(CPACK_PACKAGING_INSTALL_PREFIX ${PLANNER_PACKAGE_PREFIX})
set(CPACK_PACKAGE_CONTACT "surgery-planner maintainers <maintainers@users.noreply.surgeryplanner.example>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${CPACK_PACKAGE_CONTACT})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)   # surgery-planner_VERSION_ARCH.deb
# Depends from the binaries themselves (dpkg-shlibdeps follows RUNPATH $ORIGIN to our own two
# libraries, which are in the package).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Debian ships stripped binaries (a third of the size here); the symbols modules export stay.
set(CPACK_STRIP_FILES ON)

# One package from the components a clinic needs.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL runtime package-links)
set(CPACK_DEBIAN_PACKAGE_NAME ${CPACK_PACKAGE_NAME})

set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)
include(CPack)
