# Benchmarks: executables that print tables (docs/BENCHMARKS.md quotes them with their commands).
add_executable(bench_hausdorff hausdorff_bench.cpp)
target_link_libraries(bench_hausdorff PRIVATE gestalt_kernel CGAL::CGAL TBB::tbb)
# CGAL's parallel code paths (Parallel_if_available_tag) need this; CGAL::CGAL alone is serial.
target_compile_definitions(bench_hausdorff PRIVATE CGAL_LINKED_WITH_TBB)
add_executable(bench_sphere sphere_bench.cpp)
target_link_libraries(bench_sphere PRIVATE gestalt_kernel)
# Mesh file throughput and peak memory, gestalt against OpenMesh's IO (io/README.md).
add_executable(bench_mesh_io mesh_io_bench.cpp)
target_link_libraries(bench_mesh_io PRIVATE gestalt_io OpenMeshCore)
add_executable(bench_mesh_formats mesh_formats_bench.cpp)
target_link_libraries(bench_mesh_formats PRIVATE gestalt_io)
add_executable(bench_render_raster render_raster_bench.cpp)
target_link_libraries(bench_render_raster PRIVATE gestalt_render gestalt_kernel)
add_executable(bench_render_hlr render_hlr_bench.cpp)
target_link_libraries(bench_render_hlr PRIVATE gestalt_kernel gestalt_render gestalt_io)
target_compile_definitions(bench_render_hlr PRIVATE GESTALT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
# CSG benchmark: the issue's cases with triangle counts, optionally against openscad (--openscad).
add_executable(bench_csg csg_bench.cpp)
target_link_libraries(bench_csg PRIVATE gestalt_kernel)
add_executable(bench_render_painter render_painter_bench.cpp)
target_link_libraries(bench_render_painter PRIVATE gestalt_kernel gestalt_render gestalt_io)
# Surfaces: speed against error for the teapot, a torus by revolution and a Catmull-Clark limit.
add_executable(bench_surface surface_bench.cpp)
target_link_libraries(bench_surface PRIVATE gestalt_io gestalt_kernel)
target_compile_definitions(bench_surface PRIVATE GESTALT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
# Curve evaluators per second; the sphere by revolution beside the sphere primitive.
add_executable(bench_curve_eval curve_eval_bench.cpp)
target_link_libraries(bench_curve_eval PRIVATE gestalt_kernel)
# Procedural models: terrain triangles / time / bound against tolerance; L-system speed.
add_executable(bench_procedural procedural_bench.cpp)
target_link_libraries(bench_procedural PRIVATE gestalt_kernel)
# Volumes: octree per depth (nodes, bounds, time), level-set round trip and offsets per voxel size.
add_executable(bench_volume volume_bench.cpp)
target_link_libraries(bench_volume PRIVATE gestalt_kernel)
# Polygon triangulation of the fast boolean engine: triangles per second per loop size.
add_executable(bench_polygon_triangulation polygon_triangulation_bench.cpp)
target_link_libraries(bench_polygon_triangulation PRIVATE gestalt_kernel)
# Coplanar simplification (kernel/csg/fast/coplanar_simplify.h): time against size.
add_executable(bench_coplanar_simplify coplanar_simplify_bench.cpp)
target_link_libraries(bench_coplanar_simplify PRIVATE gestalt_kernel)
# Particle systems: particle-steps per second at 10k and 1M particles; RK4 error per step size.
add_executable(bench_particles particles_bench.cpp)
target_link_libraries(bench_particles PRIVATE gestalt_kernel)
# Mesh level of detail: triangles against the proven Hausdorff bound (kernel/mesh/simplify.h).
add_executable(bench_simplify simplify_bench.cpp)
target_link_libraries(bench_simplify PRIVATE gestalt_io gestalt_kernel)
target_compile_definitions(bench_simplify PRIVATE GESTALT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
