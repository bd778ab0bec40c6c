// Edge classification from the view (lecture 6.2.2 for the contour edges).
//
// Each undirected edge of the non-degenerate triangles (vertices welded by exact position) is
// classified from its triangles: one triangle = boundary; two = silhouette when exactly one
// of them faces the eye (edge-on counts as facing away), else crease when the angle between
// the normals exceeds the threshold (or the faceIds differ and the triangles are not
// coplanar); more than two = crease (non-manifold). Priority: boundary, silhouette, crease.
// Intersection edges come from render/internal/exact_geometry.cpp.
#include "render/edges.h"

#include <cmath>

#include "render/internal/exact_geometry.h"
#include "render/internal/mesh_view.h"
#include "render/internal/predicates.h"

namespace gestalt {
namespace {

// Two neighbouring triangles count as coplanar when the fourth corner lies exactly in the
// plane of the first triangle.
bool Coplanar(const Mesh& m, std::uint32_t f, std::uint32_t g) {
  const Triangle& t = m.triangles[f];
  const Vec3& a = m.positions[t[0]];
  const Vec3& b = m.positions[t[1]];
  const Vec3& c = m.positions[t[2]];
  for (std::uint32_t i : m.triangles[g])
    if (internal::Orient3d(a, b, c, m.positions[i]) != 0) return false;
  return true;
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
      } else if (e.faceCount == 2 && options.silhouettes && e.consistent && (v.facing[f] > 0) != (v.facing[g] > 0)) {
        c = EdgeClass::kSilhouette;
      } else {
        if (!options.creases) continue;
        bool crease = e.faceCount > 2 || !e.consistent;
        if (!crease) {
          const Vec3& nf = v.normals[f];
          const Vec3& ng = v.normals[g];
          crease = nf.dot(ng) < cosCrease * nf.norm() * ng.norm();
          if (!crease && ids && mesh.faceIds[f] != mesh.faceIds[g]) crease = !Coplanar(mesh, f, g);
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
    for (const IntersectionPiece& p : IntersectObjects(objects)) {
      FeatureEdge fe;
      fe.a = p.a;
      fe.b = p.b;
      fe.edgeClass = EdgeClass::kIntersection;
      fe.object = p.objectA;
      fe.faces[0] = p.faceA;
      fe.faces[1] = p.faceB;
      fe.faceObjects[0] = p.objectA;
      fe.faceObjects[1] = p.objectB;
      const MeshView& va = views[p.objectA];
      const MeshView& vb = views[p.objectB];
      fe.culled = (va.cullBackFaces && va.facing[p.faceA] <= 0) || (vb.cullBackFaces && vb.facing[p.faceB] <= 0);
      out.push_back(fe);
    }
  }
  return out;
}

}  // namespace internal
}  // namespace gestalt
