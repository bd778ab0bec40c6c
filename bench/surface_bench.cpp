// Speed against error for surfaces: the teapot (32 Bézier patches, crack-free patch mesh), a
// torus by revolution, and a Catmull–Clark limit surface (cube cage), at tolerances 1e-1 … 1e-4.
// Columns: triangles, time (best of 3), the bound the tessellation reports, and the MEASURED
// deviation both ways: surface -> mesh from dense exact surface samples (PointDistances), mesh
// -> surface from sampled triangle points to the exact surface (torus: analytic distance) or to
// a reference mesh 10x finer (teapot, subdivision; the reference's own bound is added).
// Usage: bench_surface [teapot.bpt]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "io/bpt_reader.h"
#include "kernel/curve/conic.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/surface/patch_mesh.h"
#include "kernel/surface/revolve.h"
#include "kernel/surface/subdivision.h"

using namespace gestalt;

namespace {

template <class F>
double BestOf3(F&& f) {
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

std::vector<Vec3> TrianglePoints(const Mesh& m, int steps) {
  std::vector<Vec3> pts;
  for (const Triangle& t : m.triangles)
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) {
        const double a = double(i) / steps, b = double(j) / steps;
        pts.push_back((1 - a - b) * m.positions[t[0]] + a * m.positions[t[1]] + b * m.positions[t[2]]);
      }
  return pts;
}

double Max(const std::vector<double>& v) {
  double m = 0.0;
  for (double d : v) m = std::max(m, d);
  return m;
}

void Header(const char* title) {
  std::printf("\n%s\n%-9s %10s %10s %11s %13s %13s\n", title, "tolerance", "triangles", "time [s]", "bound", "surf->mesh", "mesh->surf");
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : std::string(GESTALT_SHARED_DATA) + "/teapot.bpt";
  if (!std::filesystem::exists(path)) path = "/work/shared/data/teapot.bpt";
  const double tols[] = {1e-1, 1e-2, 1e-3, 1e-4};
  if (std::filesystem::exists(path)) {
    const std::vector<BezierSurface> teapot = ReadBpt(path);
    Header("teapot (32 bicubic patches; OpenCASCADE 7.6: 0.01 -> 10,482 tris 0.17 s, 0.001 -> 92,594 tris 1.19 s, cracked seams)");
    std::vector<Vec3> surfacePts;
    for (const BezierSurface& p : teapot)
      for (int i = 0; i <= 60; ++i)
        for (int j = 0; j <= 60; ++j) surfacePts.push_back(p.Evaluate(i / 60.0, j / 60.0));
    for (double tol : tols) {
      PatchMeshResult r;
      const double t = BestOf3([&] { r = TessellatePatches(teapot, Tolerance::Chordal(tol)); });
      const double s2m = Max(PointDistances(surfacePts, r.tessellated.mesh));
      const PatchMeshResult ref = TessellatePatches(teapot, Tolerance::Chordal(tol / (tol < 1e-3 ? 4 : 10)));
      const double m2s = Max(PointDistances(TrianglePoints(r.tessellated.mesh, 2), ref.tessellated.mesh)) + ref.tessellated.chordalError;
      std::printf("%-9g %10zu %10.3f %11.3e %13.3e %13.3e\n", tol, r.tessellated.mesh.TriangleCount(), t,
                  r.tessellated.chordalError, s2m, m2s);
    }
  }
  {
    const double R = 2.0, a = 0.5;
    Header("torus by revolution (R = 2, r = 0.5; exact rational patches)");
    std::vector<Vec3> surfacePts;
    for (int i = 0; i < 400; ++i)
      for (int j = 0; j < 100; ++j) {
        const double u = 2 * M_PI * i / 400, v = 2 * M_PI * j / 100;
        surfacePts.emplace_back((R + a * std::cos(v)) * std::cos(u), (R + a * std::cos(v)) * std::sin(u), a * std::sin(v));
      }
    for (double tol : tols) {
      Tessellated r;
      const double t = BestOf3([&] { r = Revolve(Circle(Vec2(R, 0), a), {.tolerance = Tolerance::Chordal(tol)}); });
      double m2s = 0.0;
      for (const Vec3& p : TrianglePoints(r.mesh, 3)) m2s = std::max(m2s, std::abs(std::hypot(std::hypot(p.x(), p.y()) - R, p.z()) - a));
      std::printf("%-9g %10zu %10.3f %11.3e %13.3e %13.3e\n", tol, r.mesh.TriangleCount(), t, r.chordalError,
                  Max(PointDistances(surfacePts, r.mesh)), m2s);
    }
  }
  {
    PolygonMesh cube;
    for (int i = 0; i < 8; ++i) cube.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    cube.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    Header("Catmull-Clark limit surface of the unit cube (uniform level from the tolerance; bound sampled)");
    for (double tol : tols) {
      Tessellated r;
      const double t = BestOf3([&] { r = SubdivisionLimit(cube, Tolerance::Chordal(tol)); });
      const Tessellated ref = SubdivisionLimit(cube, Tolerance::Chordal(tol / 10));
      const double m2s = Max(PointDistances(TrianglePoints(r.mesh, 2), ref.mesh)) + ref.chordalError;
      const double s2m = Max(PointDistances(ref.mesh.positions, r.mesh));
      std::printf("%-9g %10zu %10.3f %11.3e %13.3e %13.3e\n", tol, r.mesh.TriangleCount(), t, r.chordalError, s2m, m2s);
    }
  }
  return 0;
}
