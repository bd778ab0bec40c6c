add_library(gestalt_io STATIC
  mesh_io.cpp
)
target_link_libraries(gestalt_io PUBLIC gestalt_kernel gestalt_render)
