# gestalt_kernel (gestalt::kernel when installed): the modelling kernel. Third-party libraries
# are PRIVATE; only Eigen is PUBLIC, because Vec3 and friends are Eigen types. Sources are
# listed explicitly.
add_library(gestalt_kernel STATIC
  core/error.cpp
  core/exact_predicates.cpp
  core/progress.cpp
  core/limits.cpp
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
  mesh/crease_normals.cpp
  mesh/primitives.cpp
  mesh/primitives_sphere.cpp
  mesh/tessellated_transform.cpp
  mesh/openscad_primitives.cpp
  mesh/deviation.cpp
  mesh/internal/primitive_util.cpp
  mesh/measures.cpp
  mesh/validate.cpp
  mesh/info.cpp
  mesh/hausdorff.cpp
  mesh/simplify.cpp
  mesh/internal/hausdorff_cells.cpp
  mesh/internal/triangle_bvh.cpp
  mesh/internal/topology.cpp
  mesh/internal/rounding_repair.cpp
  mesh/snap.cpp
  csg/boolean_dispatch.cpp
  csg/canonical_order.cpp
  csg/csg_tree.cpp
  csg/fast/box_tree.cpp
  csg/fast/ear_clip.cpp
  csg/fast/fast_boolean.cpp
  csg/fast/fast_repair.cpp
  csg/fast/hole_bridge.cpp
  csg/fast/loop_normalize.cpp
  csg/fast/node_grid.cpp
  csg/fast/orient2d.cpp
  csg/fast/polygon_triangulation.cpp
  csg/fast/coplanar_simplify.cpp
  csg/fast/predicates.cpp
  shape2d/shape2d.cpp
  shape2d/extrude.cpp
  shape2d/projection.cpp
  ops/minkowski.cpp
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
  procedural/parametric_lsystem.cpp
  procedural/internal/lsystem_expr.cpp
  procedural/lsystem_interpretation.cpp
  procedural/particles.cpp
  procedural/particle_collider.cpp
  procedural/particle_geometry.cpp
  procedural/internal/particle_emit.cpp
  scene/shape.cpp
  scene/scene.cpp
  volume/octree.cpp
  volume/octree_ops.cpp
  volume/voxel_grid.cpp
  volume/voxel_mesh.cpp
)
add_library(gestalt::kernel ALIAS gestalt_kernel)
set_target_properties(gestalt_kernel PROPERTIES EXPORT_NAME kernel)
target_include_directories(gestalt_kernel PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${GESTALT_INSTALL_INCLUDEDIR}>)
target_compile_features(gestalt_kernel PUBLIC cxx_std_20)
target_link_libraries(gestalt_kernel PRIVATE OpenSubdiv::osdCPU)  # kernel/surface/subdivision.cpp and internal/subdivision_*.cpp only
target_link_libraries(gestalt_kernel
  PUBLIC Eigen3::Eigen
  # GMP: the rare exact paths of csg/fast/orient2d.cpp and predicates.cpp; OpenMesh: mesh/simplify.cpp only
  PRIVATE TBB::tbb Polyclipping::polyclipping Gmp::gmpxx OpenMeshCore OpenMeshTools)

# The translation units that include CGAL (50-80 s each to compile here) are an OBJECT library
# of their own, so nothing else pays for CGAL's headers or its -frounding-math. Their objects
# are part of gestalt_kernel (one archive: no link cycle between installed libraries); the
# kernel takes only CGAL's link libraries (gmp, mpfr), not its compile options.
add_library(gestalt_kernel_cgal OBJECT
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
target_include_directories(gestalt_kernel_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(gestalt_kernel_cgal PRIVATE Eigen3::Eigen CGAL::CGAL TBB::tbb)
target_sources(gestalt_kernel PRIVATE $<TARGET_OBJECTS:gestalt_kernel_cgal>)
target_link_libraries(gestalt_kernel PRIVATE $<LINK_ONLY:CGAL::CGAL>)

# OpenVDB (25-37 s per translation unit here) in one file of its own OBJECT library, like CGAL.
add_library(gestalt_kernel_vdb OBJECT volume/level_set.cpp)
target_include_directories(gestalt_kernel_vdb PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(gestalt_kernel_vdb PRIVATE Eigen3::Eigen OpenVDB::openvdb)
target_sources(gestalt_kernel PRIVATE $<TARGET_OBJECTS:gestalt_kernel_vdb>)
target_link_libraries(gestalt_kernel PRIVATE $<LINK_ONLY:OpenVDB::openvdb>)
