add_library(gestalt_render STATIC
  camera.cpp
)
target_link_libraries(gestalt_render PUBLIC gestalt_kernel)
