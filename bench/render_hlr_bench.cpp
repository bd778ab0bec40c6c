// Hidden-line removal time against triangle count (sphere, torus, the Utah teapot and a CSG
// part, sphere - 3 cylinders, at ~10k, 100k, 1M triangles), with the growth exponent between
// sizes (1 = linear, 2 = quadratic) and the SVG size.
// Run: build/bench/bench_render_hlr [--max 1000000] [--teapot teapot.bpt]
// --fit: the growth exponent fitted (least squares on log time against log triangles) over
// 100k, 200k, 400k, 700k and 1M triangles, serial (threads = 1), timed in thread CPU time so
// other processes on the machine change it less than wall time; the edge phase (view,
// facets, classification: FeatureEdges) is timed apart from the whole. --warm: freed memory
// stays in the heap (mallopt), so the best of --runs measures the algorithm and not the page
// faults of fresh memory: glibc maps blocks above its dynamic threshold (at most 32 MB) anew
// for every call, so at 1M triangles each run faults in ~100 MB while at 100k the heap is
// reused, which alone bends the growth exponent up (expensive in a virtual machine).
#include <algorithm>
#include <chrono>
#include <ctime>

#include <malloc.h>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "io/bpt_reader.h"
#include "io/mesh_io.h"
#include "io/svg_writer.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/primitives.h"
#include "kernel/surface/patch_mesh.h"
#include "render/framing.h"
#include "render/edges.h"
#include "render/hidden_line.h"

namespace {

using namespace gestalt;

// A tessellation with about `target` triangles of the shape `make` tessellates to a chordal
// tolerance (the count scales as 1 / tolerance).
template <typename Make>
Mesh WithTriangles(Make&& make, double target) {
  double tol = 1e-3;
  Mesh m = make(tol);
  for (int i = 0; i < 3; ++i) {
    tol *= m.TriangleCount() / target;
    m = make(tol);
  }
  return m;
}

Mesh SphereMinusCylinders(double tol) {
  Solid s(Sphere(1.0, Tolerance::Chordal(tol)).mesh);
  const Mesh cyl = Cylinder(0.5, 3.0, Tolerance::Chordal(tol), true).mesh;
  for (const Transform& t : {Transform(), Transform::RotateDegrees(90, {1, 0, 0}), Transform::RotateDegrees(90, {0, 1, 0})})
    s = Difference(s, Solid(cyl.Transformed(t)));
  return s.ToMesh();
}

double Seconds(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Sets the edge threads where the options have them (the same source builds against older
// renderers, for before/after figures).
template <typename Options>
void SetThreads(Options& options, int threads) {
  if constexpr (requires { options.threads; }) options.threads = threads;
}

// Best time of `runs` drawings of `objects` as `gestalt render --view 1,1,1 --style
// hidden-dashed --size 1000x1000` makes them (io/render_file.cpp: FrameBox, hidden-line
// drawing keeping hidden pieces, the SVG text, not written), with `threads` edge threads.
// Also returns a hash of the SVG text (FNV-1a), so two builds can be checked to draw exactly
// the same lines.
double DrawSeconds(const std::vector<const Mesh*>& objects, int runs, int threads, std::uint64_t& hash) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    BBox box;
    for (const Mesh* m : objects) box.Add(m->Bounds());
    const Camera camera = FrameBox(box, Vec3(1, 1, 1), 1000, 1000, {});
    HiddenLineOptions lines;
    lines.keepHidden = true;
    SetThreads(lines, threads);
    SvgOptions svgOptions;
    svgOptions.drawHidden = true;
    const std::string svg = SvgString(HiddenLineDrawing(objects, camera, lines), svgOptions);
    best = std::min(best, Seconds(t0));
    hash = 1469598103934665603ull;
    for (const char c : svg) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  return best;
}

// CPU seconds of the calling thread.
double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The slope of the least-squares line through (log x, log y).
double FittedExponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::string gSaveDir;  // --save DIR: our shapes are also written there as OFF files

void PrintCase(const std::string& name, const Mesh& mesh, int runs, int threads) {
  if (!gSaveDir.empty() && name.starts_with("ours:")) WriteMesh(mesh, gSaveDir + "/" + name.substr(5) + ".off");
  std::uint64_t hash = 0;
  const double seconds = DrawSeconds({&mesh}, runs, threads, hash);
  std::printf("case %s triangles %zu time_s %.5f svg_hash %016llx\n", name.c_str(), mesh.TriangleCount(), seconds,
              static_cast<unsigned long long>(hash));
  std::fflush(stdout);
}

// FreeCAD's shapes from our primitives, each tessellated to chordal 1e-3 of the result's
// bounding-box diagonal (as bench/freecad_hlr.py asks of OpenCASCADE).
void OurShapes(int runs, int threads) {
  PrintCase("ours:sphere-3-cylinders", SphereMinusCylinders(1e-3 * std::sqrt(12.0)), runs, threads);  // box 2 x 2 x 2
  {
    const double tol = 1e-3 * std::sqrt(3.0) * 5.0;  // 27 spheres: a 5 x 5 x 5 box
    const Mesh sphere = Sphere(1.0, Tolerance::Chordal(tol)).mesh;
    Solid u;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          const Solid si(sphere.Transformed(Transform::Translate({1.5 * i, 1.5 * j, 1.5 * k})));
          u = u.Empty() ? si : Union(u, si);
        }
    PrintCase("ours:27-spheres", u.ToMesh(), runs, threads);
  }
}

}  // namespace

int main(int argc, char** argv) {
  double maxTriangles = 1e6;
  int runs = 3;
  int threads = 0;
  std::vector<std::string> files;
  bool ours = false;
  std::string teapotPath = std::string(GESTALT_SHARED_DATA) + "/teapot.bpt";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--max") == 0 && i + 1 < argc) maxTriangles = std::atof(argv[++i]);
    else if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--ours") == 0) ours = true;
    else if (std::strcmp(argv[i], "--save") == 0 && i + 1 < argc) gSaveDir = argv[++i];
    else if (std::strcmp(argv[i], "--teapot") == 0 && i + 1 < argc) teapotPath = argv[++i];
    else if (std::strcmp(argv[i], "--mesh") == 0) {
      while (i + 1 < argc && argv[i + 1][0] != '-') files.push_back(argv[++i]);
    }
  }
  if (ours || !files.empty()) {
    for (const std::string& f : files) PrintCase(f, ReadMesh(f), runs, threads);
    if (ours) OurShapes(runs, threads);
    return 0;
  }
  const std::vector<BezierSurface> teapot = ReadBpt(teapotPath);
  const bool fit = std::any_of(argv + 1, argv + argc, [](const char* a) { return std::strcmp(a, "--fit") == 0; });
  if (std::any_of(argv + 1, argv + argc, [](const char* a) { return std::strcmp(a, "--warm") == 0; })) {
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  }
  struct Shape {
    const char* name;
    std::function<Mesh(double)> make;
  };
  const std::vector<Shape> shapes = {
      {"sphere", [](double tol) { return Sphere(1.0, Tolerance::Chordal(tol)).mesh; }},
      {"torus", [](double tol) { return Torus(1.0, 0.4, Tolerance::Chordal(tol)).mesh; }},
      // The teapot is 6.4 units wide: scaled by 0.4 to the sphere's size for the same camera.
      {"teapot", [&](double tol) { return TessellatePatches(teapot, Tolerance::Chordal(tol / 0.4)).tessellated.mesh.Transformed(Transform::Scale(Vec3::Constant(0.4))); }},
      {"csg", SphereMinusCylinders},
  };
  std::printf("%-7s %10s %10s %10s %10s %12s %8s\n", "shape", "triangles", "segments", "time_s", "growth",
              "svg_bytes", "runs");
  if (fit) {
    std::printf("%-7s %10s %10s %12s %12s %8s\n", "shape", "triangles", "edges", "edges_cpu_s", "total_cpu_s", "runs");
    for (const Shape& shape : shapes) {
      std::vector<double> n, tEdges, tTotal;
      for (double target : {1e5, 2e5, 4e5, 7e5, 1e6}) {
        if (target > maxTriangles) break;
        const Mesh mesh = WithTriangles(shape.make, target);
        const Camera camera = FrameBox(mesh.Bounds(), Vec3(1, -1, 1), 1920, 1080, {});
        HiddenLineOptions opt;
        opt.threads = 1;
        double bestEdges = 1e300, bestTotal = 1e300;
        std::size_t edgeCount = 0;
        for (int r = 0; r < runs; ++r) {
          double t0 = ThreadSeconds();
          edgeCount = FeatureEdges({&mesh}, camera, opt.edges).size();
          bestEdges = std::min(bestEdges, ThreadSeconds() - t0);
          t0 = ThreadSeconds();
          const std::vector<ScreenSegment> segs = HiddenLineSegments({&mesh}, camera, opt);
          bestTotal = std::min(bestTotal, ThreadSeconds() - t0);
        }
        std::printf("%-7s %10zu %10zu %12.4f %12.4f %8d\n", shape.name, mesh.TriangleCount(), edgeCount, bestEdges,
                    bestTotal, runs);
        std::fflush(stdout);
        n.push_back(static_cast<double>(mesh.TriangleCount()));
        tEdges.push_back(bestEdges);
        tTotal.push_back(bestTotal);
      }
      if (n.size() >= 2)
        std::printf("%-7s fitted exponent 100k..1M: edges %.3f, total %.3f\n", shape.name, FittedExponent(n, tEdges),
                    FittedExponent(n, tTotal));
    }
    return 0;
  }
  for (const Shape& shape : shapes) {
    double prevN = 0, prevT = 0;
    for (double target : {1e4, 1e5, 1e6}) {
      if (target > maxTriangles) break;
      const Mesh mesh = WithTriangles(shape.make, target);
      // Framed as `gestalt render` frames it, at 1920 x 1080, from the iso direction.
      const Camera camera = FrameBox(mesh.Bounds(), Vec3(1, -1, 1), 1920, 1080, {});
      const int runs = target < 5e5 ? 3 : 1;
      double best = 1e300;
      std::vector<ScreenSegment> segs;
      HiddenLineOptions opt;
      for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        segs = HiddenLineSegments({&mesh}, camera, opt);
        best = std::min(best, Seconds(t0));
      }
      const Drawing d = SegmentsToDrawing(segs, camera.Width(), camera.Height(), 1);
      const std::size_t svgBytes = SvgString(d).size();
      const double n = static_cast<double>(mesh.TriangleCount());
      char growth[32] = "-";
      if (prevN > 0) std::snprintf(growth, sizeof growth, "%.2f", std::log(best / prevT) / std::log(n / prevN));
      std::printf("%-7s %10zu %10zu %10.4f %10s %12zu %8d\n", shape.name, mesh.TriangleCount(), segs.size(), best,
                  growth, svgBytes, runs);
      std::fflush(stdout);
      prevN = n;
      prevT = best;
    }
  }
  return 0;
}
