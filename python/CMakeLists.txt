# The Python module `gestalt` (pybind11). Import it with PYTHONPATH=<build>/python.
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
  bind_volume.cpp
)
set_target_properties(gestalt_python PROPERTIES OUTPUT_NAME gestalt)
target_link_libraries(gestalt_python PRIVATE gestalt_kernel gestalt_io gestalt_render)
