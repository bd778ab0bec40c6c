// Measures of a mesh: area, enclosed volume, centroid, topology (Euler characteristic, genus).
#pragma once

#include <cstddef>

#include "kernel/mesh/mesh.h"

namespace gestalt {

double Area(const Mesh& mesh);
// Signed volume by the divergence theorem (sum of signed tetrahedra to the bbox centre, for
// accuracy far from the origin). Positive for a closed outward-oriented mesh; meaningless for
// an open one.
double SignedVolume(const Mesh& mesh);
// Centroid of the enclosed volume; for a mesh with (near) zero volume, the area centroid.
Vec3 Centroid(const Mesh& mesh);

struct Topology {
  std::size_t vertices = 0;    // vertices used by at least one triangle
  std::size_t edges = 0;       // distinct undirected edges
  std::size_t faces = 0;
  std::size_t components = 0;  // edge-connected components
  long euler = 0;              // V - E + F
  // Total genus for a closed orientable 2-manifold: sum over components of (2 - chi_i) / 2;
  // -1 when the mesh is not a closed 2-manifold (the genus is then not defined).
  long genus = -1;
};
Topology ComputeTopology(const Mesh& mesh);

}  // namespace gestalt
