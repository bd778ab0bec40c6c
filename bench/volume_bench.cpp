// Volumes (kernel/volume): octree build time and node count per depth with the volume bounds,
// against the analytic volume; level-set round trip (mesh -> level set -> mesh) time and
// deviation from the exact sphere per voxel size, and the offset sphere. Run:
// build/bench/bench_volume
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "kernel/csg/solid.h"
#include "kernel/mesh/deviation.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/volume/level_set.h"
#include "kernel/volume/octree.h"
#include "kernel/volume/voxel_mesh.h"

using namespace gestalt;

namespace {

constexpr double kPi = std::numbers::pi;

double Ms(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void OctreeTable(const char* name, const Mesh& mesh, const Cube& cube, double exact) {
  Solid solid;
  const double checkMs = Ms([&] { solid = Solid(mesh); });
  std::printf("%s (%zu triangles, checked as a Solid in %.0f ms), exact volume %.6f\n", name, mesh.TriangleCount(),
              checkMs, exact);
  std::printf("%5s %10s %9s %9s %10s %10s %10s %9s %9s\n", "depth", "nodes", "full", "partial", "inner", "outer",
              "gap/exact", "build ms", "mesh ms");
  for (int depth = 2; depth <= 8; ++depth) {
    Octree t(cube, 0);
    const double ms = Ms([&] { t = Octree::FromSolid(solid, cube, depth); });
    Mesh full;
    const double meshMs = Ms([&] { full = FullRegionMesh(t); });
    const VolumeBounds b = t.Volume();
    std::printf("%5d %10zu %9zu %9zu %10.6f %10.6f %10.4f %9.1f %9.1f\n", depth, t.NodeCount(), t.LeafCount(OctreeState::kFull),
                t.LeafCount(OctreeState::kPartial), b.inner, b.outer, (b.outer - b.inner) / exact, ms, meshMs);
  }
}

}  // namespace

int main() {
  const Tessellated sphere = Sphere(0.8, Tolerance::Chordal(1e-4));
  OctreeTable("Octree: sphere r = 0.8 in [-1, 1]^3", sphere.mesh, {{-1, -1, -1}, 2.0}, 4.0 / 3.0 * kPi * std::pow(0.8, 3));
  const Tessellated torus = Torus(0.6, 0.25, Tolerance::Chordal(1e-4));
  OctreeTable("\nOctree: torus R = 0.6, r = 0.25 in [-1, 1]^3", torus.mesh, {{-1, -1, -1}, 2.0}, 2 * kPi * kPi * 0.6 * 0.25 * 0.25);

  const Tessellated unitMesh = Sphere(1.0, Tolerance::Chordal(1e-5));
  const Solid unit(unitMesh.mesh);
  std::printf("\nLevel set round trip: unit sphere (%zu triangles, within 1e-5; from the Solid, so the check is not\n"
              "timed), adaptivity 0\n", unit.TriangleCount());
  std::printf("%7s %10s %10s %9s %9s %10s %11s %10s %10s %10s\n", "voxel", "to LS ms", "to mesh ms", "voxels", "triangles",
              "hausdorff", "/ voxel^2", "volume err", "area err", "reported");
  for (double h : {0.2, 0.1, 0.05, 0.025, 0.0125}) {
    LevelSet s;
    LevelSetMesh out;
    const double toLs = Ms([&] { s = LevelSet::FromSolid(unit, {.voxelSize = h}); });
    const double toMesh = Ms([&] { out = s.ToMesh(); });
    const double d = SphereHausdorff(out.mesh, Vec3::Zero(), 1.0);
    std::printf("%7.4f %10.1f %10.1f %9zu %9zu %10.2e %11.3f %10.2e %10.2e %10.2e\n", h, toLs, toMesh, s.ActiveVoxelCount(),
                out.mesh.TriangleCount(), d, d / (h * h), SignedVolume(out.mesh) / (4.0 / 3.0 * kPi) - 1.0,
                Area(out.mesh) / (4.0 * kPi) - 1.0, out.levelSetDeviation);
  }
  std::printf("\nOffset of the unit sphere (voxel 0.05): deviation from the sphere of radius 1 + d\n");
  std::printf("%7s %10s %10s %10s\n", "d", "offset ms", "hausdorff", "/ voxel^2");
  const LevelSet s = LevelSet::FromSolid(unit, {.voxelSize = 0.05});
  for (double d : {-0.5, -0.25, 0.25, 0.5, 1.0}) {
    LevelSet o;
    const double ms = Ms([&] { o = s.Offset(d); });
    const double dev = SphereHausdorff(o.ToMesh().mesh, Vec3::Zero(), 1.0 + d);
    std::printf("%7.2f %10.1f %10.2e %10.3f\n", d, ms, dev, dev / (0.05 * 0.05));
  }
  return 0;
}
