// Speed against error for surfaces: the teapot (32 Bézier patches, crack-free patch mesh), a
// torus by revolution, the vase of examples/vase.py (revolution with a pole and a capped rim,
// with the default 30° angle limit), and a Catmull–Clark limit surface (cube cage), at tolerances 1e-1 … 1e-5
// (1e-6 would need ~70M teapot / ~32M torus triangles: beyond kMaxPrimitiveTriangles resp. the
// memory of a shared machine; the subdivision surface stops at 1e-4, see there).
// Columns: triangles, time (best of 3; of 1 below 1e-4), the bound the tessellation reports, and
// the MEASURED deviation both ways: surface -> mesh from dense exact surface samples
// (PointDistances); mesh -> surface from points on every triangle (edge midpoints, centroid;
// torus: a 3 x 3 barycentric grid) to the exact surface: torus analytically, vase in the
// meridian plane (closest point on the profile or the rim's cap), teapot by Newton from the point's
// parameters in its cell to a surface point (an upper estimate of the distance: the distance to
// one surface point), subdivision by MeasureLimitMesh (exact limit points 2 levels finer than
// the mesh's triangle count's uniform level, 1 at 1e-4, and the mesh points' distance to them
// joined into triangles).
// Usage: bench_surface [teapot.bpt] [--subdivision-only | --finest]
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/bpt_reader.h"
#include "kernel/curve/closest_point.h"
#include "kernel/curve/conic.h"
#include "kernel/curve/interpolate.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/surface/patch_mesh.h"
#include "kernel/surface/revolve.h"
#include "kernel/core/error.h"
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

// Largest distance from points on the mesh's triangles to the patches: each cell's two triangles
// are rebuilt as TessellatePatches makes them (the shorter diagonal; checked against the mesh),
// each sample's parameters are the barycentric mix of its corners', and Gauss–Newton (damped,
// clamped to the cell's patch) moves them to the foot point; the smallest distance seen counts.
double MeshToPatches(const std::vector<BezierSurface>& patches, const PatchMeshResult& r) {
  const Mesh& m = r.tessellated.mesh;
  std::size_t next = 0;  // the next mesh triangle, in TessellatePatches' order
  double worst = 0.0;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const std::vector<double>&u = r.grids[p].u, &v = r.grids[p].v;
    const std::vector<std::uint32_t>& ids = r.gridVertices[p];
    const std::size_t nv = v.size();
    for (std::size_t i = 0; i + 1 < u.size(); ++i) {
      for (std::size_t j = 0; j + 1 < nv; ++j) {
        const std::uint32_t a = ids[i * nv + j], b = ids[(i + 1) * nv + j], c = ids[(i + 1) * nv + j + 1], d = ids[i * nv + j + 1];
        const Vec2 pa(u[i], v[j]), pb(u[i + 1], v[j]), pc(u[i + 1], v[j + 1]), pd(u[i], v[j + 1]);
        struct Tri { std::uint32_t k[3]; Vec2 q[3]; };
        Tri t[2];
        if ((m.positions[a] - m.positions[c]).squaredNorm() <= (m.positions[b] - m.positions[d]).squaredNorm()) {
          t[0] = {{a, b, c}, {pa, pb, pc}};
          t[1] = {{a, c, d}, {pa, pc, pd}};
        } else {
          t[0] = {{a, b, d}, {pa, pb, pd}};
          t[1] = {{b, c, d}, {pb, pc, pd}};
        }
        for (const Tri& tri : t) {
          if (tri.k[0] == tri.k[1] || tri.k[1] == tri.k[2] || tri.k[0] == tri.k[2]) continue;
          const Triangle& mt = m.triangles.at(next++);
          if (mt[0] != tri.k[0] || mt[1] != tri.k[1] || mt[2] != tri.k[2]) {
            std::fprintf(stderr, "MeshToPatches: triangle order differs from TessellatePatches\n");
            std::exit(1);
          }
          // The corners are surface points; the edge midpoints and the centroid are where a
          // triangle is farthest from a smooth surface.
          static const double kBary[4][3] = {{.5, .5, 0}, {0, .5, .5}, {.5, 0, .5}, {1. / 3, 1. / 3, 1. / 3}};
          for (const auto& w : kBary) {
            const Vec3 x = w[0] * m.positions[tri.k[0]] + w[1] * m.positions[tri.k[1]] + w[2] * m.positions[tri.k[2]];
            Vec2 q = w[0] * tri.q[0] + w[1] * tri.q[1] + w[2] * tri.q[2];
            double best = 1e300;
            for (int it = 0; it < 6; ++it) {
              Vec3 point, du, dv;
              patches[p].FirstDerivatives(q.x(), q.y(), point, du, dv);
              const Vec3 e = point - x;
              best = std::min(best, e.norm());
              Eigen::Matrix2d h;
              h << du.dot(du), du.dot(dv), du.dot(dv), dv.dot(dv);
              h += 1e-12 * (h.trace() + 1e-300) * Eigen::Matrix2d::Identity();
              const Vec2 step = h.ldlt().solve(Vec2(du.dot(e), dv.dot(e)));
              q = (q - step).cwiseMax(0.0).cwiseMin(1.0);
              if (step.norm() < 1e-13) break;
            }
            worst = std::max(worst, best);
          }
        }
      }
    }
  }
  if (next != m.triangles.size()) {
    std::fprintf(stderr, "MeshToPatches: %zu of %zu triangles rebuilt\n", next, m.triangles.size());
    std::exit(1);
  }
  return worst;
}

void Header(const char* title) {
  std::printf("\n%s\n%-9s %10s %10s %11s %13s %13s\n", title, "tolerance", "triangles", "time [s]", "bound", "surf->mesh", "mesh->surf");
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : std::string(GESTALT_SHARED_DATA) + "/teapot.bpt";
  if (!std::filesystem::exists(path)) path = "/work/shared/data/teapot.bpt";
  // --finest: only 1e-6 (the teapot's bound only: its ~83M triangles are above the default
  // kMaxPrimitiveTriangles, raised for it here).
  const bool finest = argc > 2 && std::string(argv[2]) == "--finest";
  const std::vector<double> tols = finest ? std::vector<double>{1e-6} : std::vector<double>{1e-1, 1e-2, 1e-3, 1e-4, 1e-5};
  auto timed = [](double tol, auto&& f) {
    if (tol >= 1e-4) return BestOf3(f);
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const bool all = !(argc > 2 && std::string(argv[2]) == "--subdivision-only");
  if (finest && std::filesystem::exists(path)) {
    // The teapot at 1e-6: above the default kMaxPrimitiveTriangles (2^26), so the limit is raised
    // to 2^27 here and the bound only is printed; on this machine it was refused even so (more
    // than 2^27 triangles, 16 GB after 16 min), so the row reports the refusal.
    const std::vector<BezierSurface> teapot = ReadBpt(path);
    Header("teapot (32 bicubic patches; bound only at 1e-6)");
    PatchMeshResult r;
    try {
      const double t = timed(1e-6, [&] { r = TessellatePatches(teapot, Tolerance::Chordal(1e-6), {.maxTriangles = std::size_t{1} << 27}); });
      std::printf("%-9g %10zu %10.3f %11.3e %13s %13s\n", 1e-6, r.tessellated.mesh.TriangleCount(), t, r.tessellated.chordalError, "-", "-");
    } catch (const GeometryError& e) {
      std::printf("1e-06     refused: %s\n", e.what());  // measured: after 16 min and 16 GB, > 2^27 triangles
    }
    std::fflush(stdout);
  }
  if (all && !finest && std::filesystem::exists(path)) {
    const std::vector<BezierSurface> teapot = ReadBpt(path);
    Header("teapot (32 bicubic patches; OpenCASCADE 7.6: 0.01 -> 10,482 tris 0.17 s, 0.001 -> 92,594 tris 1.19 s, cracked seams)");
    std::vector<Vec3> surfacePts;
    for (const BezierSurface& p : teapot)
      for (int i = 0; i <= 60; ++i)
        for (int j = 0; j <= 60; ++j) surfacePts.push_back(p.Evaluate(i / 60.0, j / 60.0));
    for (double tol : tols) {
      PatchMeshResult r;
      const double t = timed(tol, [&] { r = TessellatePatches(teapot, Tolerance::Chordal(tol)); });
      const double s2m = Max(PointDistances(surfacePts, r.tessellated.mesh));
      const double m2s = MeshToPatches(teapot, r);
      std::printf("%-9g %10zu %10.3f %11.3e %13.3e %13.3e\n", tol, r.tessellated.mesh.TriangleCount(), t,
                  r.tessellated.chordalError, s2m, m2s);
    }
  }
  if (all) {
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
      const double t = timed(tol, [&] { r = Revolve(Circle(Vec2(R, 0), a), {.tolerance = Tolerance::Chordal(tol)}); });
      double m2s = 0.0;
      for (const Vec3& p : TrianglePoints(r.mesh, 3)) m2s = std::max(m2s, std::abs(std::hypot(std::hypot(p.x(), p.y()) - R, p.z()) - a));
      std::printf("%-9g %10zu %10.3f %11.3e %13.3e %13.3e\n", tol, r.mesh.TriangleCount(), t, r.chordalError,
                  Max(PointDistances(surfacePts, r.mesh)), m2s);
    }
  }
  if (all) {
    // examples/vase.py: the natural C2 spline through these (r, z) points, revolved, the rim capped.
    const std::vector<Vec2> pts = {Vec2(0.0, 0.0), Vec2(0.6, 0.0), Vec2(1.0, 0.3), Vec2(1.2, 1.0),
                                   Vec2(0.7, 2.0), Vec2(0.45, 2.6), Vec2(0.65, 3.0)};
    const Nurbs<2> profile = Nurbs<2>::FromBSpline(InterpolateCubicSpline(pts).ToBSpline());
    const auto [u0, u1] = profile.Domain();
    const Vec2 rim = profile.Evaluate(u1);
    Header("vase (examples/vase.py: spline profile from a pole to a capped rim; default 30 deg angle limit)");
    std::vector<Vec3> surfacePts;
    for (int i = 0; i <= 300; ++i) {
      const Vec2 rz = profile.Evaluate(u0 + (u1 - u0) * i / 300.0);
      for (int k = 0; k < 200; ++k) {
        const double phi = 2 * M_PI * (k + 0.5 * (i % 2)) / 200;
        surfacePts.emplace_back(rz.x() * std::cos(phi), rz.x() * std::sin(phi), rz.y());
      }
    }
    for (int i = 0; i <= 40; ++i)  // the cap
      for (int k = 0; k < 40; ++k) {
        const double r = rim.x() * i / 40.0, phi = 2 * M_PI * k / 40;
        surfacePts.emplace_back(r * std::cos(phi), r * std::sin(phi), rim.y());
      }
    for (double tol : tols) {
      Tessellated r;
      const double t = timed(tol, [&] { r = Revolve(profile, {.tolerance = {.chordal = tol}}); });
      // Mesh -> surface: edge midpoints and centroids of every triangle (of every k-th above
      // 200,000 triangles, k fixed by the count) to the profile or the cap, in the meridian plane.
      const std::size_t stride = std::max<std::size_t>(1, r.mesh.TriangleCount() / 200000);
      double m2s = 0.0;
      for (std::size_t f = 0; f < r.mesh.TriangleCount(); f += stride) {
        const Triangle& tri = r.mesh.triangles[f];
        const Vec3 &a = r.mesh.positions[tri[0]], &b = r.mesh.positions[tri[1]], &c = r.mesh.positions[tri[2]];
        for (const Vec3& x : {Vec3((a + b) / 2), Vec3((b + c) / 2), Vec3((c + a) / 2), Vec3((a + b + c) / 3)}) {
          const Vec2 q(std::hypot(x.x(), x.y()), x.z());
          const double cap = (q - Vec2(std::min(q.x(), rim.x()), rim.y())).norm();
          m2s = std::max(m2s, std::min(ClosestPoint(profile, q).distance, cap));
        }
      }
      std::printf("%-9g %10zu %10.3f %11.3e %13.3e %13.3e\n", tol, r.mesh.TriangleCount(), t, r.chordalError,
                  Max(PointDistances(surfacePts, r.mesh)), m2s);
    }
  }
  {
    PolygonMesh cube;
    for (int i = 0; i < 8; ++i) cube.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    cube.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    // Measured down to 1e-4 (its reference level 9, 3.1M triangles); at 1e-5 the bound only
    // (the reference would need level 11, beyond this machine's memory).
    Header("Catmull-Clark limit surface of the unit cube (adaptive cells; bound proven)");
    for (double tol : tols) {
      Tessellated r;
      const double t = timed(tol, [&] { r = SubdivisionLimit(cube, Tolerance::Chordal(tol)); });
      if (tol < 1e-4) {
        std::printf("%-9g %10zu %10.3f %11.3e %13s %13s\n", tol, r.mesh.TriangleCount(), t, r.chordalError, "-", "-");
        continue;
      }
      // The reference: the level whose uniform mesh (12 · 4^L triangles) has at least the
      // mesh's count, 2 levels finer (1 at 1e-4).
      int level = 0;
      while ((std::size_t{12} << (2 * level)) < r.mesh.TriangleCount()) ++level;
      const int reference = level + (tol < 1e-3 ? 1 : 2);
      const LimitDeviation d = MeasureLimitMesh(cube, r.mesh, reference);
      std::printf("%-9g %10zu %10.3f %11.3e %13.3e %13.3e\n  (reference level %d, measured/bound %.2f)\n", tol, r.mesh.TriangleCount(), t,
                  r.chordalError, d.surfaceToMesh, d.meshToSurface, reference,
                  std::max(d.surfaceToMesh, d.meshToSurface) / r.chordalError);
    }
  }
  return 0;
}
