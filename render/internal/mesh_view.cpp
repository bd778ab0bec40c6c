#include "render/internal/mesh_view.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "kernel/core/bbox.h"
#include "render/internal/parallel.h"
#include "render/internal/predicates.h"

namespace gestalt::internal {
namespace {

// Relative size of n . towardEye (to |n|) below which a triangle counts as edge-on in a
// parallel view: the rounding of a view direction computed through a rotation (~1e-16).
constexpr double kEdgeOnRelative = 1e-13;

bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Exact: three points are collinear iff all three coordinate-plane projections are.
  return Orient2d({a.x(), a.y()}, {b.x(), b.y()}, {c.x(), c.y()}) == 0 &&
         Orient2d({a.y(), a.z()}, {b.y(), b.z()}, {c.y(), c.z()}) == 0 &&
         Orient2d({a.z(), a.x()}, {b.z(), b.x()}, {c.z(), c.x()}) == 0;
}

struct PositionHash {
  std::size_t operator()(const Vec3& p) const {
    std::uint64_t h = 1469598103934665603ull;
    for (int i = 0; i < 3; ++i) {
      const double v = p[i] == 0.0 ? 0.0 : p[i];  // -0 and +0 weld
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

// `order` (face indices) sorted by decreasing area2, equal ones kept in their order, as
// std::stable_sort would, in linear time: an LSD radix sort on the bits of the doubles (they
// are >= 0, so their bits order as their values), 16 bits a pass, passes whose digit is the
// same for every key skipped.
void SortByDecreasingArea(std::vector<std::uint32_t>& order, const std::vector<double>& area2) {
  std::vector<std::uint64_t> key(area2.size());
  for (std::uint32_t f : order) {
    std::uint64_t bits;
    std::memcpy(&bits, &area2[f], sizeof bits);
    key[f] = ~bits;  // ascending complement: decreasing area
  }
  std::vector<std::uint32_t> tmp(order.size());
  std::vector<std::uint32_t> count(65537);
  for (int shift = 0; shift < 64; shift += 16) {
    std::fill(count.begin(), count.end(), 0);
    for (std::uint32_t f : order) ++count[((key[f] >> shift) & 0xffff) + 1];
    if (std::find(count.begin(), count.end(), order.size()) != count.end()) continue;  // one digit for all
    for (std::size_t d = 1; d < count.size(); ++d) count[d] += count[d - 1];
    for (std::uint32_t f : order) tmp[count[(key[f] >> shift) & 0xffff]++] = f;
    order.swap(tmp);
  }
}

// Planar facets (see mesh_view.h): seeds in order of decreasing area, each grown across the
// `across` edges over the triangles whose corners all lie within kPlanarRelative of the seed's
// plane; then every triangle takes its seed's normal and facing.
void GrowFacets(MeshView& v) {
  const Mesh& mesh = *v.mesh;
  const std::size_t nf = mesh.triangles.size();
  BBox box;
  for (const Vec3& p : mesh.positions) box.Add(p);
  const double eps = box.Empty() ? 0.0 : kPlanarRelative * (box.max - box.min).norm();
  std::vector<std::uint32_t> order;
  order.reserve(nf);
  for (std::uint32_t f = 0; f < nf; ++f)
    if (!v.degenerate[f]) order.push_back(f);
  std::vector<double> area2(nf);
  for (std::uint32_t f : order) area2[f] = v.normals[f].squaredNorm();
  SortByDecreasingArea(order, area2);
  v.facet.assign(nf, kNoFacet);
  v.facetSeed.clear();
  std::vector<std::uint32_t> stack;
  for (std::uint32_t seed : order) {
    if (v.facet[seed] != kNoFacet) continue;
    const auto id = static_cast<std::uint32_t>(v.facetSeed.size());
    v.facetSeed.push_back(seed);
    v.facet[seed] = id;
    const Vec3 n = v.normals[seed].normalized();
    const Vec3 origin = mesh.positions[mesh.triangles[seed][0]];
    auto inPlane = [&](std::uint32_t f) {
      for (std::uint32_t i : mesh.triangles[f])
        if (std::abs(n.dot(mesh.positions[i] - origin)) > eps) return false;
      return true;
    };
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::uint32_t f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t g = v.across[3 * f + k];
        if (g == kNoFace || v.facet[g] != kNoFacet || v.degenerate[g] || !inPlane(g)) continue;
        v.facet[g] = id;
        stack.push_back(g);
      }
    }
  }
  for (std::uint32_t f : order) {
    const std::uint32_t seed = v.facetSeed[v.facet[f]];
    v.normals[f] = v.normals[seed];
    v.facing[f] = v.facing[seed];
  }
}

}  // namespace

EyeFrame EyeOf(const Camera& camera) {
  EyeFrame e;
  e.perspective = camera.IsPerspective();
  e.eye = camera.Eye();
  // Parallel (also oblique): the world direction the projection collapses, d = -L^-1 e_z with
  // L the linear part of clipFromWorld, points toward smaller depth, i.e. toward the eye.
  const Mat3 linear = camera.ClipFromWorld().Matrix().block<3, 3>(0, 0);
  e.towardEye = -(linear.inverse() * Vec3::UnitZ()).normalized();
  return e;
}

int Facing(const EyeFrame& eye, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
  if (eye.perspective) return Orient3d(a, b, c, eye.eye);
  const double d = n.dot(eye.towardEye);
  if (std::abs(d) <= kEdgeOnRelative * n.norm()) return 0;
  return d > 0 ? 1 : -1;
}

MeshView ViewMesh(const Mesh& mesh, const Camera& camera) {
  MeshView v;
  v.mesh = &mesh;
  const EyeFrame eye = EyeOf(camera);
  const std::size_t nf = mesh.triangles.size();
  v.normals.resize(nf);
  v.facing.assign(nf, 0);
  v.degenerate.assign(nf, 0);
  // Per triangle, independent: in parallel chunks for large meshes (internal/parallel.h).
  constexpr std::size_t kChunk = 8192;
  internal::ParallelChunks(nf, kChunk, ThreadsFor(nf, kChunk, 0), [&](unsigned, std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const Triangle& t = mesh.triangles[f];
      const Vec3& a = mesh.positions[t[0]];
      const Vec3& b = mesh.positions[t[1]];
      const Vec3& c = mesh.positions[t[2]];
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || Collinear(a, b, c)) {
        v.degenerate[f] = 1;
        v.normals[f] = Vec3::Zero();
        continue;
      }
      v.normals[f] = (b - a).cross(c - a);
      v.facing[f] = static_cast<std::int8_t>(Facing(eye, a, b, c, v.normals[f]));
    }
  });

  // Weld by exact position so meshes with split vertices (STL) still have topology: canon[i]
  // is the first vertex at i's position (an open-addressing table, linear probing).
  const std::size_t nv = mesh.positions.size();
  std::vector<std::uint32_t> canon(nv);
  {
    std::size_t size = 16;
    while (size < 2 * nv) size *= 2;
    constexpr std::uint32_t kEmpty = 0xffffffffu;
    std::vector<std::uint32_t> table(size, kEmpty);
    const PositionHash hash;
    auto same = [&](const Vec3& a, const Vec3& b) { return a.x() == b.x() && a.y() == b.y() && a.z() == b.z(); };
    for (std::size_t i = 0; i < nv; ++i) {
      const Vec3& p = mesh.positions[i];
      std::size_t slot = hash(p) & (size - 1);
      while (table[slot] != kEmpty && !same(mesh.positions[table[slot]], p)) slot = (slot + 1) & (size - 1);
      if (table[slot] == kEmpty) table[slot] = static_cast<std::uint32_t>(i);
      canon[i] = table[slot];
    }
  }
  struct HalfEdge {
    std::uint32_t lo, hi;  // the canonical ends, smaller first (lo is the bucket)
    std::uint32_t face;
    std::uint32_t a, b;  // original indices, in the triangle's direction
    bool forward;        // canon(a) < canon(b)
    std::uint8_t k;      // the edge from corner k to k + 1 of the triangle
  };
  // Grouped by the smaller canonical end (counting sort), then by (larger end, face) inside
  // each group: the order of sorting by (key, face) with key = (min, max), in linear time.
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    if (v.degenerate[f]) continue;
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) ++start[std::min(canon[t[k]], canon[t[(k + 1) % 3]]) + 1];
  }
  for (std::size_t i = 1; i <= nv; ++i) start[i] += start[i - 1];
  std::vector<HalfEdge> half(start[nv]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < nf; ++f) {
      if (v.degenerate[f]) continue;
      const Triangle& t = mesh.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        const std::uint32_t ca = canon[a], cb = canon[b];
        half[fill[std::min(ca, cb)]++] = {std::min(ca, cb), std::max(ca, cb), static_cast<std::uint32_t>(f), a, b, ca < cb,
                                          static_cast<std::uint8_t>(k)};
      }
    }
  }
  // Each bucket sorted and grouped into edges; buckets in parallel chunks whose edges are
  // joined in bucket order (the serial order).
  auto less = [](const HalfEdge& x, const HalfEdge& y) { return x.hi != y.hi ? x.hi < y.hi : x.face < y.face; };
  constexpr std::size_t kBuckets = 16384;
  const std::size_t chunks = (nv + kBuckets - 1) / kBuckets;
  std::vector<std::vector<ViewEdge>> edges(chunks);
  std::vector<std::uint8_t> closed(chunks, 1);
  v.across.assign(3 * nf, kNoFace);
  ParallelChunks(nv, kBuckets, ThreadsFor(nv, kBuckets, 0), [&](unsigned, std::size_t chunk, std::size_t begin, std::size_t end) {
    std::vector<ViewEdge>& out = edges[chunk];
    out.reserve((start[end] - start[begin]) / 2 + 1);
    for (std::size_t c = begin; c < end; ++c) {
      HalfEdge* first = half.data() + start[c];
      HalfEdge* last = half.data() + start[c + 1];
      if (last - first > 16) {
        std::sort(first, last, less);
      } else {
        for (HalfEdge* i = first + 1; i < last; ++i)  // insertion sort: a vertex has few edges
          for (HalfEdge* j = i; j > first && less(*j, *(j - 1)); --j) std::swap(*j, *(j - 1));
      }
      for (const HalfEdge* i = first; i < last;) {
        const HalfEdge* j = i;
        while (j < last && j->hi == i->hi) ++j;
        ViewEdge e;
        e.a = i->a;
        e.b = i->b;
        e.faceCount = static_cast<std::uint32_t>(j - i);
        e.faces[0] = i->face;
        e.faces[1] = j - i > 1 ? (i + 1)->face : i->face;
        e.consistent = j - i == 2 && i->forward != (i + 1)->forward;
        if (!(e.faceCount == 2 && e.consistent)) {
          closed[chunk] = 0;
        } else {  // each slot belongs to one half-edge: no two chunks write the same one
          v.across[3 * i->face + i->k] = (i + 1)->face;
          v.across[3 * (i + 1)->face + (i + 1)->k] = i->face;
        }
        out.push_back(e);
        i = j;
      }
    }
  });
  v.edges.reserve(half.size() / 2 + 1);
  v.closed = !half.empty();
  for (std::size_t c = 0; c < chunks; ++c) {
    v.edges.insert(v.edges.end(), edges[c].begin(), edges[c].end());
    v.closed = v.closed && closed[c];
  }
  GrowFacets(v);
  if (v.closed) {
    const Mat4 clipFromWorld = camera.ClipFromWorld().Matrix();
    v.cullBackFaces = true;
    for (const Vec3& p : mesh.positions) {
      const Vec4 h = clipFromWorld * Vec4(p.x(), p.y(), p.z(), 1.0);
      if (!(h.w() > 0 && h.z() + h.w() > 0)) {
        v.cullBackFaces = false;
        break;
      }
    }
  }
  return v;
}

}  // namespace gestalt::internal
