add_library(gestalt_render STATIC
  camera.cpp
  edges.cpp
  hidden_line.cpp
  painter.cpp
  heightfield.cpp
  internal/mesh_view.cpp
  internal/exact_geometry.cpp
  clip.cpp
  framing.cpp
  image.cpp
  raster_lines.cpp
  shading.cpp
  view_tolerance.cpp
  zbuffer.cpp
  bvh.cpp
  raycast.cpp
  color_model.cpp
  shadow_map.cpp
  scene_render.cpp
  line_strokes.cpp
  render_options.cpp
  render_view.cpp
  particle_render.cpp
)
add_library(gestalt::render ALIAS gestalt_render)
set_target_properties(gestalt_render PROPERTIES EXPORT_NAME render)
target_link_libraries(gestalt_render PUBLIC gestalt_kernel)
# Only internal/exact_geometry.cpp includes CGAL (the vector renderer's exact predicates).
target_link_libraries(gestalt_render PRIVATE CGAL::CGAL)
