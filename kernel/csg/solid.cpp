// Solid: the checked door into CSG, the exact representation, and the operations that keep
// it valid without a boolean (transform, face ids, joining disjoint solids).
//
// Rounding to double (ToMesh) is the only inexact step: each coordinate is the exact value
// when its interval approximation is a single double (every input coordinate, and every
// constructed one that happens to be representable), else the double of its exact rational
// (within one ulp). Bounds use the interval approximations, so they always contain the exact
// solid.
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/csg/internal/exact_arrays.h"
#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/csg/internal/exact_transform.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace internal {
namespace {

// What the first defect of a kind says about the mesh as a whole.
const char* MeshProblem(DefectKind k) {
  switch (k) {
    case DefectKind::kOpenEdge: return "open mesh";
    case DefectKind::kNonManifoldEdge: return "non-manifold mesh (edges with 3 or more triangles)";
    case DefectKind::kNonManifoldVertex: return "non-manifold mesh (vertices whose triangles form several fans)";
    case DefectKind::kInconsistentOrientation: return "inconsistently oriented mesh";
    case DefectKind::kInwardOrientation: return "inward-oriented mesh";
    case DefectKind::kDegenerateTriangle: return "degenerate triangles";
    case DefectKind::kDuplicateTriangle: return "duplicate triangles";
    case DefectKind::kSelfIntersection: return "self-intersecting mesh";
    case DefectKind::kUnusedVertex: return "unused vertices";
  }
  return "invalid mesh";
}

}  // namespace

const Mesh& ExactSolid::Rounded() const {
  std::call_once(roundedOnce_, [this] { rounded_ = RoundToMesh(surface); });
  return rounded_;
}

std::shared_ptr<const ExactSolid> MakeExactSolid(ExactSurface&& surface) {
  if (surface.has_garbage()) surface.collect_garbage();
  if (surface.number_of_faces() == 0) return nullptr;
  auto solid = std::make_shared<ExactSolid>();
  solid->surface = std::move(surface);
  FaceIds(solid->surface);
  for (ExactSurface::Vertex_index v : solid->surface.vertices()) {
    const ExactPoint& p = solid->surface.point(v);
    const auto x = CGAL::to_interval(p.x()), y = CGAL::to_interval(p.y()), z = CGAL::to_interval(p.z());
    solid->bounds.Add(Vec3(x.first, y.first, z.first));
    solid->bounds.Add(Vec3(x.second, y.second, z.second));
  }
  return solid;
}

ExactArrays ToArrays(const ExactSurface& s) {
  ExactArrays a;
  std::vector<std::uint32_t> index(s.num_vertices(), UINT32_MAX);
  for (ExactSurface::Vertex_index v : s.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(a.points.size());
    a.points.push_back(s.point(v));
  }
  auto [ids, hasIds] = s.property_map<ExactSurface::Face_index, std::uint32_t>(kFaceIdProperty);
  auto [planes, hasPlanes] = s.property_map<ExactSurface::Face_index, std::uint32_t>(kPlaneProperty);
  for (ExactSurface::Face_index f : s.faces()) {
    Triangle t;
    int i = 0;
    for (ExactSurface::Vertex_index v : CGAL::vertices_around_face(s.halfedge(f), s)) t[i++] = index[v.idx()];
    a.triangles.push_back(t);
    a.faceIds.push_back(hasIds ? ids[f] : 0u);
    a.planes.push_back(hasPlanes ? planes[f] : kUnknownPlane);
  }
  return a;
}

ExactSurface FromArrays(const ExactArrays& a) {
  ExactSurface s;
  s.reserve(a.points.size(), a.triangles.size() * 3 / 2, a.triangles.size());
  std::vector<ExactSurface::Vertex_index> vs;
  vs.reserve(a.points.size());
  for (const ExactPoint& p : a.points) vs.push_back(s.add_vertex(p));
  FaceIdMap ids = FaceIds(s);
  FaceIdMap planes = PlaneIds(s);
  for (std::size_t f = 0; f < a.triangles.size(); ++f) {
    const Triangle& t = a.triangles[f];
    const ExactSurface::Face_index face = s.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
    if (face == ExactSurface::null_face()) throw GeometryError("CSG: internal error: a triangle could not be added to the exact mesh (non-manifold)");
    ids[face] = a.faceIds.empty() ? 0u : a.faceIds[f];
    planes[face] = a.planes.empty() ? kUnknownPlane : a.planes[f];
  }
  return s;
}

ExactSurface ToExactSurface(const Mesh& mesh) {
  ExactArrays a;
  std::vector<std::uint32_t> index(mesh.positions.size(), UINT32_MAX);
  for (const Triangle& t : mesh.triangles) {
    Triangle u;
    for (int i = 0; i < 3; ++i) {
      std::uint32_t& k = index[t[i]];
      if (k == UINT32_MAX) {
        k = static_cast<std::uint32_t>(a.points.size());
        const Vec3& p = mesh.positions[t[i]];
        a.points.emplace_back(p.x(), p.y(), p.z());
      }
      u[i] = k;
    }
    a.triangles.push_back(u);
  }
  a.faceIds = mesh.faceIds;
  return FromArrays(a);
}

std::string DescribeInvalid(const Mesh& mesh, const ValidationReport& r) {
  static constexpr DefectKind kOrder[] = {
      DefectKind::kOpenEdge,           DefectKind::kNonManifoldEdge,   DefectKind::kNonManifoldVertex,
      DefectKind::kInconsistentOrientation, DefectKind::kInwardOrientation, DefectKind::kDegenerateTriangle,
      DefectKind::kDuplicateTriangle,  DefectKind::kSelfIntersection};
  std::string first, also;
  for (DefectKind k : kOrder) {
    const std::size_t n = r.Count(k);
    if (n == 0) continue;
    std::string what = std::to_string(n) + " " + ToString(k) + (n == 1 ? "" : "s");
    if (first.empty()) {
      first = std::string(MeshProblem(k)) + ": " + what;
      for (const Defect& d : r.defects)
        if (d.kind == k) {
          first += ", e.g. " + d.Describe(mesh);
          break;
        }
    } else {
      also += (also.empty() ? "" : ", ") + what;
    }
  }
  if (first.empty()) first = "not a closed solid";
  if (!also.empty()) first += " (also " + also + ")";
  return first;
}

}  // namespace internal

Solid::Solid(const Mesh& mesh) {
  mesh.CheckIndices("Solid");
  if (mesh.triangles.empty()) return;
  const ValidationReport report = Validate(mesh, {.selfIntersections = true, .maxDefectsPerKind = 1});
  if (!report.ValidSolid()) throw GeometryError("Solid: " + internal::DescribeInvalid(mesh, report));
  internal::ExactSurface surface = internal::ToExactSurface(mesh);
  internal::ClassifyPlanes(surface);
  exact_ = internal::MakeExactSolid(std::move(surface));
}

Solid Solid::FromExact(std::shared_ptr<const internal::ExactSolid> exact) {
  Solid s;
  s.exact_ = std::move(exact);
  return s;
}

bool Solid::Empty() const { return !exact_; }

std::size_t Solid::TriangleCount() const { return exact_ ? exact_->surface.number_of_faces() : 0; }

const Mesh& Solid::ToMesh() const {
  static const Mesh kEmpty;
  return exact_ ? exact_->Rounded() : kEmpty;
}

BBox Solid::Bounds() const { return exact_ ? exact_->bounds : BBox{}; }

double Solid::Volume() const { return exact_ ? SignedVolume(ToMesh()) : 0.0; }

Solid Solid::Transformed(const Transform& t) const {
  if (!exact_ || t.IsIdentity()) return *this;
  if (!t.IsAffine()) throw InvalidInput("Solid::Transformed: the transform is projective; only affine transforms keep a solid exact");
  const Mat4& m = t.Matrix();
  const internal::Epeck::Aff_transformation_3 aff(m(0, 0), m(0, 1), m(0, 2), m(0, 3), m(1, 0), m(1, 1), m(1, 2), m(1, 3),
                                                  m(2, 0), m(2, 1), m(2, 2), m(2, 3));
  internal::ExactArrays a = internal::ToArrays(exact_->surface);
  for (internal::ExactPoint& p : a.points) p = internal::TransformExactly(p, m, aff);
  if (t.SwapsHandedness())
    for (Triangle& tri : a.triangles) std::swap(tri[1], tri[2]);
  return FromExact(internal::MakeExactSolid(internal::FromArrays(a)));
}

Solid Solid::OffsetFaceIds(std::uint32_t offset) const {
  if (!exact_ || offset == 0) return *this;
  internal::ExactSurface s = exact_->surface;
  internal::FaceIdMap ids = internal::FaceIds(s);
  for (internal::ExactSurface::Face_index f : s.faces()) ids[f] += offset;
  return FromExact(internal::MakeExactSolid(std::move(s)));
}

Solid Solid::WithFaceId(std::uint32_t id) const {
  if (!exact_) return *this;
  internal::ExactSurface s = exact_->surface;
  internal::FaceIdMap ids = internal::FaceIds(s);
  for (internal::ExactSurface::Face_index f : s.faces()) ids[f] = id;
  return FromExact(internal::MakeExactSolid(std::move(s)));
}

std::uint64_t Solid::Hash() const {
  // FNV-1a over the rounded mesh's bytes.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  if (!exact_) return h;
  const Mesh& m = ToMesh();
  for (const Vec3& p : m.positions) {
    const double c[3] = {p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};  // +0.0 folds -0.0
    mix(c, sizeof c);
  }
  mix(m.triangles.data(), m.triangles.size() * sizeof(Triangle));
  mix(m.faceIds.data(), m.faceIds.size() * sizeof(std::uint32_t));
  return h;
}

Solid JoinDisjoint(std::span<const Solid> solids) {
  std::vector<const Solid*> parts;
  for (const Solid& s : solids)
    if (!s.Empty()) parts.push_back(&s);
  if (parts.empty()) return {};
  if (parts.size() == 1) return *parts.front();
  // Sweep along x: sorted by min.x, each box is compared with the open ones it may overlap.
  std::sort(parts.begin(), parts.end(), [](const Solid* a, const Solid* b) { return a->Bounds().min.x() < b->Bounds().min.x(); });
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::size_t j = i + 1; j < parts.size() && parts[j]->Bounds().min.x() <= parts[i]->Bounds().max.x(); ++j)
      if (parts[i]->Bounds().Overlaps(parts[j]->Bounds()))
        throw InvalidInput("JoinDisjoint: two solids' bounding boxes overlap; use Union");
  internal::ExactArrays all;
  for (const Solid* s : parts) all.Append(internal::ToArrays(s->Exact()->surface));
  return Solid::FromExact(internal::MakeExactSolid(internal::FromArrays(all)));
}

}  // namespace gestalt
