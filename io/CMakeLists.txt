add_library(gestalt_io STATIC
  mesh_io.cpp
  unit.cpp
  obj.cpp
  off.cpp
  ply.cpp
  ply_header.cpp
  stl.cpp
  draco.cpp
  gltf_read.cpp
  gltf_write.cpp
  internal/base64.cpp
  threemf_read.cpp
  threemf_write.cpp
  internal/zip.cpp
  internal/xml_scanner.cpp
  svg_writer.cpp
  png_writer.cpp
  render_file.cpp
  bpt_reader.cpp
  internal/byte_stream.cpp
  internal/text_scanner.cpp
  internal/csg_syntax.cpp
  internal/csg_polyhedron.cpp
  csg_reader.cpp
  csg_reader_ops.cpp
  surface.cpp
  dxf.cpp
  text_shape.cpp
  svg_import.cpp
  amf.cpp
  scad_input.cpp
  read_input.cpp
  file_error.cpp
  internal/whole_file.cpp
  internal/confined_path.cpp
  internal/polygons.cpp
)
add_library(gestalt::io ALIAS gestalt_io)
set_target_properties(gestalt_io PROPERTIES EXPORT_NAME io)
target_link_libraries(gestalt_io PUBLIC gestalt_kernel gestalt_render)
target_link_libraries(gestalt_io PRIVATE PNG::PNG ZLIB::ZLIB draco::draco Eigen3::Eigen Gestalt::fonts)
