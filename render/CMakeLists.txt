add_library(gestalt_render STATIC
  camera.cpp
  clip.cpp
  framing.cpp
  image.cpp
  raster_lines.cpp
  shading.cpp
  view_tolerance.cpp
  zbuffer.cpp
)
target_link_libraries(gestalt_render PUBLIC gestalt_kernel)
