// Mesh file throughput: our binary STL and PLY readers and writers against OpenMesh's IO on
// the same 1M-triangle mesh, with the peak memory of each operation.
//
// Every measured operation runs in a fresh child process (this executable re-run with
// --child), so the heap of one measurement cannot hide the allocations of the next. The
// child resets its peak resident set (write "5" to /proc/self/clear_refs) after its set-up,
// runs the operation once, and reports the time and VmHWM minus the resident set before it.
// Each operation runs kRuns times; the table shows the best time. Files live in a temporary
// directory (page cache: this measures the parsers and formatters, not the disk).
//
//   bench_mesh_io [runs]
#include <malloc.h>
#include <unistd.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/mesh/weld.h"

namespace {

using gestalt::Mesh;
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

constexpr int kRingSegments = 1000;  // around the torus' axis
constexpr int kTubeSegments = 500;   // around its tube: 500k vertices, 1M triangles

// A closed torus as a grid of kRingSegments x kTubeSegments vertices, two triangles per cell.
Mesh Torus() {
  Mesh m;
  m.positions.reserve(std::size_t{kRingSegments} * kTubeSegments);
  m.triangles.reserve(std::size_t{2} * kRingSegments * kTubeSegments);
  for (int i = 0; i < kRingSegments; ++i) {
    const double u = 2 * std::numbers::pi * i / kRingSegments;
    for (int j = 0; j < kTubeSegments; ++j) {
      const double v = 2 * std::numbers::pi * j / kTubeSegments;
      const double r = 3.0 + std::cos(v);
      m.positions.emplace_back(r * std::cos(u), r * std::sin(u), std::sin(v));
    }
  }
  auto at = [](int i, int j) {
    return static_cast<std::uint32_t>((i % kRingSegments) * kTubeSegments + (j % kTubeSegments));
  };
  for (int i = 0; i < kRingSegments; ++i) {
    for (int j = 0; j < kTubeSegments; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

std::size_t MeshBytes(const Mesh& m) { return m.positions.size() * sizeof(gestalt::Vec3) + m.triangles.size() * sizeof(gestalt::Triangle); }

OmMesh ToOpenMesh(const Mesh& m) {
  OmMesh om;
  om.reserve(m.positions.size(), 3 * m.triangles.size() / 2, m.triangles.size());
  std::vector<OmMesh::VertexHandle> handles;
  handles.reserve(m.positions.size());
  for (const auto& p : m.positions) handles.push_back(om.add_vertex(OmMesh::Point(float(p.x()), float(p.y()), float(p.z()))));
  for (const auto& t : m.triangles) om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
  return om;
}

// kB from a "Vm...:" line of /proc/self/status.
long StatusKb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::strlen(key));
  }
  return -1;
}

// Returns the current resident set (kB) after resetting the peak to it.
long ResetPeak() {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
  return StatusKb("VmRSS:");
}

// ---- child: one measured operation -----------------------------------------------------------

int Child(const std::string& op, const std::string& path) {
  Mesh mesh;
  OmMesh om;
  if (op.rfind("write", 0) == 0 || op.rfind("weld", 0) == 0) mesh = Torus();
  if (op == "write-om") om = ToOpenMesh(mesh), mesh = Mesh();
  const long before = ResetPeak();
  const auto start = std::chrono::steady_clock::now();
  std::size_t check = 0;
  if (op == "read-ours") {
    const Mesh m = gestalt::ReadMesh(path);
    check = m.triangles.size();
  } else if (op == "write-ours-binary") {
    gestalt::WriteMesh(mesh, path);
  } else if (op == "write-ours-ascii") {
    gestalt::WriteMesh(mesh, path, {.binary = false});
  } else if (op == "read-om") {
    OmMesh r;
    OpenMesh::IO::Options opt;
    if (!OpenMesh::IO::read_mesh(r, path, opt)) return 1;
    check = r.n_faces();
  } else if (op == "write-om") {
    if (!OpenMesh::IO::write_mesh(om, path, OpenMesh::IO::Options::Binary)) return 1;
  } else {
    return 2;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const long peak = StatusKb("VmHWM:");
  std::printf("%.6f %ld %zu\n", seconds, peak - before, check);
  return 0;
}

// ---- parent: run the children, print the table --------------------------------------------------

struct Result {
  double seconds = 1e300;
  long peakKb = 0;
  std::size_t check = 0;
};

Result Run(const std::string& self, const std::string& op, const std::string& path, int runs) {
  Result r;
  for (int i = 0; i < runs; ++i) {
    const std::string cmd = "'" + self + "' --child " + op + " '" + path + "'";
    FILE* p = popen(cmd.c_str(), "r");
    double s = 0;
    long kb = 0;
    std::size_t check = 0;
    const int n = p ? std::fscanf(p, "%lf %ld %zu", &s, &kb, &check) : 0;
    const int status = p ? pclose(p) : -1;
    if (n != 3 || status != 0) {
      std::fprintf(stderr, "child failed: %s\n", cmd.c_str());
      std::exit(1);
    }
    r.seconds = std::min(r.seconds, s);
    r.peakKb = std::max(r.peakKb, kb);
    r.check = check;
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  ::omout().disable();
  ::omlog().disable();
  ::omerr().disable();
  if (argc == 4 && std::string(argv[1]) == "--child") return Child(argv[2], argv[3]);
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();
  char dirTemplate[] = "/tmp/gestalt_io_bench_XXXXXX";
  const std::string dir = mkdtemp(dirTemplate);

  const Mesh torus = Torus();
  const double meshMb = MeshBytes(torus) / 1e6;
  std::printf("mesh: %zu vertices, %zu triangles, %.1f MB (positions + triangles); best of %d runs\n\n", torus.VertexCount(),
              torus.TriangleCount(), meshMb, runs);
  std::printf("%-16s %-6s %-9s %9s %9s %9s %10s %9s\n", "format", "op", "library", "file MB", "seconds", "MB/s", "peak MB", "peak/mesh");
  auto row = [&](const char* format, const char* op, const char* lib, const std::string& file, const Result& r) {
    const double fileMb = std::filesystem::file_size(file) / 1e6;
    const double peakMb = r.peakKb * 1024 / 1e6;
    std::printf("%-16s %-6s %-9s %9.1f %9.3f %9.0f %10.1f %9.2f\n", format, op, lib, fileMb, r.seconds, fileMb / r.seconds, peakMb,
                peakMb / meshMb);
  };
  struct Format {
    const char* label;
    const char* ext;
    bool binary;
    bool openMesh;
  };
  const Format formats[] = {{"STL binary", "stl", true, true}, {"PLY binary LE", "ply", true, true},
                            {"STL ASCII", "stl", false, false}, {"PLY ASCII", "ply", false, false}, {"OBJ", "obj", false, false}};
  for (const Format& f : formats) {
    const std::string tag = std::string(f.binary ? "bin" : "txt") + "." + f.ext;
    const std::string ours = dir + "/ours_" + tag, theirs = dir + "/openmesh_" + tag;
    row(f.label, "write", "gestalt", ours, Run(self, f.binary ? "write-ours-binary" : "write-ours-ascii", ours, runs));
    if (f.openMesh) row(f.label, "write", "OpenMesh", theirs, Run(self, "write-om", theirs, runs));
    const Result r = Run(self, "read-ours", ours, runs);
    if (r.check != torus.TriangleCount()) std::fprintf(stderr, "gestalt read %zu triangles\n", r.check);
    row(f.label, "read", "gestalt", ours, r);
    if (f.openMesh) {  // OpenMesh reads the same file we read
      const Result o = Run(self, "read-om", ours, runs);
      if (o.check != torus.TriangleCount()) std::fprintf(stderr, "OpenMesh read %zu triangles\n", o.check);
      row(f.label, "read", "OpenMesh", ours, o);
    }
  }
  std::filesystem::remove_all(dir);
  return 0;
}
