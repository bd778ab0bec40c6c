# gestalt_kernel: the modelling kernel. Third-party libraries are PRIVATE; only Eigen is
# PUBLIC, because Vec3 and friends are Eigen types. Sources are listed explicitly.
add_library(gestalt_kernel STATIC
  core/error.cpp
  core/tolerance.cpp
  core/transform.cpp
  core/transform_stack.cpp
  curve/arc_length.cpp
  curve/basis_matrix.cpp
  curve/bezier.cpp
  curve/bspline.cpp
  curve/closest_point.cpp
  curve/conic.cpp
  curve/draw.cpp
  curve/hermite.cpp
  curve/internal/gauss_legendre.cpp
  curve/interpolate.cpp
  curve/knot_vector.cpp
  curve/nurbs.cpp
  curve/piecewise_bezier.cpp
  curve/power_basis.cpp
  curve/uniform_bspline.cpp
  mesh/mesh.cpp
  mesh/weld.cpp
  mesh/primitives.cpp
  mesh/primitives_sphere.cpp
  mesh/openscad_primitives.cpp
  mesh/deviation.cpp
  mesh/internal/primitive_util.cpp
  mesh/measures.cpp
  mesh/validate.cpp
  mesh/info.cpp
  mesh/hausdorff.cpp
  mesh/internal/hausdorff_cells.cpp
  mesh/internal/triangle_bvh.cpp
  mesh/internal/topology.cpp
  csg/csg_tree.cpp
  csg/rounding_repair.cpp
  shape2d/shape2d.cpp
  shape2d/extrude.cpp
  surface/bezier_surface.cpp
  surface/bicubic_patch.cpp
  surface/nurbs_surface.cpp
  surface/patch_mesh.cpp
  surface/interpolate_surface.cpp
  surface/revolve.cpp
  surface/sweep.cpp
  surface/subdivision.cpp
  surface/limit_surface.cpp
  surface/internal/caps.cpp
  surface/internal/cell_measure.cpp
  surface/internal/path_bounds.cpp
  surface/internal/path_curvature.cpp
  surface/internal/rmf_turn.cpp
  surface/internal/limit_tree.cpp
  surface/internal/subdivision_adaptive.cpp
  surface/internal/subdivision_bound.cpp
  surface/internal/subdivision_refined.cpp
  surface/internal/triangle_bezier.cpp
  procedural/terrain.cpp
  procedural/internal/terrain_block.cpp
  procedural/lsystem.cpp
  procedural/turtle.cpp
  scene/shape.cpp
  scene/scene.cpp
  volume/octree.cpp
  volume/octree_ops.cpp
  volume/voxel_grid.cpp
  volume/voxel_mesh.cpp
)
target_include_directories(gestalt_kernel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gestalt_kernel PRIVATE OpenSubdiv::osdCPU)  # kernel/surface/subdivision.cpp and internal/subdivision_*.cpp only
target_link_libraries(gestalt_kernel
  PUBLIC Eigen3::Eigen
  PRIVATE TBB::tbb Polyclipping::polyclipping)

# The translation units that include CGAL (50-80 s each to compile here) form their own
# library, so nothing else pays for CGAL's headers. Linked PRIVATE into the kernel.
add_library(gestalt_kernel_cgal STATIC
  mesh/internal/self_intersections.cpp
  csg/solid.cpp
  csg/exact_transform.cpp
  csg/boolean.cpp
  csg/coplanar_merge.cpp
  csg/hull.cpp
  shape2d/triangulate.cpp
  csg/rounding.cpp
  csg/regularize.cpp
  csg/sheets.cpp
  csg/touching_boolean.cpp
  volume/internal/solid_classifier.cpp
)
target_link_libraries(gestalt_kernel_cgal PRIVATE gestalt_kernel CGAL::CGAL TBB::tbb)
target_link_libraries(gestalt_kernel PRIVATE gestalt_kernel_cgal)

# OpenVDB (25-37 s per translation unit here) in one file of its own library, like CGAL above.
add_library(gestalt_kernel_vdb STATIC volume/level_set.cpp)
target_link_libraries(gestalt_kernel_vdb PRIVATE gestalt_kernel OpenVDB::openvdb)
target_link_libraries(gestalt_kernel PRIVATE gestalt_kernel_vdb)
