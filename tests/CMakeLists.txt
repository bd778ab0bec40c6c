# One GoogleTest executable per module; Python and command-line tests run under ctest too.
function(gestalt_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gestalt_kernel gestalt_render gestalt_io GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    GESTALT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
    GESTALT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

gestalt_gtest(test_core
  core/transform_test.cpp
)
gestalt_gtest(test_mesh
  mesh/measures_test.cpp
  mesh/validate_test.cpp
  mesh/weld_test.cpp
)
gestalt_gtest(test_curve
  curve/bezier_test.cpp
  curve/bspline_test.cpp
  curve/nurbs_test.cpp
  curve/interpolate_test.cpp
  curve/draw_test.cpp
  curve/measure_test.cpp
)
gestalt_gtest(test_hard_curve
  hard/curve_power_basis_test.cpp
  hard/curve_knots_test.cpp
  hard/curve_nurbs_weights_test.cpp
)

# The command and the main job, end to end (Debian's python3 runs pytest).
add_test(NAME cli_tests COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tools)
set_tests_properties(cli_tests PROPERTIES ENVIRONMENT "GESTALT_EXE=$<TARGET_FILE:gestalt>")
add_test(NAME example_wheel COMMAND example_wheel --spokes 16 --out ${CMAKE_BINARY_DIR}/out)
set_tests_properties(example_wheel PROPERTIES PASS_REGULAR_EXPRESSION "closed      yes")
gestalt_gtest(test_primitives mesh/primitives_test.cpp mesh/openscad_primitives_test.cpp)
gestalt_gtest(test_io
  io/round_trip_test.cpp
  io/stl_test.cpp
  io/obj_test.cpp
  io/off_test.cpp
  io/ply_test.cpp
  io/fuzz_test.cpp
)
