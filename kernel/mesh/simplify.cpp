// Simplification under a Hausdorff bound (simplify.h); OpenMesh lives only in this file.
#include "kernel/mesh/simplify.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModHausdorffT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

OMesh ToOpenMesh(const Mesh& mesh) {
  omerr().disable();  // add_face reports a complex vertex on stderr; the copy below handles it
  OMesh om;
  std::vector<OMesh::VertexHandle> vh;
  vh.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) vh.push_back(om.add_vertex(OMesh::Point(p.x(), p.y(), p.z())));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // a repeated corner: no face
    if (om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid()) continue;
    // A non-manifold edge or vertex (OpenMesh holds manifolds only): the triangle gets its own
    // copies of its corners, so it stays where it is, unconnected (its corners are then boundary
    // vertices, which the decimater collapses only along the boundary).
    OMesh::VertexHandle c[3];
    for (int k = 0; k < 3; ++k) c[k] = om.add_vertex(om.point(vh[t[k]]));
    if (!om.add_face(c[0], c[1], c[2]).is_valid()) {
      throw GeometryError("Simplify: triangle " + std::to_string(i) + " cannot be added to the OpenMesh mesh");
    }
  }
  return om;
}

Mesh FromOpenMesh(OMesh& om) {
  om.garbage_collection();
  Mesh out;
  out.positions.reserve(om.n_vertices());
  for (const auto v : om.vertices()) {
    const OMesh::Point& p = om.point(v);
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  out.triangles.reserve(om.n_faces());
  for (const auto f : om.faces()) {
    Triangle t{};
    int k = 0;
    for (const auto v : om.fv_range(f)) t[k++] = static_cast<std::uint32_t>(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

Mesh Decimate(const Mesh& input, double workingTolerance, const SimplifyOptions& o) {
  OMesh om = ToOpenMesh(input);
  om.request_face_normals();
  om.update_face_normals();
  // Sharp edges (dihedral angle above o.featureAngleDeg) keep their vertices: the vertex-to-face
  // test cannot see that moving a crease vertex within one face's plane changes the other face.
  const double cosFeature = std::cos(o.featureAngleDeg * 3.14159265358979323846 / 180.0);
  for (const auto e : om.edges()) {
    if (om.is_boundary(e)) continue;
    const auto h = om.halfedge_handle(e, 0);
    const OMesh::Normal n0 = om.normal(om.face_handle(h)), n1 = om.normal(om.opposite_face_handle(h));
    if (OpenMesh::dot(n0, n1) < cosFeature) {
      om.status(om.from_vertex_handle(h)).set_locked(true);
      om.status(om.to_vertex_handle(h)).set_locked(true);
    }
  }
  OpenMesh::Decimater::DecimaterT<OMesh> decimater(om);
  OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
  OpenMesh::Decimater::ModHausdorffT<OMesh>::Handle hausdorff;
  OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle flipping;
  decimater.add(quadric);
  decimater.add(hausdorff);
  decimater.add(flipping);
  decimater.module(quadric).unset_max_err();
  decimater.module(hausdorff).set_tolerance(workingTolerance);
  decimater.module(flipping).set_max_normal_deviation(o.maxNormalDeviationDeg);
  decimater.initialize();
  if (o.targetTriangles > 0) {
    decimater.decimate_to_faces(0, o.targetTriangles);
  } else {
    decimater.decimate();
  }
  return FromOpenMesh(om);
}

}  // namespace

SimplifyResult Simplify(const Mesh& mesh, const SimplifyOptions& o) {
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance)) throw InvalidInput("Simplify: the tolerance must be positive and finite");
  if (mesh.triangles.empty()) throw InvalidInput("Simplify: the mesh has no triangles");
  mesh.CheckIndices("Simplify");
  for (const Vec3& p : mesh.positions)
    if (!p.allFinite()) throw InvalidInput("Simplify: a vertex is not finite");
  const bool inputValid = Validate(mesh).ValidSolid();
  HausdorffOptions ho;
  ho.relativeError = 0.0;
  ho.absoluteError = 0.05 * o.tolerance;  // the bracket is narrow against the bound it is checked with
  SimplifyResult result;
  double working = o.tolerance;
  for (int round = 1; round <= kMaxSimplifyRounds; ++round) {
    Mesh candidate = Decimate(mesh, working, o);
    result.rounds = round;
    const HausdorffResult h =
        candidate.triangles.empty() ? HausdorffResult{} : SymmetricHausdorff(mesh, candidate, ho);
    const bool within = !candidate.triangles.empty() && h.upper <= o.tolerance;
    // Next working tolerance: scaled by how far the measured bound overshot (the vertex-to-face
    // measure of OpenMesh's module sees less than the surface distance), by 0.9 at least; halved
    // after an invalid result.
    const double next = within || candidate.triangles.empty() ? 0.5 * working
                                                              : working * std::clamp(0.9 * o.tolerance / h.upper, 0.1, 0.9);
    if (!within || (inputValid && !Validate(candidate).ValidSolid())) {
      working = next;
      continue;
    }
    const bool valid = inputValid || Validate(candidate).ValidSolid();
    result.mesh = std::move(candidate);
    result.hausdorffUpper = h.upper;
    result.hausdorffLower = h.lower;
    result.workingTolerance = working;
    result.valid = valid;
    return result;
  }
  // No round met the bound: the input itself (distance 0).
  result.mesh = mesh;
  result.mesh.normals.clear();
  result.mesh.faceIds.clear();
  result.valid = inputValid;
  result.workingTolerance = 0.0;
  return result;
}

}  // namespace gestalt
