// Shape: what a geometry node of a Scene holds (kernel/scene/scene.h). Anything with a
// bounding box that can make triangles at a tolerance it is asked for: the renderer asks with
// the tolerance that gives half a pixel at the shape's distance (render/scene_render.h), so a
// shape is tessellated only when, and only as finely as, a view needs it.
//
// Adapters here: a fixed Mesh, and the primitives of kernel/mesh/primitives.h with their
// parameters. Other modules adapt their own exact shapes (curves, surfaces, CSG solids)
// without touching these files: derive from Shape in their own file, or wrap a callable with
// FunctionShape. Shapes are immutable and shared (std::shared_ptr<const Shape>), so one shape
// under several transforms is instancing for free.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "kernel/core/bbox.h"
#include "kernel/core/tolerance.h"
#include "kernel/mesh/mesh.h"
#include "kernel/mesh/primitives.h"  // Tessellated

namespace gestalt {

class Shape {
 public:
  virtual ~Shape() = default;
  // Bounds of the exact shape in its own (local) frame; never empty.
  virtual BBox Bounds() const = 0;
  // Triangles within tol.chordal of the exact shape (local frame), with the bound achieved.
  // A shape may return a coarser-than-asked mesh only if it reports the larger chordalError
  // (a fixed mesh reports 0: it is its own exact shape). Must be safe to call concurrently.
  virtual Tessellated Tessellate(const Tolerance& tol) const = 0;
  // A short description for statistics and error messages ("sphere r=1").
  virtual std::string Describe() const = 0;
  // True when Tessellate ignores the tolerance (a fixed mesh): one result serves every
  // instance whatever its distance.
  virtual bool ToleranceIndependent() const { return false; }
};

using ShapePtr = std::shared_ptr<const Shape>;

// A fixed mesh: Tessellate ignores the tolerance and returns a copy, chordalError 0. Checks
// the indices and refuses an empty mesh (InvalidInput).
ShapePtr MeshShape(Mesh mesh);
// The primitives of kernel/mesh/primitives.h; parameters are checked here (InvalidInput), so
// a bad scene fails when it is built, not when it is first seen. A tolerance coarser than the
// primitive can honour (chordal >= half its smallest radius, e.g. a sphere far away) is
// clamped to that and reported as such in chordalError.
ShapePtr SphereShape(double r);
ShapePtr CylinderShape(double r, double h, bool center = false);
ShapePtr ConeShape(double r1, double r2, double h, bool center = false);
ShapePtr TorusShape(double major, double minor);
// Any callable: `tessellate(tol)` must honour the contract of Shape::Tessellate.
ShapePtr FunctionShape(const BBox& bounds, std::function<Tessellated(const Tolerance&)> tessellate,
                       std::string description = "function");

}  // namespace gestalt
