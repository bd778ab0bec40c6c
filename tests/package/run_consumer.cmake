# Builds and runs tests/package/consumer against gestalt, from scratch each time:
#   cmake -DMODE=installed|subdirectory -DGESTALT_BUILD=<build dir> -DGESTALT_SOURCE=<source>
#         -DWORK=<scratch dir> -P run_consumer.cmake
# installed:    cmake --install GESTALT_BUILD into WORK/prefix, find_package(gestalt) from there.
# subdirectory: add_subdirectory of the source tree, through WORK/tree: a folder of symbolic
#   links to the source's top-level entries, with the consumer's build folder beside them. The
#   compile commands then name the sources as the main build's do ("../kernel/x.cpp" with
#   CCACHE_BASEDIR at the tree), so ccache serves the library objects the main build made
#   instead of compiling CGAL and OpenVDB again (minutes on 2 cores).
cmake_minimum_required(VERSION 3.25)
foreach(v MODE GESTALT_BUILD GESTALT_SOURCE WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_consumer.cmake: -D${v}=... is required")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " text "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${text}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(consumer_source ${CMAKE_CURRENT_LIST_DIR}/consumer)
set(generator -G Ninja -DCMAKE_BUILD_TYPE=Release)
if(MODE STREQUAL "installed")
  run(${CMAKE_COMMAND} --install ${GESTALT_BUILD} --prefix ${WORK}/prefix --component cpp)
  set(build ${WORK}/build)
  run(${CMAKE_COMMAND} ${generator} -S ${consumer_source} -B ${build} -DCMAKE_PREFIX_PATH=${WORK}/prefix)
  set(env)
elseif(MODE STREQUAL "subdirectory")
  set(tree ${WORK}/tree)
  file(MAKE_DIRECTORY ${tree})
  file(GLOB entries RELATIVE ${GESTALT_SOURCE} ${GESTALT_SOURCE}/*)
  foreach(e IN LISTS entries)
    if(NOT e MATCHES "^(\\.git|build.*|out)$")
      file(CREATE_LINK ${GESTALT_SOURCE}/${e} ${tree}/${e} SYMBOLIC)
    endif()
  endforeach()
  set(build ${tree}/consumer-build)
  set(env ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${tree})
  run(${env} ${CMAKE_COMMAND} ${generator} -S ${consumer_source} -B ${build} -DGESTALT_SOURCE_DIR=${tree})
else()
  message(FATAL_ERROR "run_consumer.cmake: MODE is installed or subdirectory, not '${MODE}'")
endif()
run(${env} ${CMAKE_COMMAND} --build ${build} -j 2)
run(${build}/consumer ${WORK}/part.stl)
