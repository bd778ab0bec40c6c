# One GoogleTest executable per module; Python and command-line tests run under ctest too.
function(gestalt_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gestalt_kernel gestalt_render gestalt_io GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GESTALT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
    GESTALT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

gestalt_gtest(test_core
  core/transform_test.cpp
)
