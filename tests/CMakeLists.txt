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
  core/exact_predicates_test.cpp
  core/progress_test.cpp
)
target_link_libraries(test_core PRIVATE Gmp::gmpxx)  # the rational reference of exact_predicates_test
gestalt_gtest(test_mesh
  mesh/measures_test.cpp
  mesh/validate_test.cpp
  mesh/weld_test.cpp
  mesh/crease_normals_test.cpp
  mesh/simplify_test.cpp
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
# Issue 16's hostile inputs (tests/hostile/make_hostile.py): each refused or read within 5 s and 1 GB.
add_test(NAME hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile/run_hostile.sh $<TARGET_FILE:gestalt> ${CMAKE_BINARY_DIR}/hostile)
# 5 s on a quiet machine; ctest runs it beside other tests (nodes8000.gltf's `info` takes 2-4 s).
set_tests_properties(hostile_inputs PROPERTIES TIMEOUT 300 ENVIRONMENT "HOSTILE_SECONDS=15")
# libFuzzer targets (tests/fuzz: mesh readers, .csg reader + evaluator, .bpt reader + tessellation),
# built with Debian's clang under ASan/UBSan against this build's libraries, 60 s each from the
# seed corpus with a fixed seed.
find_program(GESTALT_CLANGXX clang++)
if(GESTALT_CLANGXX)
  add_test(NAME fuzz_readers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${CMAKE_BINARY_DIR} 60)
  set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 1800 ENVIRONMENT "FUZZ_CXX=${GESTALT_CLANGXX}")
else()
  message(WARNING "fuzz_readers not registered: no clang++ (Debian package clang)")
endif()
# The C++ package from outside (tests/package): an installed tree, and add_subdirectory.
foreach(mode IN ITEMS installed subdirectory)
  add_test(NAME package_consumer_${mode}
    COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DGESTALT_BUILD=${CMAKE_BINARY_DIR}
            -DGESTALT_SOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_BINARY_DIR}/package/${mode}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
  set_tests_properties(package_consumer_${mode} PROPERTIES TIMEOUT 900)
endforeach()
add_test(NAME example_wheel COMMAND example_wheel --spokes 16 --out ${CMAKE_BINARY_DIR}/out)
gestalt_gtest(test_hausdorff mesh/hausdorff_test.cpp)
# Issue 16: limits at their edges, polygon triangulation, scale-free verdicts.
gestalt_gtest(test_reliability io/limits_test.cpp io/polygon_test.cpp mesh/scale_free_test.cpp)
gestalt_gtest(test_procedural procedural/terrain_test.cpp procedural/lsystem_test.cpp procedural/turtle_test.cpp
  procedural/particles_test.cpp procedural/parametric_lsystem_test.cpp)
gestalt_gtest(test_volume volume/octree_test.cpp volume/voxel_mesh_test.cpp volume/level_set_test.cpp
  hard/volume_exact_test.cpp)
gestalt_gtest(test_io
  io/round_trip_test.cpp
  io/stl_test.cpp
  io/obj_test.cpp
  io/off_test.cpp
  io/ply_test.cpp
  io/fuzz_test.cpp
  io/atomic_write_test.cpp
  io/draco_test.cpp
  io/gltf_test.cpp
  io/threemf_test.cpp
  io/unit_test.cpp
)

# ---- Python: the module's pytest suite and the Python wheel example ------------------------
if(GESTALT_BUILD_PYTHON)
  # The suite needs numpy and pytest: Debian's python3 has them, the pyenv one does not. Use the
  # interpreter the module was built for when it has them, else /usr/bin/python3 if it is the
  # same version (the module's ABI).
  set(GESTALT_PYTEST_PYTHON "")
  foreach(candidate IN ITEMS "${Python_EXECUTABLE}" /usr/bin/python3)
    if(NOT GESTALT_PYTEST_PYTHON)
      execute_process(COMMAND ${candidate} -c "import sys, numpy, pytest; print('%d.%d' % sys.version_info[:2])"
        OUTPUT_VARIABLE _gestalt_py_version OUTPUT_STRIP_TRAILING_WHITESPACE
        RESULT_VARIABLE _gestalt_py_rc ERROR_QUIET)
      if(_gestalt_py_rc EQUAL 0 AND _gestalt_py_version STREQUAL "${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}")
        set(GESTALT_PYTEST_PYTHON "${candidate}")
      endif()
    endif()
  endforeach()
  set(_gestalt_python_env
    "PYTHONPATH=${GESTALT_PYTHON_PATH}"
    "GESTALT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "PYTHONDONTWRITEBYTECODE=1")
  if(TARGET example_wheel)
    list(APPEND _gestalt_python_env "GESTALT_WHEEL_EXE=$<TARGET_FILE:example_wheel>")
  endif()
  if(GESTALT_PYTEST_PYTHON)
    add_test(NAME python_tests
      COMMAND ${GESTALT_PYTEST_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
    set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${_gestalt_python_env}")
  else()
    message(WARNING "python_tests not registered: neither ${Python_EXECUTABLE} nor /usr/bin/python3 "
                    "(Python ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}) has numpy and pytest")
  endif()
  # docs/TUTORIAL.md's code blocks, in order, in an empty folder (tests/docs/run_tutorial.py),
  # and the API reference from the docstrings (pydoc; every public name documented).
  add_test(NAME docs_tutorial
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_tutorial.py ${PROJECT_SOURCE_DIR}/docs/TUTORIAL.md
            ${CMAKE_BINARY_DIR}/docs/tutorial $<TARGET_FILE_DIR:gestalt>)
  set_tests_properties(docs_tutorial PROPERTIES ENVIRONMENT "${_gestalt_python_env}" TIMEOUT 600)
  add_test(NAME api_reference
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/api_reference.py ${CMAKE_BINARY_DIR}/docs/api)
  set_tests_properties(api_reference PROPERTIES ENVIRONMENT "${_gestalt_python_env}")
  # 200 brackets on a local Dask cluster (gestalt.batch; Debian's python3-distributed, else skipped).
  add_test(NAME batch_dask
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/package/batch_dask.py ${CMAKE_BINARY_DIR}/package/batch_dask)
  set_tests_properties(batch_dask PROPERTIES ENVIRONMENT "${_gestalt_python_env}" SKIP_RETURN_CODE 77 TIMEOUT 600)
  # The module installed into fresh venvs and imported from outside the trees (with and without
  # numpy), its stub checked by mypy there; and mypy on the examples against the built stub.
  if(GESTALT_INSTALL)
    add_test(NAME python_venv_install
      COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/package/python_venv.py ${CMAKE_BINARY_DIR}
              ${CMAKE_BINARY_DIR}/package/venv)
    set_tests_properties(python_venv_install PROPERTIES TIMEOUT 300)
  endif()
  # mypy (Debian's python3-mypy) in an interpreter of the module's version, for the typing test.
  set(GESTALT_MYPY_PYTHON "")
  foreach(candidate IN ITEMS "${Python_EXECUTABLE}" /usr/bin/python3)
    if(NOT GESTALT_MYPY_PYTHON)
      execute_process(COMMAND ${candidate} -c "import sys, mypy; print('%d.%d' % sys.version_info[:2])"
        OUTPUT_VARIABLE _gestalt_py_version OUTPUT_STRIP_TRAILING_WHITESPACE
        RESULT_VARIABLE _gestalt_py_rc ERROR_QUIET)
      if(_gestalt_py_rc EQUAL 0 AND _gestalt_py_version STREQUAL "${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}")
        set(GESTALT_MYPY_PYTHON "${candidate}")
      endif()
    endif()
  endforeach()
  if(NOT GESTALT_MYPY_PYTHON)
    message(WARNING "python_typing not registered: no Python ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR} "
                    "with mypy (Debian: python3-mypy)")
  else()
    file(GLOB _gestalt_python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.py)
    add_test(NAME python_typing
      COMMAND ${GESTALT_MYPY_PYTHON} -m mypy --check-untyped-defs --cache-dir ${CMAKE_BINARY_DIR}/mypy_cache
              ${_gestalt_python_examples})
    set_tests_properties(python_typing PROPERTIES ENVIRONMENT "MYPYPATH=${GESTALT_PYTHON_PATH}" TIMEOUT 300)
  endif()
  # FreeCAD conformance (tests/conformance/freecad_conformance.py): FreeCAD's exact B-rep volumes
  # against ours within the bound the tolerance implies. Skipped (exit 77) without freecadcmd.
  add_test(NAME freecad_conformance
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/conformance/freecad_conformance.py
            ${CMAKE_BINARY_DIR}/conformance/freecad)
  set_tests_properties(freecad_conformance PROPERTIES ENVIRONMENT "${_gestalt_python_env}"
                       SKIP_RETURN_CODE 77 TIMEOUT 600)
  # The main job in Python; needs no numpy, so it runs under the module's own interpreter.
  add_test(NAME python_example_wheel
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/wheel.py --spokes 16 --out ${CMAKE_BINARY_DIR}/out/python)
  set_tests_properties(python_example_wheel PROPERTIES
    ENVIRONMENT "${_gestalt_python_env}" PASS_REGULAR_EXPRESSION "closed      yes")
  # Curves and surfaces examples (need numpy: the pytest interpreter). The teapot comes from
  # GESTALT_SHARED_DATA_DIR: ../shared/data beside the source tree, else /work/shared/data.
  set(_gestalt_shared_default "${PROJECT_SOURCE_DIR}/../shared/data")
  if(NOT EXISTS "${_gestalt_shared_default}")
    set(_gestalt_shared_default "/work/shared/data")
  endif()
  set(GESTALT_SHARED_DATA_DIR "${_gestalt_shared_default}" CACHE PATH "Shared data directory (teapot.bpt)")
  if(GESTALT_PYTEST_PYTHON)
    foreach(example IN ITEMS vase spring subdivision_cage terrain_patch terrain_block lsystem_tree rounded_part rendering_gallery
                            fountain firework zk_tree scooter)
      add_test(NAME python_example_${example}
        COMMAND ${GESTALT_PYTEST_PYTHON} ${PROJECT_SOURCE_DIR}/examples/${example}.py --out ${CMAKE_BINARY_DIR}/out/python)
      set_tests_properties(python_example_${example} PROPERTIES ENVIRONMENT "${_gestalt_python_env}")
    endforeach()
    add_test(NAME python_example_teapot
      COMMAND ${GESTALT_PYTEST_PYTHON} ${PROJECT_SOURCE_DIR}/examples/teapot.py ${GESTALT_SHARED_DATA_DIR}/teapot.bpt
              --out ${CMAKE_BINARY_DIR}/out/python)
    set_tests_properties(python_example_teapot PROPERTIES ENVIRONMENT "${_gestalt_python_env}")
    # Every example's mesh drawn by `gestalt render` in every style, after the examples ran.
    set(_gestalt_examples example_wheel python_example_wheel python_example_teapot)
    foreach(example IN ITEMS vase spring subdivision_cage terrain_patch terrain_block lsystem_tree rounded_part rendering_gallery)
      list(APPEND _gestalt_examples python_example_${example})
    endforeach()
    set_tests_properties(${_gestalt_examples} PROPERTIES FIXTURES_SETUP examples_out)
    add_test(NAME render_examples
      COMMAND ${GESTALT_PYTEST_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tools/render_examples.py)
    set_tests_properties(render_examples PROPERTIES FIXTURES_REQUIRED examples_out
      ENVIRONMENT "${_gestalt_python_env};GESTALT_EXE=$<TARGET_FILE:gestalt>;GESTALT_EXAMPLES_OUT=${CMAKE_BINARY_DIR}/out")
  endif()
endif()
gestalt_gtest(test_primitives mesh/primitives_test.cpp mesh/openscad_primitives_test.cpp)
gestalt_gtest(test_render_vector
  render/vector_hlr_test.cpp
  render/vector_svg_test.cpp
  render/vector_painter_test.cpp
  render/vector_heightfield_test.cpp
  render/vector_zbuffer_test.cpp
)
gestalt_gtest(test_render_raster
  render/raster_camera_test.cpp
  render/raster_clip_test.cpp
  render/raster_zbuffer_test.cpp
  render/raster_shading_test.cpp
  render/raster_lines_test.cpp
  render/raster_raycast_test.cpp
  render/raster_color_test.cpp
  render/raster_shadow_test.cpp
  render/raster_transparency_test.cpp
  render/render_options_test.cpp
  render/particle_render_test.cpp
)
gestalt_gtest(test_csg
  csg/solid_test.cpp
  csg/csg_tree_test.cpp
  csg/determinism_test.cpp
  hard/csg_touching_test.cpp
  hard/csg_menger_test.cpp
  hard/csg_fuzz_test.cpp
  hard/csg_bad_input_test.cpp
  hard/csg_rounding_test.cpp
)
# The fast boolean engine (kernel/csg/fast), apart from test_csg's CGAL-heavy cases.
gestalt_gtest(test_csg_fast csg/polygon_triangulation_test.cpp csg/polygon_triangulation_fuzz_test.cpp csg/coplanar_simplify_test.cpp
              csg/fast_boolean_test.cpp)
target_link_libraries(test_csg_fast PRIVATE Gmp::gmpxx)  # fast_boolean_test: rational reference
gestalt_gtest(test_render_scene
  render/scene_view_test.cpp
  render/wheel_lines_test.cpp
  render/fused_spheres_lines_test.cpp
  render/csg_part_lines_test.cpp
  render/facet_retriangulation_test.cpp
)
gestalt_gtest(test_shape2d
  shape2d/shape2d_test.cpp
  shape2d/extrude_test.cpp
  shape2d/projection_test.cpp
)
gestalt_gtest(test_ops ops/minkowski_test.cpp)
gestalt_gtest(test_csg_reader io/csg_reader_test.cpp io/csg_leniency_test.cpp io/surface_test.cpp io/scad_input_test.cpp io/text_shape_test.cpp io/svg_import_test.cpp io/amf_test.cpp)
gestalt_gtest(test_snap mesh/snap_test.cpp hard/float32_export_test.cpp)
gestalt_gtest(test_svg_chromium io/svg_chromium_test.cpp)
gestalt_gtest(test_surface
  surface/patch_test.cpp
  surface/bpt_reader_test.cpp
  surface/revolve_test.cpp
  surface/revolve_crease_test.cpp
  surface/sweep_test.cpp
  surface/subdivision_test.cpp
  surface/subdivision_adaptive_test.cpp
  surface/limit_surface_test.cpp
  hard/surface_teapot_test.cpp
  hard/surface_revolve_test.cpp
  hard/surface_sweep_test.cpp
)
# OpenSCAD conformance (tests/conformance/): openscad's own output against our .csg reader.
find_program(GESTALT_OPENSCAD openscad)
if(GESTALT_OPENSCAD)
  add_test(NAME openscad_conformance
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/conformance/openscad_conformance.py
            $<TARGET_FILE:gestalt> ${CMAKE_BINARY_DIR}/conformance)
  set_tests_properties(openscad_conformance PROPERTIES TIMEOUT 1200)
  # The same examples as a user exports them: gestalt convert x.csg x.stl && gestalt check x.stl.
  add_test(NAME openscad_stl_check
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/conformance/openscad_stl_check.py
            $<TARGET_FILE:gestalt> ${CMAKE_BINARY_DIR}/conformance_stl)
  set_tests_properties(openscad_stl_check PROPERTIES TIMEOUT 1200)
endif()
