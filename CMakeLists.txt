cmake_minimum_required(VERSION 3.25)
project(gestalt VERSION 0.1.0 LANGUAGES CXX)

# ---- global settings ---------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # static libraries also go into the Python module
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF) # pybind11's LTO costs 25-55 s per link here
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)  # a parent project chooses its own
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()
add_compile_options(-Wall -Wextra)

# Under add_subdirectory (docs/CPP.md) only the libraries are built unless asked for more.
option(GESTALT_BUILD_TOOLS "Build the gestalt command and the C++ examples" ${PROJECT_IS_TOP_LEVEL})
option(GESTALT_BUILD_TESTS "Build the GoogleTest suites (needs GESTALT_BUILD_TOOLS)" ${PROJECT_IS_TOP_LEVEL})
option(GESTALT_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(GESTALT_BUILD_PYTHON "Build the Python module" ${PROJECT_IS_TOP_LEVEL})
option(GESTALT_INSTALL "Generate the install rules (cmake --install)" ${PROJECT_IS_TOP_LEVEL})
if(GESTALT_BUILD_TESTS AND NOT GESTALT_BUILD_TOOLS)
  message(FATAL_ERROR "GESTALT_BUILD_TESTS needs GESTALT_BUILD_TOOLS (the tests run the gestalt command)")
endif()
include(GNUInstallDirs)
# Headers keep their paths from the repository root ("kernel/mesh/mesh.h") under include/gestalt.
set(GESTALT_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/gestalt")

# ---- third-party libraries (cmake/Dependencies.cmake says why each line is as it is) -----
include(cmake/Dependencies.cmake)

# ---- our modules, lower layers first -----------------------------------------------------
add_subdirectory(kernel)
add_subdirectory(render)
add_subdirectory(io)
# gestalt::gestalt: the three libraries together (the target most programs link).
add_library(gestalt_all INTERFACE)
set_target_properties(gestalt_all PROPERTIES EXPORT_NAME gestalt)
target_link_libraries(gestalt_all INTERFACE gestalt_io gestalt_render gestalt_kernel)
add_library(gestalt::gestalt ALIAS gestalt_all)
if(GESTALT_BUILD_TOOLS)
  add_subdirectory(tools)
  add_subdirectory(examples)
endif()
if(GESTALT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(GESTALT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GESTALT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GESTALT_INSTALL)
  include(cmake/Install.cmake)
endif()
