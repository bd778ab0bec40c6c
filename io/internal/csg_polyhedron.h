// OpenSCAD's polyhedron(points, faces) as a triangle mesh, with OpenSCAD 2021.01's leniency.
//
// Faces are listed clockwise seen from outside (OpenSCAD's convention); they are reversed,
// repeated corners dropped, and polygons triangulated in the plane of their Newell normal
// (faces with no area are dropped). OpenSCAD then takes the mesh as it is where no boolean
// touches it, and converts it to a Nef polyhedron for booleans only when it is closed and
// consistently oriented ("The given mesh is not closed! Unable to convert to
// CGAL_Nef_Polyhedron." otherwise, and the object is left out). So:
//   - closed and consistently oriented: a valid solid; a component oriented inward is
//     turned outward (what the Nef conversion makes of it, and what its volume means);
//   - closed once its faces are oriented consistently: repaired, but `csgProblem` says
//     why OpenSCAD leaves it out of booleans;
//   - open or non-manifold: no solid; `csgProblem` says why.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

struct PolyhedronMesh {
  Mesh mesh;               // outward triangles (valid only when `closed`)
  bool closed = false;     // closed, 2-manifold and oriented (after repair)
  std::string csgProblem;  // non-empty: OpenSCAD leaves it out of booleans, for this reason
  std::vector<std::string> notes;  // repairs made (faces dropped, orientation changed)
};

PolyhedronMesh BuildPolyhedron(const std::vector<Vec3>& points, const std::vector<std::vector<std::uint32_t>>& faces);

}  // namespace gestalt::internal
