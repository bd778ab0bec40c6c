# The Python module `gestalt` (pybind11), built as the package folder <build>/python/gestalt/:
# the extension is the package's __init__ (__init__.cpython-*.so), beside its typing stub
# __init__.pyi and py.typed (PEP 561), so PYTHONPATH=<build>/python imports it as installed.
# LTO is off for the whole project (CMAKE_INTERPROCEDURAL_OPTIMIZATION), so pybind11 adds none.
pybind11_add_module(gestalt_python
  module.cpp
  bind_core.cpp
  bind_mesh.cpp
  bind_primitives.cpp
  bind_analysis.cpp
  bind_io.cpp
  bind_render.cpp
  bind_scene.cpp
  bind_csg.cpp
  bind_curve.cpp
  bind_surface.cpp
  bind_cubic.cpp
  bind_procedural.cpp
  bind_particles.cpp
  bind_grammars.cpp
  bind_simplify.cpp
  bind_volume.cpp
  bind_compose.cpp
  bind_pickle.cpp
  bind_display.cpp
  bind_repr.cpp
  bind_progress.cpp
)
set(GESTALT_PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)  # what PYTHONPATH names
set(_package_dir ${CMAKE_CURRENT_BINARY_DIR}/gestalt)
set_target_properties(gestalt_python PROPERTIES OUTPUT_NAME __init__ LIBRARY_OUTPUT_DIRECTORY ${_package_dir})
target_link_libraries(gestalt_python PRIVATE gestalt_kernel gestalt_io gestalt_render)

# The package's pure-Python modules, copied beside the extension (CMake copies again when they change).
set(GESTALT_PYTHON_MODULES batch.py)
foreach(_module IN LISTS GESTALT_PYTHON_MODULES)
  configure_file(gestalt/${_module} ${_package_dir}/${_module} COPYONLY)
endforeach()

# The typing stub after each link, read from the signatures in the module's docstrings by its
# own interpreter (python/make_stubs.py; tests/CMakeLists.txt checks it with mypy).
add_custom_command(TARGET gestalt_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1
          ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py ${_package_dir}
  COMMENT "Typing stub python/gestalt/__init__.pyi and py.typed"
  VERBATIM)

# The API reference from the docstrings (pydoc): <build>/docs/api/gestalt.html and gestalt.batch.html.
add_custom_target(api_reference
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1
          ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/docs/api_reference.py ${CMAKE_BINARY_DIR}/docs/api
  DEPENDS gestalt_python
  COMMENT "API reference from the docstrings: docs/api/gestalt.html"
  VERBATIM)

# cmake --install: into <prefix>/<GESTALT_PYTHON_INSTALL_DIR>/gestalt, except that a prefix
# which is a virtual environment (it has pyvenv.cfg) gets its own lib/pythonX.Y/site-packages.
# The default, lib/python3.11/dist-packages for Debian's python3, is on its sys.path under both
# /usr/local (the default prefix) and /usr; other Pythons look in site-packages.
if(GESTALT_INSTALL)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import sys; print(any(p.endswith('dist-packages') for p in sys.path))"
    OUTPUT_VARIABLE _debian OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(_site "site-packages")
  if(_debian STREQUAL "True")
    set(_site "dist-packages")
  endif()
  set(GESTALT_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${_site}"
      CACHE STRING "Where cmake --install puts the Python package gestalt, relative to the prefix")
  set(_venv_site "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages")
  install(CODE "
    set(GESTALT_PYTHON_SITE \"${GESTALT_PYTHON_INSTALL_DIR}\")
    if(EXISTS \"\${CMAKE_INSTALL_PREFIX}/pyvenv.cfg\")
      set(GESTALT_PYTHON_SITE \"${_venv_site}\")
    endif()" COMPONENT python)
  install(TARGETS gestalt_python LIBRARY DESTINATION "\${GESTALT_PYTHON_SITE}/gestalt" COMPONENT python)
  list(TRANSFORM GESTALT_PYTHON_MODULES PREPEND ${_package_dir}/ OUTPUT_VARIABLE _modules)
  install(FILES ${_package_dir}/__init__.pyi ${_package_dir}/py.typed ${_modules}
          DESTINATION "\${GESTALT_PYTHON_SITE}/gestalt" COMPONENT python)
endif()
