#include "kernel/mesh/info.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <unordered_map>

#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

// Shortest decimal that reads back to the same double; JSON has no NaN/Inf, so null.
std::string Num(double d) {
  if (!std::isfinite(d)) return "null";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

std::string Vec(const Vec3& v) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    if (i) s += ", ";
    s += Num(v[i]);
  }
  return s + "]";
}

std::string Text(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", d);
  return buf;
}

double RelDiff(double a, double b) {
  const double m = std::max(std::abs(a), std::abs(b));
  return m > 0.0 ? std::abs(a - b) / m : 0.0;
}

// The number of connected chains the open edges (used by one triangle) form.
std::size_t BoundaryLoops(const Mesh& mesh) {
  std::unordered_map<std::uint64_t, int> uses;
  for (const Triangle& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      ++uses[(static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b)];
    }
  }
  std::unordered_map<std::uint32_t, std::uint32_t> parent;
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::size_t loops = 0;
  for (const auto& [key, n] : uses) {
    if (n != 1) continue;
    const std::uint32_t a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key & 0xffffffffu);
    for (std::uint32_t v : {a, b}) {
      if (parent.emplace(v, v).second) ++loops;
    }
    const std::uint32_t ra = find(a), rb = find(b);
    if (ra != rb) {
      parent[ra] = rb;
      --loops;
    }
  }
  return loops;
}

}  // namespace

MeshInfo ComputeInfo(const Mesh& mesh) {
  MeshInfo info;
  const ValidationReport report = Validate(mesh, {.selfIntersections = false, .maxDefectsPerKind = 1});
  info.vertices = mesh.VertexCount();
  info.triangles = mesh.TriangleCount();
  info.bbox = mesh.Bounds();
  info.area = Area(mesh);
  info.volume = SignedVolume(mesh);
  info.closed = report.closed;
  info.manifold = report.manifold;
  info.topology = ComputeTopology(mesh);
  info.openEdges = report.Count(DefectKind::kOpenEdge);
  info.boundaryLoops = info.openEdges > 0 ? BoundaryLoops(mesh) : 0;
  info.nonManifoldEdges = report.Count(DefectKind::kNonManifoldEdge);
  info.nonManifoldVertices = report.Count(DefectKind::kNonManifoldVertex);
  for (const Defect& d : report.defects) {
    if (d.kind == DefectKind::kNonManifoldVertex && !d.vertices.empty()) info.firstNonManifoldVertex = mesh.positions[d.vertices.front()];
  }
  return info;
}

std::string ToJson(const MeshInfo& i) {
  const std::string bbox = i.bbox.Empty() ? "null" : "{\"min\": " + Vec(i.bbox.min) + ", \"max\": " + Vec(i.bbox.max) + "}";
  return "{\"vertices\": " + std::to_string(i.vertices) + ", \"triangles\": " + std::to_string(i.triangles) +
         ", \"bbox\": " + bbox + ", \"area\": " + Num(i.area) + ", \"volume\": " + Num(i.volume) +
         ", \"closed\": " + (i.closed ? "true" : "false") + ", \"manifold\": " + (i.manifold ? "true" : "false") +
         ", \"genus\": " + (i.topology.genus >= 0 ? std::to_string(i.topology.genus) : "null") +
         ", \"components\": " + std::to_string(i.topology.components) + ", \"euler\": " + std::to_string(i.topology.euler) +
         ", \"open_edges\": " + std::to_string(i.openEdges) + ", \"boundary_loops\": " + std::to_string(i.boundaryLoops) +
         ", \"non_manifold_edges\": " + std::to_string(i.nonManifoldEdges) +
         ", \"non_manifold_vertices\": " + std::to_string(i.nonManifoldVertices) + "}";
}

std::string ToText(const MeshInfo& i) {
  std::string s;
  s += "vertices    " + std::to_string(i.vertices) + "\n";
  s += "triangles   " + std::to_string(i.triangles) + "\n";
  if (i.bbox.Empty()) {
    s += "bbox        empty\n";
  } else {
    s += "bbox        [" + Text(i.bbox.min.x()) + ", " + Text(i.bbox.min.y()) + ", " + Text(i.bbox.min.z()) + "] .. [" +
         Text(i.bbox.max.x()) + ", " + Text(i.bbox.max.y()) + ", " + Text(i.bbox.max.z()) + "]\n";
  }
  s += "area        " + Text(i.area) + "\n";
  s += "volume      " + Text(i.volume) + (i.closed ? "" : "  (not closed: not a volume)") + "\n";
  s += std::string("closed      ") + (i.closed ? "yes" : "no");
  auto count = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
  if (!i.closed) s += "  (" + count(i.openEdges, "open edge", "open edges") + " in " + count(i.boundaryLoops, "boundary loop", "boundary loops") + ")";
  s += std::string("\nmanifold    ") + (i.manifold ? "yes" : "no");
  if (!i.manifold) {
    std::string why;
    if (i.nonManifoldEdges > 0) why += count(i.nonManifoldEdges, "edge", "edges") + " used by 3 or more triangles";
    if (i.nonManifoldVertices > 0) {
      if (!why.empty()) why += "; ";
      why += count(i.nonManifoldVertices, "vertex", "vertices") + " where sheets touch in one point, first at (" +
             Text(i.firstNonManifoldVertex.x()) + ", " + Text(i.firstNonManifoldVertex.y()) + ", " +
             Text(i.firstNonManifoldVertex.z()) + ")";
    }
    s += "  (" + why + ")";
  }
  s += "\n";
  s += "components  " + std::to_string(i.topology.components) + "\n";
  s += "genus       " + (i.topology.genus >= 0 ? std::to_string(i.topology.genus) : std::string("undefined")) + "\n";
  return s;
}

MeshComparison Compare(const Mesh& a, const Mesh& b, const HausdorffOptions& options) {
  MeshComparison c;
  c.volumeA = SignedVolume(a);
  c.volumeB = SignedVolume(b);
  c.relVolumeDiff = RelDiff(c.volumeA, c.volumeB);
  c.areaA = Area(a);
  c.areaB = Area(b);
  c.relAreaDiff = RelDiff(c.areaA, c.areaB);
  c.hausdorff = SymmetricHausdorff(a, b, options);
  BBox box = a.Bounds();
  box.Add(b.Bounds());
  c.diagonal = box.Diagonal();
  c.hausdorffRel = c.diagonal > 0.0 ? c.hausdorff.value() / c.diagonal : 0.0;
  return c;
}

std::string ToJson(const MeshComparison& c) {
  return "{\"volume_a\": " + Num(c.volumeA) + ", \"volume_b\": " + Num(c.volumeB) +
         ", \"rel_volume_diff\": " + Num(c.relVolumeDiff) + ", \"area_a\": " + Num(c.areaA) +
         ", \"area_b\": " + Num(c.areaB) + ", \"rel_area_diff\": " + Num(c.relAreaDiff) +
         ", \"hausdorff\": " + Num(c.hausdorff.value()) + ", \"hausdorff_bound\": " + Num(c.hausdorff.bound()) +
         ", \"hausdorff_rel\": " + Num(c.hausdorffRel) + ", \"diagonal\": " + Num(c.diagonal) + "}";
}

std::string ToText(const MeshComparison& c) {
  std::string s;
  s += "volume      " + Text(c.volumeA) + "  vs  " + Text(c.volumeB) + "  (relative difference " + Text(c.relVolumeDiff) + ")\n";
  s += "area        " + Text(c.areaA) + "  vs  " + Text(c.areaB) + "  (relative difference " + Text(c.relAreaDiff) + ")\n";
  s += "hausdorff   " + Text(c.hausdorff.value()) + " +- " + Text(c.hausdorff.bound()) + "  (" + Text(c.hausdorffRel) +
       " of the bbox diagonal " + Text(c.diagonal) + ")" + (c.hausdorff.converged ? "" : "  [work limit reached]") + "\n";
  return s;
}

}  // namespace gestalt
