cmake_minimum_required(VERSION 3.25)
project(gestalt VERSION 0.1.0 LANGUAGES CXX)

# ---- global settings ---------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # static libraries also go into the Python module
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF) # pybind11's LTO costs 25-55 s per link here
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()
add_compile_options(-Wall -Wextra)

option(GESTALT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GESTALT_BUILD_BENCH "Build the benchmarks" ON)
option(GESTALT_BUILD_PYTHON "Build the Python module" ON)

# ---- third-party libraries (cmake/Dependencies.cmake says why each line is as it is) -----
include(cmake/Dependencies.cmake)

# ---- our modules, lower layers first -----------------------------------------------------
add_subdirectory(kernel)
add_subdirectory(render)
add_subdirectory(io)
add_subdirectory(tools)
add_subdirectory(examples)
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
