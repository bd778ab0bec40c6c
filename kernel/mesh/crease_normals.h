// Vertex normals split at creases: where a mesh's surface turns by more than a crease angle
// between neighbouring triangles, each side shades with its own normal (lecture 7.4, remark
// 7.19). Meshes stay welded (a Solid needs its topology by index, and a generator's normal at
// a rim is one of the two sides'); the split is made where normals leave for shading: the
// z-buffer's corner normals and the glTF and Draco writers.
#pragma once

#include <array>
#include <numbers>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

// Neighbouring facets whose normals differ by more than this shade apart (40 degrees: above
// the 30 degrees a default Tolerance allows between neighbours of a smooth surface, below the
// 90 degrees where a cap meets a wall).
inline constexpr double kShadingCreaseAngle = 40.0 * std::numbers::pi / 180.0;

// Unit normals per triangle corner: the mesh's normal at the vertex when it has one, unless
// the vertex lies on a crease (an edge there whose two triangles turn by more than
// `creaseAngle`) and the normal is more than `creaseAngle` off this triangle's; otherwise the
// area-weighted average of the triangles around the vertex whose normals lie within
// `creaseAngle` of this triangle's (remark 7.19: so a flat cap gets its plane's normal). A degenerate triangle's corners take the vertex normal or
// the average of the faces around (a zero vector only when nothing around has an area).
std::vector<std::array<Vec3, 3>> CreaseCornerNormals(const Mesh& mesh, double creaseAngle = kShadingCreaseAngle);

// The mesh with one vertex per distinct (position, corner normal): vertices whose corners all
// agree keep their index, normal and position; the other sides of a crease get new vertices,
// appended. Triangles and faceIds stay in order. A mesh without normals gets them too.
Mesh SplitAtCreases(const Mesh& mesh, double creaseAngle = kShadingCreaseAngle);

}  // namespace gestalt
