# Every third-party library gestalt uses, found once, here. A missing one stops configure
# with a message that names the Debian package (.ci/debian-packages.txt lists them all).
# Order matters: CGAL prepends its own Find modules to CMAKE_MODULE_PATH, which shadow other
# packages' config files, so everything after it is found in CONFIG mode.

macro(gestalt_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "gestalt needs ${what}: install the Debian package '${package}' "
                        "(scripts/setup.sh installs everything in .ci/debian-packages.txt)")
  endif()
endmacro()

find_package(Eigen3 3.3 CONFIG QUIET)
gestalt_require(Eigen3_FOUND "Eigen 3" libeigen3-dev)

find_package(TBB CONFIG QUIET)
gestalt_require(TBB_FOUND "oneTBB" libtbb-dev)

find_package(CGAL 5.5 QUIET)
gestalt_require(CGAL_FOUND "CGAL 5.5" libcgal-dev)

find_package(OpenMesh CONFIG QUIET)
gestalt_require(OpenMesh_FOUND "OpenMesh" libopenmesh-dev)

find_package(draco CONFIG QUIET)
gestalt_require(draco_FOUND "Draco" libdraco-dev)

# zlib (3MF's ZIP archives): CMake's FindZLIB module gives ZLIB::ZLIB.
find_package(ZLIB QUIET)
gestalt_require(ZLIB_FOUND "zlib" zlib1g-dev)

# libpng: CMake's FindPNG module gives PNG::PNG (linked PRIVATE by gestalt_io).
find_package(PNG QUIET)
gestalt_require(PNG_FOUND "libpng" libpng-dev)

# Clipper, OpenVDB, OpenSubdiv and GMP's C++ classes need more than find_package:
# cmake/gestaltThirdParty.cmake (shared with the installed package configuration) says why.
include(${CMAKE_CURRENT_LIST_DIR}/gestaltThirdParty.cmake)
gestalt_find_gmpxx()
gestalt_require(GMPXX_FOUND "GMP with gmpxx.h and libgmpxx" libgmp-dev)
gestalt_find_polyclipping()
gestalt_require(POLYCLIPPING_FOUND "Clipper (polyclipping)" libpolyclipping-dev)
gestalt_find_fonts()
gestalt_require(FONTS_FOUND "FreeType, HarfBuzz and fontconfig" "libfreetype-dev libharfbuzz-dev libfontconfig-dev")
gestalt_find_openvdb()
gestalt_require(OpenVDB_FOUND "OpenVDB" "libopenvdb-dev libboost-iostreams-dev")
set(BUILD_SHARED_LIBS OFF)  # gestalt's libraries are static (linked into the module with PIC)
gestalt_find_opensubdiv()
gestalt_require(OSD_FOUND "OpenSubdiv (headers and libosdCPU)" libosd-dev)

if(GESTALT_BUILD_PYTHON)
  # pybind11's own lookup trips on the pyenv shim; FindPython with an explicit version works.
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.11 COMPONENTS Interpreter Development.Module QUIET)
  gestalt_require(Python_FOUND "Python 3.11 headers" python3-dev)
  find_package(pybind11 CONFIG QUIET)
  gestalt_require(pybind11_FOUND "pybind11" pybind11-dev)
endif()

if(GESTALT_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  gestalt_require(GTest_FOUND "GoogleTest" "libgtest-dev libgmock-dev")
  include(GoogleTest)
endif()

if(GESTALT_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  gestalt_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()
