# An outside project using gestalt the two ways docs/CPP.md shows: with GESTALT_SOURCE_DIR set,
# through add_subdirectory of the source tree; otherwise through find_package (installed tree
# on CMAKE_PREFIX_PATH). Driven by tests/package/run_consumer.cmake.
cmake_minimum_required(VERSION 3.25)
project(gestalt_consumer LANGUAGES CXX)

if(GESTALT_SOURCE_DIR)
  add_subdirectory(${GESTALT_SOURCE_DIR} gestalt)
else()
  find_package(gestalt 0.1 CONFIG REQUIRED)
endif()
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE gestalt::gestalt)

# Installed tree: every installed header must compile on its own include path (no internal/
# header, no third-party header is missing). One translation unit includes them all.
if(NOT GESTALT_SOURCE_DIR)
  get_target_property(_include_dirs gestalt::kernel INTERFACE_INCLUDE_DIRECTORIES)
  list(GET _include_dirs 0 _include_dir)
  file(GLOB_RECURSE _headers RELATIVE ${_include_dir} ${_include_dir}/*.h)
  list(LENGTH _headers _count)
  if(_count LESS 50)
    message(FATAL_ERROR "only ${_count} headers installed under ${_include_dir}")
  endif()
  set(_text "// Generated: every installed gestalt header (${_count}).\n")
  foreach(h IN LISTS _headers)
    string(APPEND _text "#include \"${h}\"\n")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp "${_text}")
  add_library(all_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp)
  target_link_libraries(all_headers PRIVATE gestalt::gestalt)
endif()
