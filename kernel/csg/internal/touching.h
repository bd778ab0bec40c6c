// Booleans whose result touches itself (operands meeting only along an edge or in a vertex):
// the regularized face set of two corefined surfaces, and the 2-manifold surface built from a
// face set whose edges may carry 4, 6, ... faces. Internal to the CGAL translation units of
// kernel/csg (regularize.cpp, sheets.cpp, touching_boolean.cpp); the note on the representation is in
// kernel/csg/README.md, "Touching in a point or along an edge".
#pragma once

#include <CGAL/boost/graph/graph_traits_Surface_mesh.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Polygon_mesh_processing/Non_manifold_feature_map.h>

#include <vector>

#include "kernel/csg/internal/boolean_op.h"
#include "kernel/csg/internal/exact_arrays.h"
#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/csg/solid.h"

namespace gestalt::internal {

// The faces of the regularized result of `op` from two surfaces corefined with each other (no
// face of one crosses the other's surface). Each face is classified exactly (Epeck) as
// outside, inside, or on the other surface with the same or the opposite orientation, and
// kept as the operation needs: coincident same-orientation faces once, opposite ones never
// (difference: the first operand's opposite ones). Faces of `b` kept by a difference are
// reversed. Face ids and plane classes are carried as they are (the corefinement visitor
// numbers b's classes after a's).
ExactArrays SelectRegularizedFaces(BooleanOp op, const ExactSurface& a, const ExactSurface& b);

// Where the surface `s`, which touches itself at its coincident vertices (`twin`, from
// CoincidentVertices), is touched there by `other`'s surface: a coincident vertex on `other`'s
// surface or an edge at a coincident vertex meeting it. CGAL's corefinement would
// make two intersection points at one position there unless told of the copies.
bool TouchedPinch(const ExactSurface& s, const std::vector<char>& twin, const ExactSurface& other);

// The closed 2-manifold surface bounding a regularized face set. Positions are welded
// exactly; an edge with 2k faces (k > 1: sheets touching along it) is split: its faces,
// sorted by angle around it, are paired across the solid wedges (each face with its
// neighbour on its inner side), and each vertex gets one copy per fan of faces around it.
// The result is 2-manifold by its indices, with distinct vertices at the same position where
// the solid touches itself; where two sheets touch along an edge whose ends are joined, the
// edge is split at its midpoint (one copy per sheet). GeometryError when the faces do not bound
// a volume (an edge with an odd count, inconsistent directions, coincident faces).
ExactSurface BuildSheets(const ExactArrays& faces);

// True when a vertex of `s` is shared by more than one fan of faces (CGAL's corefinement
// leaves those where the result touches itself in a vertex); BuildSheets splits them.
bool HasMultiFanVertex(const ExactSurface& s);

// Per vertex index of `s`: 1 when another vertex has the same exact position (where the solid
// touches itself), else 0. Cheap when there are none: candidates are found by the coordinates'
// interval approximations, which equal values share once coordinates are flattened.
std::vector<char> CoincidentVertices(const ExactSurface& s);

// True when `a` or `b` touches itself where the other's surface passes (TouchedPinch): CGAL's
// corefine_and_compute_* cannot take that; boolean.cpp then corefines with CoincidentFeatures.
bool PinchConflict(const ExactSurface& a, const ExactSurface& b);

// The coincident vertices of `s` (groups of copies at one position) and its edges at one
// position (whether their ends are copies or shared), in the form PMP::corefine takes them
// (named parameter non_manifold_feature_map): corefinement then makes one intersection node
// per feature, shared by its copies (touching_boolean.cpp). The map refers to `s`'s current
// vertices and edges: build it on the surface that is corefined, right before.
using CoincidentFeatureMap = CGAL::Polygon_mesh_processing::Non_manifold_feature_map<ExactSurface>;
CoincidentFeatureMap CoincidentFeatures(ExactSurface& s);

}  // namespace gestalt::internal
