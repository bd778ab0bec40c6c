#include "kernel/mesh/validate.h"

#include "kernel/core/exact_predicates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kernel/mesh/internal/scaled_measures.h"
#include "kernel/mesh/internal/topology.h"
#include "kernel/mesh/measures.h"

namespace gestalt {
namespace {

constexpr std::size_t kKinds = static_cast<std::size_t>(DefectKind::kUnusedVertex) + 1;

std::string Point(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", p.x(), p.y(), p.z());
  return buf;
}

class Collector {
 public:
  Collector(ValidationReport& r, std::size_t limit) : r_(r), limit_(limit) { r_.counts.assign(kKinds, 0); }
  void Add(DefectKind k, std::vector<std::uint32_t> tris, std::vector<std::uint32_t> verts) {
    if (r_.counts[static_cast<std::size_t>(k)]++ < limit_) r_.defects.push_back({k, std::move(tris), std::move(verts)});
  }

 private:
  ValidationReport& r_;
  std::size_t limit_;
};

}  // namespace

const char* ToString(DefectKind kind) {
  switch (kind) {
    case DefectKind::kOpenEdge: return "open edge";
    case DefectKind::kNonManifoldEdge: return "non-manifold edge";
    case DefectKind::kNonManifoldVertex: return "non-manifold vertex";
    case DefectKind::kInconsistentOrientation: return "inconsistent orientation";
    case DefectKind::kInwardOrientation: return "inward orientation";
    case DefectKind::kDegenerateTriangle: return "degenerate triangle";
    case DefectKind::kDuplicateTriangle: return "duplicate triangle";
    case DefectKind::kSelfIntersection: return "self-intersection";
    case DefectKind::kUnusedVertex: return "unused vertex";
  }
  return "unknown defect";
}

std::string Defect::Describe(const Mesh& mesh) const {
  std::string s = ToString(kind);
  auto list = [&](const char* what, const std::vector<std::uint32_t>& ids, bool withPoints) {
    if (ids.empty()) return;
    s += std::string(" ") + what;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      s += i ? ", " : " ";
      s += std::to_string(ids[i]);
      if (withPoints && ids[i] < mesh.positions.size()) {
        s += ' ';
        s += Point(mesh.positions[ids[i]]);
      }
    }
  };
  list(triangles.size() == 1 ? "triangle" : "triangles", triangles, false);
  list(vertices.size() == 1 ? "vertex" : "vertices", vertices, true);
  return s;
}

bool ValidationReport::ValidSolid() const {
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (k != static_cast<std::size_t>(DefectKind::kUnusedVertex) && counts[k] > 0) return false;
  }
  return closed && manifold && oriented;
}

ValidationReport Validate(const Mesh& mesh, const ValidateOptions& options) {
  mesh.CheckIndices("Validate");
  ValidationReport report;
  Collector add(report, options.maxDefectsPerKind);

  // Edges: open (1 use), non-manifold (3+), inconsistent (2 uses in the same direction).
  const internal::EdgeTable edges = internal::BuildEdgeTable(mesh);
  for (std::size_t e = 0; e < edges.EdgeCount(); ++e) {
    const std::size_t n = edges.Uses(e);
    std::vector<std::uint32_t> faces;
    for (std::size_t i = edges.start[e]; i < edges.start[e + 1]; ++i) faces.push_back(edges.uses[i].face);
    std::vector<std::uint32_t> ends = {edges.Lo(e), edges.Hi(e)};
    if (n == 1) {
      add.Add(DefectKind::kOpenEdge, faces, ends);
    } else if (n > 2) {
      add.Add(DefectKind::kNonManifoldEdge, faces, ends);
    } else if (edges.uses[edges.start[e]].forward == edges.uses[edges.start[e] + 1].forward) {
      add.Add(DefectKind::kInconsistentOrientation, faces, ends);
    }
  }
  for (std::uint32_t v : internal::NonManifoldVertices(mesh)) add.Add(DefectKind::kNonManifoldVertex, {}, {v});

  // Degenerate and duplicate triangles.
  std::vector<std::pair<Triangle, std::uint32_t>> sorted;
  sorted.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const auto id = static_cast<std::uint32_t>(f);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        Collinear(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]])) {
      add.Add(DefectKind::kDegenerateTriangle, {id}, {t[0], t[1], t[2]});
    }
    Triangle key = t;
    std::sort(key.begin(), key.end());
    sorted.emplace_back(key, id);
  }
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].first == sorted[i - 1].first) {
      const Triangle& k = sorted[i].first;
      add.Add(DefectKind::kDuplicateTriangle, {sorted[i - 1].second, sorted[i].second}, {k[0], k[1], k[2]});
    }
  }

  std::vector<char> used(mesh.positions.size(), 0);
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) used[v] = 1;
  for (std::size_t v = 0; v < used.size(); ++v)
    if (!used[v]) add.Add(DefectKind::kUnusedVertex, {}, {static_cast<std::uint32_t>(v)});

  report.closed = report.Count(DefectKind::kOpenEdge) == 0 && !mesh.triangles.empty();
  report.manifold = report.Count(DefectKind::kNonManifoldEdge) == 0 && report.Count(DefectKind::kNonManifoldVertex) == 0;
  bool consistent = report.Count(DefectKind::kInconsistentOrientation) == 0;

  // Outward: a closed, consistent mesh must enclose positive volume. Each shell that is not
  // inside another one (judged by bounding boxes; a cavity shell is rightly inward) must be
  // positive on its own, so one inverted shell among several is caught.
  if (report.closed && report.manifold && consistent) {
    const internal::Components comps = internal::TriangleComponents(mesh);
    std::vector<BBox> boxes(comps.count);
    std::vector<std::uint32_t> firstTriangle(comps.count, UINT32_MAX);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      const std::uint32_t c = comps.ofTriangle[f];
      if (firstTriangle[c] == UINT32_MAX) firstTriangle[c] = static_cast<std::uint32_t>(f);
      for (std::uint32_t v : mesh.triangles[f]) boxes[c].Add(mesh.positions[v]);
    }
    // Each shell's signed volume at unit size (a power-of-two scale of its box), so its sign
    // survives at 1e-150 (where the cube of a side underflows) and 1e300 (overflows).
    std::vector<double> sixVolume(comps.count, 0.0), scale(comps.count, 1.0);
    for (std::size_t c = 0; c < comps.count; ++c) {
      const Vec3 half = boxes[c].max / 2 - boxes[c].min / 2;
      int e = 0;
      if (half.maxCoeff() > 0.0) std::frexp(half.maxCoeff(), &e);
      scale[c] = std::ldexp(1.0, -e);
    }
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      const std::uint32_t c = comps.ofTriangle[f];
      const Vec3 o = boxes[c].Center();
      const Triangle& t = mesh.triangles[f];
      const Vec3 a = (mesh.positions[t[0]] - o) * scale[c], b = (mesh.positions[t[1]] - o) * scale[c],
                 d = (mesh.positions[t[2]] - o) * scale[c];
      sixVolume[c] += a.dot(b.cross(d));
    }
    for (std::size_t c = 0; c < comps.count; ++c) {
      if (sixVolume[c] > 0.0) continue;
      bool nested = false;
      for (std::size_t o = 0; o < comps.count && !nested; ++o) {
        nested = o != c && boxes[o].Contains(boxes[c].min) && boxes[o].Contains(boxes[c].max) &&
                 !(boxes[o].min == boxes[c].min && boxes[o].max == boxes[c].max);
      }
      if (!nested) {
        const Triangle& t = mesh.triangles[firstTriangle[c]];
        add.Add(DefectKind::kInwardOrientation, {firstTriangle[c]}, {t[0], t[1], t[2]});
      }
    }
    // The sign on the unit-sized mesh: a 1e-150 cube's volume underflows to 0, a 1e300 cube's overflows.
    if (internal::MeasureScaled(mesh).volume <= 0.0 && report.Count(DefectKind::kInwardOrientation) == 0) {
      add.Add(DefectKind::kInwardOrientation, {}, {});
    }
  }
  report.oriented = consistent && report.Count(DefectKind::kInwardOrientation) == 0;

  if (options.selfIntersections) {
    const internal::SelfIntersections si = internal::FindSelfIntersections(mesh, options.maxDefectsPerKind);
    for (const auto& [a, b] : si.pairs) add.Add(DefectKind::kSelfIntersection, {a, b}, {});
    report.counts[static_cast<std::size_t>(DefectKind::kSelfIntersection)] = si.count;
  }
  return report;
}

}  // namespace gestalt
