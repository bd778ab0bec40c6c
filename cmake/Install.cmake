# `cmake --install build --prefix P`: headers, static libraries and the CMake package
# (find_package(gestalt CONFIG) -> gestalt::gestalt, gestalt::kernel, gestalt::render,
# gestalt::io), the gestalt command, and the Python module (python/CMakeLists.txt).
# docs/CPP.md shows the use; tests/package/ builds an outside program against the result.
include(CMakePackageConfigHelpers)
set(GESTALT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/gestalt")

install(TARGETS gestalt_kernel gestalt_render gestalt_io gestalt_all
  EXPORT gestaltTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT cpp)
# Public headers only: internal/ folders (which may include CGAL, OpenVDB, OpenSubdiv) and the
# fast boolean engine's kernel/csg/fast/ (all internal::) stay in the source tree; no public
# header includes one (the installed consumer test compiles them all).
install(DIRECTORY kernel render io
  DESTINATION ${GESTALT_INSTALL_INCLUDEDIR} COMPONENT cpp
  FILES_MATCHING PATTERN "*.h"
  PATTERN "internal" EXCLUDE
  PATTERN "fast" EXCLUDE)
install(EXPORT gestaltTargets NAMESPACE gestalt:: DESTINATION ${GESTALT_INSTALL_CMAKEDIR} COMPONENT cpp)
configure_package_config_file(cmake/gestaltConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gestaltConfig.cmake
  INSTALL_DESTINATION ${GESTALT_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gestaltConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/gestaltConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/gestaltConfigVersion.cmake
    cmake/gestaltThirdParty.cmake
  DESTINATION ${GESTALT_INSTALL_CMAKEDIR} COMPONENT cpp)
if(TARGET gestalt)
  install(TARGETS gestalt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
endif()
