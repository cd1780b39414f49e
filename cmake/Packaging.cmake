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
if(PLANNER_BUILD_GUI)
  # The desktop in the system's application menu (it opens models from its File menu, so no %f).
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/debian/surgery-planner.desktop DESTINATION /usr/share/applications
    COMPONENT package-system EXCLUDE_FROM_ALL)
endif()
foreach(_exe ${_linked})
  file(CREATE_LINK ${PLANNER_PACKAGE_PREFIX}/${CMAKE_INSTALL_BINDIR}/${_exe} ${_links}/${_exe} SYMBOLIC)
  # Component package-system (the links, /usr/share/doc's copyright): paths outside the prefix.
  # EXCLUDE_FROM_ALL: `cmake --install` into a prefix must not write to /usr; only the package
  # asks for this component.
  install(FILES ${_links}/${_exe} DESTINATION /usr/bin COMPONENT package-system EXCLUDE_FROM_ALL)
endforeach()

# Debian's copyright file (cmake/debian/copyright: what the package holds and compiles in, and
# the project's own licence, not stated yet). Debian wants it in /usr/share/doc/PACKAGE, so it
# goes there in the package only; `cmake --install` puts it in PREFIX/share/doc/surgery-planner.
install(FILES ${PROJECT_SOURCE_DIR}/cmake/debian/copyright DESTINATION /usr/share/doc/surgery-planner
  COMPONENT package-system EXCLUDE_FROM_ALL)
install(FILES ${PROJECT_SOURCE_DIR}/cmake/debian/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/surgery-planner
  COMPONENT runtime)
# And its changelog.gz (a native package's; Debian wants it compressed, gzip -n: the same bytes
# from the same text).
find_program(PLANNER_GZIP gzip)
if(PLANNER_GZIP)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/debian/changelog)
  execute_process(COMMAND ${PLANNER_GZIP} -9nc ${PROJECT_SOURCE_DIR}/cmake/debian/changelog
    OUTPUT_FILE ${_links}/changelog.gz RESULT_VARIABLE _gzip_failed)
  if(NOT _gzip_failed)
    install(FILES ${_links}/changelog.gz DESTINATION /usr/share/doc/surgery-planner
      COMPONENT package-system EXCLUDE_FROM_ALL)
  endif()
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME surgery-planner)
set(CPACK_PACKAGE_VENDOR "surgery-planner project")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Surgery planning on 3D scans: fat-grafting simulation in the face")
# (Lines under 80 characters: lintian.)
set(CPACK_PACKAGE_DESCRIPTION
  "A modular surgery-planning platform. A surgeon outlines a region with markers
on a 3D scan, enters a volume in cm3, and a soft-body solve shows the grafted
result. The headless runner planner-cli (and the desktop planner when built
with the GUI), the fat-grafting, compare and physics-scenarios modules with
their panels, and a synthetic phantom head to try it on. Installed in
/opt/surgery-planner.")
set(CPACK_PACKAGING_INSTALL_PREFIX ${PLANNER_PACKAGE_PREFIX})
set(CPACK_PACKAGE_CONTACT "surgery-planner maintainers <maintainers@users.noreply.surgeryplanner.example>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${CPACK_PACKAGE_CONTACT})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)   # surgery-planner_VERSION_ARCH.deb
# Depends from the binaries themselves (dpkg-shlibdeps follows RUNPATH $ORIGIN to our own two
# libraries, which are in the package).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# CHOLMOD runs on whatever libblas.so.3 the system chose, and Depends alone gives Debian's
# reference BLAS: on a fresh Debian 12 the phantom's 10 cm³ job then took 1.6x as long
# (scripts/check-package-on-fresh-debian.sh) and its numbers differed from a build tree on
# OpenBLAS in the last bits. apt installs Recommends by default.
if(PLANNER_CHOLMOD_INCLUDE_DIR AND PLANNER_CHOLMOD_LIBRARY)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libopenblas0")
endif()
# Debian ships stripped binaries (a third of the size here); the symbols modules export stay.
set(CPACK_STRIP_FILES ON)

# One package from the components a clinic needs.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL runtime package-system)
set(CPACK_DEBIAN_PACKAGE_NAME ${CPACK_PACKAGE_NAME})

set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/package)
include(CPack)
