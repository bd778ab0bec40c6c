# The third-party libraries that take more than one find_package line, found the same way by
# the build (cmake/Dependencies.cmake) and by an installed gestalt's package configuration
# (gestaltConfig.cmake, for the static libraries' private dependencies). Each macro leaves the
# variable named in its comment true when found; the caller decides what a miss means.

# -> POLYCLIPPING_FOUND. Clipper 6.4 (2D booleans and offsets): Debian ships a pkg-config file,
# no CMake config. Polyclipping::polyclipping is the target gestalt links.
macro(gestalt_find_polyclipping)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(POLYCLIPPING QUIET IMPORTED_TARGET polyclipping)
  endif()
  if(POLYCLIPPING_FOUND AND NOT TARGET Polyclipping::polyclipping)
    add_library(Polyclipping::polyclipping INTERFACE IMPORTED)
    set_target_properties(Polyclipping::polyclipping PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::POLYCLIPPING)
  endif()
endmacro()

# -> FONTS_FOUND. FreeType, HarfBuzz and fontconfig (OpenSCAD's text(), io/text_shape.cpp):
# Debian ships pkg-config files for all three. Gestalt::fonts is the target gestalt links.
macro(gestalt_find_fonts)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(FONTS QUIET IMPORTED_TARGET freetype2 harfbuzz fontconfig)
  endif()
  if(FONTS_FOUND AND NOT TARGET Gestalt::fonts)
    add_library(Gestalt::fonts INTERFACE IMPORTED)
    set_target_properties(Gestalt::fonts PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::FONTS)
  endif()
endmacro()

# -> OpenVDB_FOUND. OpenVDB ships only a find module, and that module sets BUILD_SHARED_LIBS ON
# in its caller's scope: put back as it was.
macro(gestalt_find_openvdb)
  if(DEFINED BUILD_SHARED_LIBS)
    set(_gestalt_build_shared_libs "${BUILD_SHARED_LIBS}")
  else()
    unset(_gestalt_build_shared_libs)
  endif()
  list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
  find_package(OpenVDB QUIET)
  list(POP_BACK CMAKE_MODULE_PATH)
  if(DEFINED _gestalt_build_shared_libs)
    set(BUILD_SHARED_LIBS "${_gestalt_build_shared_libs}")
  else()
    unset(BUILD_SHARED_LIBS)
  endif()
endmacro()

# -> OSD_FOUND. Debian's OpenSubdiv config points at static libraries that are not shipped and
# fails configure without a way to catch it: OpenSubdiv::osdCPU is made by hand.
macro(gestalt_find_opensubdiv)
  find_path(OSD_INCLUDE_DIR opensubdiv/version.h)
  find_library(OSD_CPU_LIBRARY osdCPU)
  set(OSD_FOUND FALSE)
  if(OSD_INCLUDE_DIR AND OSD_CPU_LIBRARY)
    set(OSD_FOUND TRUE)
    if(NOT TARGET OpenSubdiv::osdCPU)
      add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
      set_target_properties(OpenSubdiv::osdCPU PROPERTIES
        IMPORTED_LOCATION "${OSD_CPU_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OSD_INCLUDE_DIR}")
    endif()
  endif()
endmacro()

# -> GMPXX_FOUND. GMP's C++ classes (exact rationals outside CGAL: kernel/csg/fast/orient2d.cpp)
# ship no CMake config: Gmp::gmpxx is made by hand.
macro(gestalt_find_gmpxx)
  find_path(GMPXX_INCLUDE_DIR gmpxx.h)
  find_library(GMP_LIBRARY gmp)
  find_library(GMPXX_LIBRARY gmpxx)
  set(GMPXX_FOUND FALSE)
  if(GMPXX_INCLUDE_DIR AND GMP_LIBRARY AND GMPXX_LIBRARY)
    set(GMPXX_FOUND TRUE)
    if(NOT TARGET Gmp::gmpxx)
      add_library(Gmp::gmpxx INTERFACE IMPORTED)
      set_target_properties(Gmp::gmpxx PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${GMPXX_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${GMPXX_LIBRARY};${GMP_LIBRARY}")
    endif()
  endif()
endmacro()
