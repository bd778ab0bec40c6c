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
#include "kernel/csg/fast/fast_repair.h"
#include "kernel/csg/internal/solid_rep.h"
#include "kernel/csg/fast/checked_double.h"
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

namespace internal {
namespace {

using Source = SolidRep::Source;

std::shared_ptr<SolidRep> NewRep(Source source) {
  auto r = std::make_shared<SolidRep>();
  r->source = source;
  return r;
}

// The exact solid with `offset` added to (or, `set`, replaced by) every face id.
std::shared_ptr<const ExactSolid> ExactWithIds(const ExactSolid& e, std::uint32_t value, bool set) {
  ExactSurface s = e.surface;
  FaceIdMap ids = FaceIds(s);
  for (ExactSurface::Face_index f : s.faces()) ids[f] = set ? value : ids[f] + value;
  return MakeExactSolid(std::move(s));
}

std::shared_ptr<const ExactSolid> ExactTransformed(const ExactSolid& e, const Transform& t) {
  const Mat4& m = t.Matrix();
  const Epeck::Aff_transformation_3 aff(m(0, 0), m(0, 1), m(0, 2), m(0, 3), m(1, 0), m(1, 1), m(1, 2), m(1, 3), m(2, 0),
                                        m(2, 1), m(2, 2), m(2, 3));
  ExactArrays a = ToArrays(e.surface);
  for (ExactPoint& p : a.points) p = TransformExactly(p, m, aff);
  if (t.SwapsHandedness())
    for (Triangle& tri : a.triangles) std::swap(tri[1], tri[2]);
  return MakeExactSolid(FromArrays(a));
}

// p mapped by the affine matrix m in doubles; `exact` false when a rounding changed it.
Vec3 MapPoint(const Mat4& m, const Vec3& p, bool& exact) {
  Vec3 out;
  exact = true;
  for (int i = 0; i < 3; ++i) {
    const CheckedDouble v = CheckedDouble(m(i, 0)) * p.x() + CheckedDouble(m(i, 1)) * p.y() +
                            CheckedDouble(m(i, 2)) * p.z() + CheckedDouble(m(i, 3));
    out[i] = v.v;
    exact = exact && v.exact;
  }
  return out;
}

std::shared_ptr<SolidRep> FastRep(FastMesh&& fast, Source source) {
  auto r = NewRep(source);
  r->bounds = fast.mesh.Bounds();
  r->fast = std::move(fast);
  if (r->fast.constructed.empty()) r->fast.constructed.assign(r->fast.mesh.positions.size(), 0);
  return r;
}

}  // namespace
}  // namespace internal

Solid::Solid(const Mesh& mesh) {
  mesh.CheckIndices("Solid");
  if (mesh.triangles.empty()) return;
  const ValidationReport report = Validate(mesh, {.selfIntersections = true, .maxDefectsPerKind = 1});
  if (!report.ValidSolid()) throw GeometryError("Solid: " + internal::DescribeInvalid(mesh, report));
  internal::FastMesh fast;
  fast.mesh.positions = mesh.positions;
  fast.mesh.triangles = mesh.triangles;
  fast.mesh.faceIds = mesh.faceIds.empty() ? std::vector<std::uint32_t>(mesh.triangles.size(), 0u) : mesh.faceIds;
  fast.planes = internal::ClassifyPlanes(fast.mesh);
  rep_ = internal::FastRep(std::move(fast), internal::Source::kMesh);
}

Solid Solid::FromExact(std::shared_ptr<const internal::ExactSolid> exact) {
  if (!exact) return {};
  auto r = internal::NewRep(internal::Source::kExact);
  r->bounds = exact->bounds;
  r->exact = std::move(exact);
  return Solid(std::move(r));
}


const std::shared_ptr<const internal::ExactSolid>& Solid::Exact() const {
  static const std::shared_ptr<const internal::ExactSolid> kNone;
  if (!rep_) return kNone;
  if (rep_->source == internal::Source::kExact) return rep_->exact;
  std::call_once(rep_->exactOnce, [this] {
    if (rep_->exactFrom) {
      rep_->exactDerived = rep_->exactFrom();
      return;
    }
    internal::ExactSurface surface = internal::ToExactSurface(ToMesh());
    internal::ClassifyPlanes(surface);
    rep_->exactDerived = internal::MakeExactSolid(std::move(surface));
  });
  return rep_->exactDerived;
}

const internal::FastMesh& Solid::Fast() const {
  static const internal::FastMesh kNone;
  if (!rep_) return kNone;
  if (rep_->source != internal::Source::kExact) return rep_->fast;
  std::call_once(rep_->fastOnce, [this] {
    internal::FastMesh& f = rep_->fastDerived;
    f.mesh = ToMesh();
    f.planes = internal::ClassifyPlanes(f.mesh);
    f.constructed.assign(f.mesh.positions.size(), 0);
  });
  return rep_->fastDerived;
}

std::size_t Solid::TriangleCount() const {
  if (!rep_) return 0;
  if (rep_->source == internal::Source::kExact) return rep_->exact->surface.number_of_faces();
  return rep_->fast.mesh.triangles.size();
}

const Mesh& Solid::ToMesh() const {
  static const Mesh kEmpty;
  if (!rep_) return kEmpty;
  switch (rep_->source) {
    case internal::Source::kMesh: return rep_->fast.mesh;
    case internal::Source::kExact: return rep_->exact->Rounded();
    case internal::Source::kFast: break;
  }
  const std::vector<char>& c = rep_->fast.constructed;
  if (std::find(c.begin(), c.end(), 1) == c.end()) return rep_->fast.mesh;
  // The doubles of a transformed fast solid, repaired where the transform's rounding broke them;
  // where the repair cannot finish, the exact form's rounding (always valid).
  std::call_once(rep_->meshOnce, [this] {
    internal::FastMesh copy = rep_->fast;
    if (internal::RepairFast(copy, nullptr))
      rep_->repaired = std::move(copy.mesh);
    else
      rep_->repaired = Exact()->Rounded();
  });
  return rep_->repaired;
}

BBox Solid::Bounds() const { return rep_ ? rep_->bounds : BBox{}; }

double Solid::Volume() const {
  if (!rep_) return 0.0;
  return SignedVolume(rep_->source == internal::Source::kExact ? ToMesh() : rep_->fast.mesh);
}

Solid Solid::Transformed(const Transform& t) const {
  if (!rep_ || t.IsIdentity()) return *this;
  if (!t.IsAffine()) throw InvalidInput("Solid::Transformed: the transform is projective; only affine transforms keep a solid exact");
  if (rep_->source == internal::Source::kExact) return FromExact(internal::ExactTransformed(*rep_->exact, t));
  const internal::FastMesh& src = rep_->fast;
  internal::FastMesh f;
  f.mesh.positions.resize(src.mesh.positions.size());
  f.constructed = src.constructed;
  for (std::size_t v = 0; v < src.mesh.positions.size(); ++v) {
    bool exact = true;
    f.mesh.positions[v] = internal::MapPoint(t.Matrix(), src.mesh.positions[v], exact);
    if (!exact) f.constructed[v] = 1;
  }
  f.mesh.triangles = src.mesh.triangles;
  if (t.SwapsHandedness())
    for (Triangle& tri : f.mesh.triangles) std::swap(tri[1], tri[2]);
  f.mesh.faceIds = src.mesh.faceIds;
  f.planes = src.planes;
  const bool moved = std::find(f.constructed.begin(), f.constructed.end(), 1) != f.constructed.end();
  auto r = internal::FastRep(std::move(f), moved ? internal::Source::kFast : rep_->source);
  r->exactFrom = [src = *this, t] { return internal::ExactTransformed(*src.Exact(), t); };
  return Solid(std::move(r));
}

namespace {

Solid WithIds(const Solid& s, std::uint32_t value, bool set) {
  if (s.Empty()) return s;
  const internal::SolidRep& rep = *s.Rep();
  if (rep.source == internal::Source::kExact) return Solid::FromExact(internal::ExactWithIds(*rep.exact, value, set));
  internal::FastMesh f = rep.fast;
  for (std::uint32_t& id : f.mesh.faceIds) id = set ? value : id + value;
  auto r = internal::FastRep(std::move(f), rep.source);
  r->exactFrom = [src = s, value, set] { return internal::ExactWithIds(*src.Exact(), value, set); };
  return Solid::FromRep(std::move(r));
}

}  // namespace

Solid Solid::OffsetFaceIds(std::uint32_t offset) const { return offset == 0 ? *this : WithIds(*this, offset, false); }

Solid Solid::WithFaceId(std::uint32_t id) const { return WithIds(*this, id, true); }

std::uint64_t Solid::Hash() const {
  // FNV-1a over the rounded mesh's bytes.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  if (!rep_) return h;
  const Mesh& m = rep_->source == internal::Source::kExact ? ToMesh() : rep_->fast.mesh;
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
  const bool allExact = std::all_of(parts.begin(), parts.end(), [](const Solid* p) { return p->Rep()->source == internal::Source::kExact; });
  std::vector<Solid> keep;
  for (const Solid* s : parts) keep.push_back(*s);
  auto exactJoin = [keep] {
    internal::ExactArrays all;
    for (const Solid& s : keep) all.Append(internal::ToArrays(s.Exact()->surface));
    return internal::MakeExactSolid(internal::FromArrays(all));
  };
  if (allExact) return Solid::FromExact(exactJoin());
  internal::FastMesh all;
  bool anyFast = false;
  std::uint32_t planeBase = 0;
  for (const Solid* s : parts) {
    const internal::FastMesh& f = s->Fast();
    const std::uint32_t base = static_cast<std::uint32_t>(all.mesh.positions.size());
    all.mesh.positions.insert(all.mesh.positions.end(), f.mesh.positions.begin(), f.mesh.positions.end());
    for (const Triangle& t : f.mesh.triangles) all.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    all.mesh.faceIds.insert(all.mesh.faceIds.end(), f.mesh.faceIds.begin(), f.mesh.faceIds.end());
    std::uint32_t top = 0;
    for (std::uint32_t p : f.planes) {
      all.planes.push_back(p + planeBase);
      top = std::max(top, p + 1);
    }
    planeBase += top;
    all.constructed.insert(all.constructed.end(), f.constructed.begin(), f.constructed.end());
    anyFast = anyFast || s->Rep()->source == internal::Source::kFast;
  }
  auto r = internal::FastRep(std::move(all), anyFast ? internal::Source::kFast : internal::Source::kMesh);
  r->exactFrom = exactJoin;
  return Solid::FromRep(std::move(r));
}

}  // namespace gestalt
