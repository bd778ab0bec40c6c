// The .csg reader's builder: the syntax tree (csg_syntax.h) turned into CSG trees and 2D
// shapes with OpenSCAD's semantics. csg_reader.cpp holds the rules common to all nodes (dimension,
// leniency, warnings), booleans, transforms and primitives; csg_reader_ops.cpp the extrusions,
// hull, minkowski, offset, import, resize, surface, projection and text.
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "io/csg_reader.h"
#include "io/internal/csg_arguments.h"
#include "io/internal/csg_syntax.h"

namespace gestalt::internal {

using Kind = CsgValue::Kind;

// What a node evaluates to. `csgProblem` (a polyhedron OpenSCAD cannot convert for booleans)
// makes a boolean or a union of several objects leave it out, as OpenSCAD does.
struct Geometry {
  enum class Dim { kNone, k2d, k3d };
  Dim dim = Dim::kNone;
  CsgTree tree;
  Shape2d shape;
  std::string csgProblem;
  bool open = false;  // with csgProblem: no solid at all (an open polyhedron, a touching extrusion)
  CsgPlace place;
  std::string csgNode = "polyhedron";  // the node the problem is in
  static Geometry Of(CsgTree t) { return {Dim::k3d, std::move(t), {}, {}, false, {}}; }
  static Geometry Of(Shape2d s) { return {Dim::k2d, {}, std::move(s), {}, false, {}}; }
};

using Arguments = CsgArguments;

#define GESTALT_FRAGMENT_ARGS "$fn", "$fa", "$fs"

inline bool Finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

class Builder {
 public:
  Builder(std::string file, std::string baseDirectory, const CsgReadOptions& options)
      : file_(std::move(file)), base_(std::move(baseDirectory)), options_(options) {
    warn_ = [this](const CsgPlace& at, const std::string& message) { Warn(at, message); };
  }

  CsgDesign Build(const std::vector<CsgNode>& nodes);

 private:
  [[noreturn]] void Fail(const CsgPlace& at, const std::string& message) const;
  void Warn(const CsgPlace& at, const std::string& message) const;
  std::string Where(const CsgNode& n) const;
  bool Tolerant() const { return options_.tolerance > 0.0; }
  Solid Evaluate(const CsgTree& t) const { return t.Evaluate({.cache = options_.cache, .engine = options_.engine}); }
  Arguments Args(const CsgNode& n, std::initializer_list<const char*> known, std::initializer_list<const char*> positional = {}) const;
  // Children by OpenSCAD's rules (dimension of the first, polyhedra left out of booleans).
  std::vector<Geometry> Children(const std::vector<CsgNode>& nodes);
  std::vector<Geometry> SameDimension(std::vector<Geometry> parts, const std::string& what, bool* firstLost = nullptr);
  Geometry Combine(std::vector<Geometry> parts, const std::string& what);
  Geometry Group(const std::vector<CsgNode>& nodes, const CsgPlace& at);
  Geometry GroupOf(const CsgNode& n);
  Shape2d Children2d(const CsgNode& n);
  // One node (errors placed at it) and the dispatch on its name; then one function per node.
  Geometry Node(const CsgNode& n);
  Geometry NodeUnchecked(const CsgNode& n);
  Geometry Boolean(const CsgNode& n);
  Geometry Multmatrix(const CsgNode& n);
  CsgTree LeafOf(const Mesh& mesh) { return CsgTree::Leaf(Solid(mesh)); }
  Geometry NotFinite(const CsgNode& n);
  // Counts the `triangles` a primitive will make (estimated before it is made) against the
  // limits for one primitive and for all leaves together; a ParseError at `n` past either.
  void Budget(const CsgNode& n, double triangles);
  Geometry Cube(const CsgNode& n);
  Geometry Sphere(const CsgNode& n);
  Geometry Cylinder(const CsgNode& n);
  Geometry Polyhedron(const CsgNode& n);
  Geometry Square2(const CsgNode& n);
  Geometry Circle2(const CsgNode& n);
  Geometry Polygon2(const CsgNode& n);
  // csg_reader_ops.cpp
  Geometry LinearExtrude2(const CsgNode& n);
  Geometry RotateExtrude2(const CsgNode& n);
  std::vector<Geometry> OperandsOf(const CsgNode& n);
  Geometry Hull(const CsgNode& n);
  Geometry MinkowskiNode(const CsgNode& n);
  Geometry Offset2(const CsgNode& n);
  std::string PathOf(const std::string& name) const;
  std::string FileOf(const CsgNode& n, const Arguments& a) const;
  Shape2d DxfFile(const CsgNode& n, const Arguments& a, double scale);
  Geometry Import(const CsgNode& n);
  Geometry Resize(const CsgNode& n);
  Geometry Surface(const CsgNode& n);
  Geometry ProjectionNode(const CsgNode& n);
  Geometry Text2(const CsgNode& n);
  Geometry Extruded(const CsgNode& n, const std::function<Solid()>& extrude);

  std::string file_;
  std::string base_;
  CsgReadOptions options_;
  internal::CsgWarn warn_;
  double leafTriangles_ = 0.0;
};

}  // namespace gestalt::internal
