// OpenSCAD .csg files: what `openscad -o x.csg` writes, read into a CSG tree (3D) or a Shape2d
// (2D) and evaluated.
//
// Nodes: group, union, difference, intersection, multmatrix, color, render, cube, sphere,
// cylinder, polyhedron (repaired as internal/csg_polyhedron.h says), square, circle, polygon,
// linear_extrude, rotate_extrude, hull, offset, minkowski (any operands, 2D and 3D:
// kernel/ops/minkowski.h, Minkowski2d), resize (with auto), surface (io/surface.h),
// projection (cut and shadow: kernel/shape2d/projection.h), text (io/text_shape.h), import of
// STL, OFF, 3MF, AMF (io/amf.h), DXF (io/dxf.h) and SVG (io/svg_import.h; a relative path
// against the .csg file's folder; another format makes nothing, with a warning). Modifiers:
// '%' (background) and '*' (disabled) subtrees are left out, as OpenSCAD renders them; '#' and
// '!' are read as plain nodes. Circles, spheres, cylinders and extrusions follow OpenSCAD
// 2021.01's $fn / $fa / $fs rules vertex for vertex, so a file gives the vertices OpenSCAD
// gives; `CsgReadOptions::tolerance` > 0 switches to gestalt's error-driven tessellation
// (primitives.h with Tolerance::Chordal(tolerance); circles, arcs of offset(r), rotate_extrude
// and twisted linear_extrude with chords within it).
//
// OpenSCAD's leniency, each case with a warning at file:line:column: unknown arguments are
// ignored; the first child with geometry sets an operation's dimension and children of the
// other dimension are ignored (also at the top level); a multmatrix with inf or NaN or a zero
// determinant removes its object; the .csg's inf and nan are read as OpenSCAD reads them
// (CsgReadOptions::nonFiniteAsUndef), and where they stay numbers, primitives with inf or NaN
// sizes make nothing; polyhedron() with bad points or indices makes nothing, one OpenSCAD cannot convert
// for booleans is left out of them (standing alone it is repaired, or refused if open); a
// module OpenSCAD 2021.01 does not know (fill, roof, a typo) is ignored with its children.
//
// Errors: a malformed file, a wrong argument type or value give a ParseError at
// file:line:column saying what was expected. A boolean that cannot give a valid solid is a
// GeometryError naming the node and its place. No input crashes the reader.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/core/limits.h"
#include "kernel/csg/csg_tree.h"
#include "kernel/mesh/mesh.h"
#include "kernel/shape2d/shape2d.h"

namespace gestalt {

struct CsgReadOptions {
  double tolerance = 0.0;  // > 0: our own tessellation with this chordal tolerance
  CsgCache* cache = nullptr;  // optional, shared between evaluations
  // OpenSCAD itself reads the `inf` and `nan` its .csg export writes as unknown variables,
  // that is undef (so cube(size = [inf, 1, 1]) is a unit cube): true reads them so. False
  // reads them as the numbers the .scad computed (OpenSCAD's evaluation of the .scad: a
  // primitive with an infinite size makes nothing), as ReadScadDesign does.
  bool nonFiniteAsUndef = true;
  // Receives each warning ("file:line:column: warning: ..."); null: printed to stderr.
  std::function<void(const std::string&)> warn = {};
  BooleanEngine engine = BooleanEngine::kExact;  // which engine evaluates the booleans
  // Nesting depth, triangles of each primitive ($fn sphere, extrusion slices) and of all
  // leaves together, estimated before each is made (docs/LIMITS.md); past them a ParseError
  // at the node with the estimate.
  Limits limits = {};
  // import() reads files inside the .csg's folder and these (an OpenSCAD export names files
  // by absolute path; ReadScadDesign adds the .scad's folder); others are refused.
  std::vector<std::string> importFolders = {};
};

// What a .csg file describes. OpenSCAD renders one dimension, the first top-level object's:
// a 2D design (`shape`) or 3D (`tree`); objects of the other dimension are ignored.
struct CsgDesign {
  enum class Dimension { kEmpty, k2d, k3d };
  Dimension dimension = Dimension::kEmpty;
  CsgTree tree;   // for k3d: built, not yet evaluated
  Shape2d shape;  // for k2d
};

// Parses and builds (3D subtrees are evaluated only where a 2D or hull / minkowski operation
// needs them). `name` names the file in errors; relative imports are resolved against
// `baseDirectory`.
CsgDesign ReadCsgDesign(const std::string& path, const CsgReadOptions& options = {});
CsgDesign ReadCsgDesignFromMemory(std::string_view text, const std::string& name, const std::string& baseDirectory,
                                  const CsgReadOptions& options = {});

// The evaluated 3D result. A 2D design is refused with InvalidInput ("... is a 2D design; a
// 3D mesh needs linear_extrude or rotate_extrude"); an empty design gives the empty solid.
Solid ReadCsgSolid(const std::string& path, const CsgReadOptions& options = {});
Solid EvaluateCsgDesign(const CsgDesign& design, const std::string& name, const CsgReadOptions& options = {});
Mesh ReadCsgMesh(const std::string& path, const CsgReadOptions& options = {});

}  // namespace gestalt
