// Edge classification from the view (lecture 6.2.2 for the contour edges).
//
// Each undirected edge of the non-degenerate triangles (vertices welded by exact position) is
// classified from its triangles and their planar facets (render/internal/mesh_view.h): one
// triangle = boundary; two of one facet = not drawn; two of two facets = silhouette when
// exactly one facet faces the eye (edge-on counts as facing away), else crease when the angle
// between the facets' normals exceeds the threshold (or the faceIds differ); more than two =
// crease (non-manifold). Priority: boundary, silhouette, crease.
// Intersection edges come from render/internal/exact_geometry.cpp; one is culled (hidden
// without a test) when every triangle of either object it lies on faces away, counting both
// triangles of an object's edge when the piece runs along that edge.
#include "render/edges.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "render/internal/exact_geometry.h"
#include "render/internal/mesh_view.h"

namespace gestalt {
namespace {

// An undirected segment as a key: its end points, the smaller one first.
std::array<double, 6> EdgeKey(const Vec3& a, const Vec3& b) {
  const bool swap = std::lexicographical_compare(b.data(), b.data() + 3, a.data(), a.data() + 3);
  const Vec3& lo = swap ? b : a;
  const Vec3& hi = swap ? a : b;
  return {lo.x() + 0.0, lo.y() + 0.0, lo.z() + 0.0, hi.x() + 0.0, hi.y() + 0.0, hi.z() + 0.0};
}

// The edge k of triangle f that both points lie on within rounding (1e-12 of its length), or
// -1: an intersection piece computed with rounded end points along an edge of f that the
// exact side tests did not find lying in the other plane (corners that coincide only up to
// rounding, as the tyre pieces of the wheel do).
int NearEdge(const Mesh& m, std::uint32_t f, const Vec3& p, const Vec3& q) {
  constexpr double kRelative = 1e-12;
  const Triangle& t = m.triangles[f];
  for (int k = 0; k < 3; ++k) {
    const Vec3& u = m.positions[t[k]];
    const Vec3 d = m.positions[t[(k + 1) % 3]] - u;
    const double limit = kRelative * d.squaredNorm();
    if ((p - u).cross(d).norm() <= limit && (q - u).cross(d).norm() <= limit) return k;
  }
  return -1;
}

}  // namespace

std::vector<FeatureEdge> FeatureEdges(const std::vector<const Mesh*>& objects, const Camera& camera,
                                      const EdgeOptions& options) {
  std::vector<internal::MeshView> views;
  views.reserve(objects.size());
  for (const Mesh* mesh : objects) {
    mesh->CheckIndices("FeatureEdges");
    views.push_back(internal::ViewMesh(*mesh, camera));
  }
  return internal::ClassifyEdges(views, options);
}

namespace internal {

std::vector<FeatureEdge> ClassifyEdges(const std::vector<MeshView>& views, const EdgeOptions& options) {
  std::vector<FeatureEdge> out;
  const double cosCrease = std::cos(options.creaseAngle);
  std::vector<const Mesh*> objects;
  for (const MeshView& v : views) objects.push_back(v.mesh);
  for (std::uint32_t o = 0; o < views.size(); ++o) {
    const Mesh& mesh = *objects[o];
    const MeshView& v = views[o];
    const bool ids = options.creasesAtFaceIds && mesh.faceIds.size() == mesh.triangles.size();
    for (const ViewEdge& e : v.edges) {
      const std::uint32_t f = e.faces[0], g = e.faces[1];
      EdgeClass c;
      if (e.faceCount == 1) {
        if (!options.boundaries) continue;
        c = EdgeClass::kBoundary;
      } else if (e.faceCount == 2 && e.consistent && v.facet[f] == v.facet[g]) {
        continue;  // inside a planar facet
      } else if (e.faceCount == 2 && options.silhouettes && e.consistent && (v.facing[f] > 0) != (v.facing[g] > 0)) {
        c = EdgeClass::kSilhouette;
      } else {
        if (!options.creases) continue;
        bool crease = e.faceCount > 2 || !e.consistent;
        if (!crease) {
          const Vec3& nf = v.normals[f];
          const Vec3& ng = v.normals[g];
          crease = nf.dot(ng) < cosCrease * nf.norm() * ng.norm();
          if (!crease && ids) crease = mesh.faceIds[f] != mesh.faceIds[g];  // of two facets here
        }
        if (!crease) continue;
        c = EdgeClass::kCrease;
      }
      FeatureEdge fe;
      fe.a = mesh.positions[e.a];
      fe.b = mesh.positions[e.b];
      fe.edgeClass = c;
      fe.object = o;
      fe.faces[0] = f;
      fe.faces[1] = e.faceCount > 1 ? g : kNoFace;
      fe.faceObjects[0] = fe.faceObjects[1] = o;
      fe.culled = v.cullBackFaces && v.facing[f] <= 0 && v.facing[g] <= 0;
      out.push_back(fe);
    }
  }
  if (options.intersections && objects.size() > 1) {
    // An intersection piece can run along an edge of one object (that edge lies in the other
    // object's triangle plane), where it lies on both triangles of the edge. It is culled by
    // that object only when both face away; otherwise it is recorded on the facing one (so it
    // is exempt from hiding by it, and the other, facing away, occludes nothing).
    std::map<std::array<double, 6>, std::size_t> drawn;  // own edges of the objects, by end points
    for (std::size_t i = 0; i < out.size(); ++i) drawn.emplace(EdgeKey(out[i].a, out[i].b), i);
    Vec3 p0, p1;  // the current piece
    auto onFacing = [&](std::uint32_t object, std::uint32_t& face, int edge) {
      const MeshView& v = views[object];
      if (!v.cullBackFaces) return true;  // nothing is culled: every triangle occludes
      if (v.facing[face] > 0) return true;
      if (edge < 0) edge = NearEdge(*v.mesh, face, p0, p1);
      if (edge < 0) return false;
      const std::uint32_t g = v.across[3 * face + edge];
      if (g == kNoFace || v.facing[g] <= 0) return false;
      face = g;
      return true;
    };
    for (const IntersectionPiece& p : IntersectObjects(objects)) {
      p0 = p.a;
      p1 = p.b;
      FeatureEdge fe;
      fe.a = p.a;
      fe.b = p.b;
      fe.edgeClass = EdgeClass::kIntersection;
      fe.object = p.objectA;
      fe.faces[0] = p.faceA;
      fe.faces[1] = p.faceB;
      fe.faceObjects[0] = p.objectA;
      fe.faceObjects[1] = p.objectB;
      const bool facingA = onFacing(p.objectA, fe.faces[0], p.edgeA);
      const bool facingB = onFacing(p.objectB, fe.faces[1], p.edgeB);
      fe.culled = !facingA || !facingB;
      // A piece that is exactly one of the objects' own drawn edges is drawn once, as that
      // edge (hidden without a test only when both say so).
      const auto found = drawn.find(EdgeKey(fe.a, fe.b));
      if (found != drawn.end()) {
        FeatureEdge& own = out[found->second];
        own.culled = own.culled && fe.culled;
        continue;
      }
      out.push_back(fe);
    }
  }
  return out;
}

}  // namespace internal
}  // namespace gestalt
