// Hidden-line removal for polygon scenes (lecture 6.2.1, algorithm 6.9) with the polyhedron
// optimisations of 6.2.2 and the cell raster of 6.1.2.
//
// Screen space. Every point is mapped by the camera to (pixel x, pixel y, normalized depth).
// The map is projective, so straight edges stay straight and planes stay planes, and a
// perspective view becomes a parallel one along the depth axis: "behind a triangle" is
// "deeper than its plane at the same pixel". An edge is parametrized by mu in [0, 1] along its
// clipped screen segment.
//
// For an edge s and a candidate triangle T (not on one of s's own planar facets, which
// contain s: render/internal/mesh_view.h):
//   1. the part of s behind T's plane (6.2.1, sub-problem 1), the plane of T's facet, i.e. of
//      its seed triangle (a sliver's own plane is rounding noise). The signs at the end points
//      are exact: orient3d of the world points against the seed's corners, compared with the
//      side the eye is on (the facet's facing). An edge lying in the seed's plane is therefore
//      never behind it, and an end point on it within rounding is behind only by a piece of
//      rounding size (dropped with minPiece). The crossing parameter, needed only when the
//      signs differ strictly, comes from the screen-space depths.
//   2. the part of s inside T's projection (sub-problem 2): the intersection of the three
//      closed half-planes of T's edges, each sign again exact (orient2d on the projected
//      points; shared vertices project to identical doubles, so triangles that share an edge
//      share it exactly in the image and leave no crack). Closed: an edge running exactly
//      along the projected border of a triangle that lies in front of it is hidden (it is
//      drawn by that border).
//   3. the intersection of both is inserted into s's interval set (6.10).
// Back-face culling (6.2.2): on a closed mesh only front-facing triangles occlude, and edges
// with no front-facing triangle are hidden without a test. Candidates come from a cell raster
// over the image region of the edges (6.1.2, method II: each triangle in the cells it
// touches, row by row), sized to about one triangle per cell; only cells that some edge
// passes through are filled, so triangles far from every edge are never stored. A candidate
// whose nearest corner is deeper than the edge's deepest point is skipped before any exact
// test (it hides nothing: inside its image its plane is at least that deep).
//
// Speed without changing the result: the candidate set only needs to contain every triangle
// that hides a part, and merging intervals is order-independent, so the raster's resolution,
// the cells kept and the order of the tests do not change a single piece. Edges are tested
// in parallel chunks whose pieces are joined in edge order (the result equals the serial one
// exactly; tests/render/vector_hlr_test.cpp).
//
// Clipping: edges are clipped to the view volume in homogeneous coordinates (Liang-Barsky on
// the six planes, a private helper here; render/clip.h is the general module), occluding
// triangles to the near plane only (Sutherland-Hodgman, one plane), so the eye may stand
// inside or next to the model.
#include "render/hidden_line.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>

#include "kernel/core/progress.h"
#include "render/internal/cell_raster.h"
#include "render/internal/interval_set.h"
#include "render/internal/mesh_view.h"
#include "render/internal/parallel.h"
#include "render/internal/predicates.h"

namespace gestalt {
namespace {

using internal::Orient2d;
using internal::Orient3d;

// Screen-depth margin of the early rejection by depth (normalized depth spans [-1, 1]).
constexpr double kDepthMargin = 1e-9;

// Maps world points to screen space: clip = clipFromWorld p, then the divide by w and the
// camera's viewport (pixelFromClip, affine).
struct ScreenMap {
  Mat4 clipFromWorld;
  Mat4 pixelFromClip;

  explicit ScreenMap(const Camera& camera)
      : clipFromWorld(camera.ClipFromWorld().Matrix()), pixelFromClip(camera.PixelFromClip().Matrix()) {}

  Vec4 Clip(const Vec3& p) const { return clipFromWorld * Vec4(p.x(), p.y(), p.z(), 1.0); }
  Vec3 Screen(const Vec4& h) const {
    const Vec4 ndc(h.x() / h.w(), h.y() / h.w(), h.z() / h.w(), 1.0);
    return (pixelFromClip * ndc).head<3>();
  }
};

// Liang-Barsky in homogeneous coordinates: the parameter range [t0, t1] of a -> b inside the
// view volume -w <= x, y, z <= w. False when nothing is left.
bool ClipSegment(const Vec4& a, const Vec4& b, double& t0, double& t1) {
  constexpr double xLimit = 1.0, yLimit = 1.0;
  t0 = 0.0;
  t1 = 1.0;
  // Each plane as a linear form d(h) >= 0.
  auto plane = [&](double da, double db) {
    if (da < 0 && db < 0) return false;
    if (da >= 0 && db >= 0) return true;
    const double t = da / (da - db);
    if (da < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    return t0 <= t1;
  };
  return plane(xLimit * a.w() - a.x(), xLimit * b.w() - b.x()) && plane(xLimit * a.w() + a.x(), xLimit * b.w() + b.x()) &&
         plane(yLimit * a.w() - a.y(), yLimit * b.w() - b.y()) && plane(yLimit * a.w() + a.y(), yLimit * b.w() + b.y()) &&
         plane(a.w() - a.z(), b.w() - b.z()) && plane(a.w() + a.z(), b.w() + b.z()) && t0 < t1;
}

// A triangle that may hide edges, as it appears in the image.
struct Occluder {
  std::uint32_t object;
  std::uint32_t face;
  std::uint32_t facet;    // planar facet of the view (render/internal/mesh_view.h)
  std::uint32_t seed;     // the facet's seed triangle: its plane decides "behind"
  int count;              // 3, or 4 after near-plane clipping
  Vec2 p[4];              // convex, counter-clockwise in (x, y) as stored
  Vec3 plane;             // screen depth = plane.x() * x + plane.y() * y + plane.z()
  std::int8_t eyeSide;    // sign of orient3d(corners, eye side): which side is "in front"
  double zmin;            // smallest screen depth of the corners
  std::pair<Vec2, Vec2> box;  // image bounding box
};

// The screen-space depth plane through three screen points (non-degenerate projection).
Vec3 DepthPlane(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  // n . (p - a) = 0  =>  z = a.z - (n.x (x - a.x) + n.y (y - a.y)) / n.z
  return {-n.x() / n.z(), -n.y() / n.z(), a.z() + (n.x() * a.x() + n.y() * a.y()) / n.z()};
}

struct Scene {
  std::vector<const Mesh*> objects;
  std::vector<internal::MeshView> views;
  std::vector<Occluder> occluders;
};

// The triangles of a view that may occlude: facing ones (all non-degenerate ones of an open
// mesh).
bool MayOcclude(const internal::MeshView& view, std::uint32_t f) {
  const int facing = view.facing[f];
  return !view.degenerate[f] && facing != 0 && !(view.cullBackFaces && facing < 0);
}

// Occluders of one object: the triangles that may occlude, clipped to the near plane,
// projected; edge-on and zero-area projections are dropped, and so are those that touch no
// cell of `raster` an edge passes through (they are never candidates: at 1M triangles most
// of them, and making them cost more time and memory than the tests). Each vertex is mapped
// once. Parallel chunks (`threads`) joined in triangle order.
void AddOccluders(std::uint32_t object, const internal::MeshView& view, const ScreenMap& map, int threads,
                  const internal::CellRaster& raster, std::vector<Occluder>& out) {
  constexpr std::size_t kChunk = 8192;
  const Mesh& mesh = *view.mesh;
  std::vector<Vec4> clip(mesh.positions.size());
  std::vector<Vec3> screen(mesh.positions.size());
  std::vector<std::uint8_t> front(mesh.positions.size());  // w > 0 and in front of the near plane
  const std::size_t nv = mesh.positions.size(), nf = mesh.triangles.size();
  internal::ParallelChunks(nv, kChunk, internal::ThreadsFor(nv, kChunk, threads),
                           [&](unsigned, std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      clip[i] = map.Clip(mesh.positions[i]);
      front[i] = clip[i].w() + clip[i].z() >= 0 && clip[i].w() > 0;
      if (front[i]) screen[i] = map.Screen(clip[i]);
    }
  });
  std::vector<std::vector<Occluder>> pieces((nf + kChunk - 1) / kChunk);
  internal::ParallelChunks(nf, kChunk, internal::ThreadsFor(nf, kChunk, threads),
                           [&](unsigned, std::size_t chunk, std::size_t begin, std::size_t end) {
    for (std::uint32_t f = static_cast<std::uint32_t>(begin); f < end; ++f) {
      if (!MayOcclude(view, f)) continue;
      const Triangle& t = mesh.triangles[f];
      Occluder o;
      o.object = object;
      o.face = f;
      o.facet = view.facet[f];
      o.seed = view.facetSeed[o.facet];
      Vec3 s[4];
      if (front[t[0]] && front[t[1]] && front[t[2]]) {
        o.count = 3;
        for (int k = 0; k < 3; ++k) s[k] = screen[t[k]], o.p[k] = s[k].head<2>();
      } else {
        // Sutherland-Hodgman against the near plane w + z >= 0.
        Vec4 poly[4];
        int n = 0;
        for (int k = 0; k < 3; ++k) {
          const Vec4& a = clip[t[k]];
          const Vec4& b = clip[t[(k + 1) % 3]];
          const double da = a.w() + a.z(), db = b.w() + b.z();
          if (da >= 0) poly[n++] = a;
          if ((da >= 0) != (db >= 0)) poly[n++] = a + (da / (da - db)) * (b - a);
        }
        if (n < 3) continue;
        o.count = n;
        bool ok = true;
        for (int k = 0; k < n && ok; ++k) {
          ok = poly[k].w() > 0;
          if (ok) s[k] = map.Screen(poly[k]), o.p[k] = s[k].head<2>();
        }
        if (!ok) continue;
      }
      if (!raster.Touches(std::span<const Vec2>(o.p, o.count))) continue;
      Vec2 mn = o.p[0], mx = o.p[0];
      for (int k = 1; k < o.count; ++k) mn = mn.cwiseMin(o.p[k]), mx = mx.cwiseMax(o.p[k]);
      const int orient = Orient2d(o.p[0], o.p[1], o.p[2]);
      if (orient == 0) continue;  // edge-on in the image: covers no area
      if (orient < 0) std::reverse(o.p, o.p + o.count), std::reverse(s, s + o.count);
      o.plane = DepthPlane(s[0], s[1], s[2]);
      if (!o.plane.allFinite()) continue;
      o.eyeSide = static_cast<std::int8_t>(view.facing[f]);
      o.zmin = s[0].z();
      for (int k = 1; k < o.count; ++k) o.zmin = std::min(o.zmin, s[k].z());
      o.box = {mn, mx};
      pieces[chunk].push_back(o);
    }
  });
  for (const auto& p : pieces) out.insert(out.end(), p.begin(), p.end());
}

// The parameter range of the screen segment s0 -> s1 that `o` hides, or false.
// w0, w1: the world points of the segment's ends (for the exact side tests).
bool Covered(const Occluder& o, const Mesh& mesh, const Vec3& w0, const Vec3& w1, const Vec3& s0, const Vec3& s1,
             double& lo, double& hi) {
  // 1. Behind the plane (of the facet: a sliver's own plane is rounding noise). side * eyeSide
  // < 0 means behind.
  const Triangle& t = mesh.triangles[o.seed];
  const Vec3& a = mesh.positions[t[0]];
  const Vec3& b = mesh.positions[t[1]];
  const Vec3& c = mesh.positions[t[2]];
  const int b0 = -Orient3d(a, b, c, w0) * o.eyeSide;  // > 0: behind
  const int b1 = -Orient3d(a, b, c, w1) * o.eyeSide;
  if (b0 <= 0 && b1 <= 0) return false;
  lo = 0.0;
  hi = 1.0;
  if (b0 <= 0 || b1 <= 0) {
    double mu;
    if (b0 == 0) mu = 0.0;
    else if (b1 == 0) mu = 1.0;
    else {
      const double d0 = s0.z() - (o.plane.x() * s0.x() + o.plane.y() * s0.y() + o.plane.z());
      const double d1 = s1.z() - (o.plane.x() * s1.x() + o.plane.y() * s1.y() + o.plane.z());
      mu = (d0 - d1) != 0.0 ? std::clamp(d0 / (d0 - d1), 0.0, 1.0) : 0.5;
    }
    if (b0 > 0) hi = mu;
    else lo = mu;
  }
  // 2. Inside the projection: the closed half-planes left of each edge.
  const Vec2 p0 = s0.head<2>(), p1 = s1.head<2>();
  for (int k = 0; k < o.count && lo < hi; ++k) {
    const Vec2& q = o.p[k];
    const Vec2& r = o.p[(k + 1) % o.count];
    const int f0 = Orient2d(q, r, p0);
    const int f1 = Orient2d(q, r, p1);
    if (f0 >= 0 && f1 >= 0) continue;
    if (f0 < 0 && f1 < 0) return false;
    double mu;
    if (f0 == 0) mu = 0.0;
    else if (f1 == 0) mu = 1.0;
    else {
      const Vec2 e = r - q;
      const double g0 = e.x() * (p0.y() - q.y()) - e.y() * (p0.x() - q.x());
      const double g1 = e.x() * (p1.y() - q.y()) - e.y() * (p1.x() - q.x());
      mu = std::clamp(g0 / (g0 - g1), 0.0, 1.0);
    }
    if (f0 < 0) lo = std::max(lo, mu);
    else hi = std::min(hi, mu);
  }
  return lo < hi;
}

Vec3 Lerp(const Vec3& a, const Vec3& b, double t) { return t == 0.0 ? a : (t == 1.0 ? b : Vec3(a + t * (b - a))); }

}  // namespace

std::vector<ScreenSegment> HiddenLineSegments(const std::vector<const Mesh*>& objects, const Camera& camera,
                                              const HiddenLineOptions& options) {
  Scene scene;
  scene.objects = objects;
  for (const Mesh* mesh : objects) {
    mesh->CheckIndices("HiddenLineSegments");
    scene.views.push_back(internal::ViewMesh(*mesh, camera));
  }
  const std::vector<FeatureEdge> edges = internal::ClassifyEdges(scene.views, options.edges);
  const ScreenMap map(camera);

  // Clip and project the edges.
  struct Work {
    std::uint32_t edge;
    Vec3 w0, w1;  // world end points after clipping
    Vec3 s0, s1;  // screen end points
  };
  std::vector<Work> work;
  std::vector<ScreenSegment> out;
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (std::uint32_t i = 0; i < edges.size(); ++i) {
    const FeatureEdge& e = edges[i];
    const Vec4 ha = map.Clip(e.a), hb = map.Clip(e.b);
    double t0, t1;
    if (!ClipSegment(ha, hb, t0, t1)) continue;
    Work w{i, Lerp(e.a, e.b, t0), Lerp(e.a, e.b, t1), {}, {}};
    w.s0 = map.Screen(t0 == 0.0 ? ha : Vec4(ha + t0 * (hb - ha)));
    w.s1 = map.Screen(t1 == 1.0 ? hb : Vec4(ha + t1 * (hb - ha)));
    if (w.s0.head<2>() == w.s1.head<2>()) continue;  // seen end-on: a point
    if (e.culled) {
      if (options.keepHidden) out.push_back({w.s0, w.s1, LineKind::kHidden, e.edgeClass, e.object});
      continue;
    }
    lo = lo.cwiseMin(w.s0.head<2>()).cwiseMin(w.s1.head<2>());
    hi = hi.cwiseMax(w.s0.head<2>()).cwiseMax(w.s1.head<2>());
    work.push_back(w);
  }
  if (work.empty()) return out;

  // The cell raster over the edges' image region, about one candidate occluder per cell;
  // only the cells the edges pass through are kept (an occluder touching none of them is
  // never a candidate).
  std::size_t candidates = 0;
  for (const internal::MeshView& v : scene.views)
    for (std::uint32_t f = 0; f < v.facing.size(); ++f) candidates += MayOcclude(v, f);
  int cells = options.cellsPerAxis;
  if (cells <= 0) cells = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(candidates))), 1, 2048);
  const Vec2 extent = (hi - lo).cwiseMax(Vec2(1e-9, 1e-9));
  const double aspect = extent.x() / extent.y();
  const int nx = std::clamp(static_cast<int>(std::lround(cells * std::sqrt(aspect))), 1, 4096);
  const int ny = std::clamp(static_cast<int>(std::lround(cells / std::sqrt(aspect))), 1, 4096);
  internal::CellRaster raster(lo, hi, nx, ny);
  for (const Work& w : work) raster.Mark(w.s0.head<2>(), w.s1.head<2>());
  for (std::uint32_t o = 0; o < objects.size(); ++o) AddOccluders(o, scene.views[o], map, options.threads, raster, scene.occluders);
  const std::vector<Occluder>& occ = scene.occluders;
  raster.Fill(occ.size(), [&](std::size_t i) { return std::span<const Vec2>(occ[i].p, occ[i].count); });

  auto facetOf = [&](std::uint32_t object, std::uint32_t face) {
    return face == kNoFace ? internal::kNoFacet : scene.views[object].facet[face];
  };
  // One edge against its candidates: `stamp` marks the occluders already tried for edge wi,
  // `hidden` is scratch; the pieces go to `dst`.
  auto testEdge = [&](std::uint32_t wi, std::vector<std::uint32_t>& stamp, internal::IntervalSet& hidden,
                      std::vector<ScreenSegment>& dst) {
    const Work& w = work[wi];
    const FeatureEdge& e = edges[w.edge];
    const Vec2 p0 = w.s0.head<2>(), p1 = w.s1.head<2>();
    const Vec2 bmin = p0.cwiseMin(p1), bmax = p0.cwiseMax(p1);
    // An occluder whose nearest corner is deeper than the edge's deepest point hides none
    // of it (inside its image its plane is at least that deep); the margin is far above the
    // rounding of the projection (~1e-15), so the exact tests decide everything closer.
    const double zmax = std::max(w.s0.z(), w.s1.z()) + kDepthMargin;
    const double minPiece = options.minPiece;
    hidden.Clear();
    bool full = false;
    raster.ForSegment(p0, p1, [&](std::uint32_t k) {
      if (full || stamp[k] == wi) return;
      stamp[k] = wi;
      const Occluder& o = occ[k];
      if (o.zmin > zmax) return;
      if ((o.box.second.array() < bmin.array()).any() || (o.box.first.array() > bmax.array()).any()) return;
      if ((o.object == e.faceObjects[0] && o.facet == facetOf(e.faceObjects[0], e.faces[0])) ||
          (o.object == e.faceObjects[1] && o.facet == facetOf(e.faceObjects[1], e.faces[1])))
        return;  // never hidden by its own facets
      double a, b;
      if (!Covered(o, *objects[o.object], w.w0, w.w1, w.s0, w.s1, a, b) || b - a <= minPiece) return;
      hidden.Insert(a, b);
      full = hidden.Covers(0.0, 1.0);
    });
    // Emit the complement (visible) and the set (hidden), dropping slivers.
    double at = 0.0;
    auto emit = [&](double a, double b, LineKind kind) {
      if (b - a <= minPiece) return;
      dst.push_back({Lerp(w.s0, w.s1, a), Lerp(w.s0, w.s1, b), kind, e.edgeClass, e.object});
    };
    for (const auto& [a, b] : hidden.Intervals()) {
      emit(at, a, LineKind::kVisible);
      if (options.keepHidden) emit(a, b, LineKind::kHidden);
      at = b;
    }
    emit(at, 1.0, LineKind::kVisible);
  };

  // The edges in chunks (internal/parallel.h); each chunk's pieces are kept apart and joined
  // in chunk order, so the result is the serial one whatever the threads.
  constexpr std::size_t kChunk = 64;
  const unsigned threads = internal::ThreadsFor(work.size(), kChunk, options.threads);
  struct Scratch {
    std::vector<std::uint32_t> stamp;
    internal::IntervalSet hidden;
  };
  std::vector<Scratch> scratch(threads);
  const bool serial = threads == 1;
  std::vector<std::vector<ScreenSegment>> pieces(serial ? 0 : (work.size() + kChunk - 1) / kChunk);
  // Cancellation (kernel/core/progress.h): the caller's thread (worker 0) polls its listener,
  // every worker skips its chunks once cancelled (no exception crosses a std::thread), and the
  // checkpoint after the loop throws Cancelled.
  ProgressStage stage("hidden lines", work.size());
  internal::ParallelChunks(work.size(), kChunk, threads, [&](unsigned t, std::size_t c, std::size_t begin, std::size_t end) {
    stage.Add(end - begin);
    if (t == 0) {
      try {
        Checkpoint();
      } catch (const Cancelled&) {
      }
    }
    if (CancelRequested()) return;
    Scratch& s = scratch[t];
    if (s.stamp.empty()) s.stamp.assign(occ.size(), 0xffffffffu);
    for (std::size_t wi = begin; wi < end; ++wi)
      testEdge(static_cast<std::uint32_t>(wi), s.stamp, s.hidden, serial ? out : pieces[c]);
  });
  Checkpoint();
  std::size_t total = out.size();
  for (const auto& p : pieces) total += p.size();
  out.reserve(total);
  for (const auto& p : pieces) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Drawing SegmentsToDrawing(const std::vector<ScreenSegment>& segments, int width, int height,
                          std::size_t objectCount, bool chain) {
  Drawing d;
  d.width = width;
  d.height = height;
  for (std::size_t i = 0; i < objectCount; ++i) d.objects.push_back("object-" + std::to_string(i));
  if (!chain) {
    for (const ScreenSegment& s : segments)
      d.lines.push_back({{s.a.head<2>(), s.b.head<2>()}, s.kind, s.edgeClass, s.object});
    return d;
  }
  // Group by (object, kind, class), then walk end points that match exactly.
  auto groupKey = [](const ScreenSegment& s) {
    return (std::uint64_t{s.object} << 16) | (std::uint64_t(s.kind) << 8) | std::uint64_t(s.edgeClass);
  };
  std::vector<std::uint32_t> order(segments.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t x, std::uint32_t y) { return groupKey(segments[x]) < groupKey(segments[y]); });
  struct PointHash {
    std::size_t operator()(const std::pair<double, double>& p) const {
      std::uint64_t a, b;
      std::memcpy(&a, &p.first, 8);
      std::memcpy(&b, &p.second, 8);
      return static_cast<std::size_t>((a * 0x9E3779B97F4A7C15ull) ^ (b + 0x632BE59BD9B4E019ull + (a << 6)));
    }
  };
  std::vector<char> used(segments.size(), 0);
  for (std::size_t g = 0; g < order.size();) {
    std::size_t h = g;
    while (h < order.size() && groupKey(segments[order[h]]) == groupKey(segments[order[g]])) ++h;
    std::unordered_multimap<std::pair<double, double>, std::uint32_t, PointHash> ends;
    ends.reserve(2 * (h - g));
    auto key = [](const Vec3& p) { return std::make_pair(p.x() + 0.0, p.y() + 0.0); };
    for (std::size_t k = g; k < h; ++k) {
      ends.emplace(key(segments[order[k]].a), order[k]);
      ends.emplace(key(segments[order[k]].b), order[k]);
    }
    // The far end of an unused segment touching p, or false.
    auto next = [&](const Vec3& p, Vec3& far) {
      auto [it, last] = ends.equal_range(key(p));
      for (; it != last; ++it) {
        if (used[it->second]) continue;
        used[it->second] = 1;
        const ScreenSegment& s = segments[it->second];
        far = key(s.a) == key(p) ? s.b : s.a;
        return true;
      }
      return false;
    };
    for (std::size_t k = g; k < h; ++k) {
      const std::uint32_t i = order[k];
      if (used[i]) continue;
      used[i] = 1;
      const ScreenSegment& s = segments[i];
      std::vector<Vec2> forward{s.a.head<2>(), s.b.head<2>()};
      Vec3 at = s.b, far;
      while (next(at, far)) forward.push_back(far.head<2>()), at = far;
      std::vector<Vec2> backward;
      at = s.a;
      while (next(at, far)) backward.push_back(far.head<2>()), at = far;
      Polyline line{{}, s.kind, s.edgeClass, s.object};
      line.points.assign(backward.rbegin(), backward.rend());
      line.points.insert(line.points.end(), forward.begin(), forward.end());
      d.lines.push_back(std::move(line));
    }
    g = h;
  }
  return d;
}

Drawing HiddenLineDrawing(const std::vector<const Mesh*>& objects, const Camera& camera,
                          const HiddenLineOptions& options) {
  return SegmentsToDrawing(HiddenLineSegments(objects, camera, options), camera.Width(), camera.Height(),
                           objects.size(), options.chain);
}

Drawing HiddenLineDrawing(const Mesh& mesh, const Camera& camera, const HiddenLineOptions& options) {
  return HiddenLineDrawing(std::vector<const Mesh*>{&mesh}, camera, options);
}

}  // namespace gestalt
