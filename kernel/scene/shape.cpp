#include "kernel/scene/shape.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

void CheckPositive(double v, const char* what, const char* where) {
  if (!(v > 0) || !std::isfinite(v))
    throw InvalidInput(std::string(where) + ": " + what + " must be positive and finite, got " + std::to_string(v));
}

void CheckNonNegative(double v, const char* what, const char* where) {
  if (!(v >= 0) || !std::isfinite(v))
    throw InvalidInput(std::string(where) + ": " + what + " must be finite and >= 0, got " + std::to_string(v));
}

// The tolerance a primitive of smallest relevant radius `r` can honour: chordal below r / 2.
// A tolerance asking for less detail than that gets the coarsest mesh the primitive makes.
Tolerance Clamped(const Tolerance& tol, double r) {
  CheckTolerance(tol, "Shape::Tessellate");
  Tolerance t = tol;
  t.chordal = std::min(t.chordal, 0.5 * r);
  return t;
}

std::string Format(const char* name, std::initializer_list<std::pair<const char*, double>> params) {
  std::ostringstream s;
  s << name;
  for (const auto& [key, value] : params) s << ' ' << key << '=' << value;
  return s.str();
}

class FixedMesh final : public Shape {
 public:
  explicit FixedMesh(Mesh mesh) : mesh_(std::move(mesh)), bounds_(mesh_.Bounds()) {}
  BBox Bounds() const override { return bounds_; }
  Tessellated Tessellate(const Tolerance&) const override { return {mesh_, 0.0, 0.0}; }
  std::string Describe() const override { return "mesh (" + std::to_string(mesh_.TriangleCount()) + " triangles)"; }
  bool ToleranceIndependent() const override { return true; }

 private:
  Mesh mesh_;
  BBox bounds_;
};

class SpherePrimitive final : public Shape {
 public:
  explicit SpherePrimitive(double r) : r_(r) {}
  BBox Bounds() const override { return {Vec3::Constant(-r_), Vec3::Constant(r_)}; }
  Tessellated Tessellate(const Tolerance& tol) const override { return Sphere(r_, Clamped(tol, r_)); }
  std::string Describe() const override { return Format("sphere", {{"r", r_}}); }

 private:
  double r_;
};

class ConePrimitive final : public Shape {  // a cylinder is a cone with r1 == r2
 public:
  ConePrimitive(double r1, double r2, double h, bool center) : r1_(r1), r2_(r2), h_(h), center_(center) {}
  BBox Bounds() const override {
    const double r = std::max(r1_, r2_), z0 = center_ ? -0.5 * h_ : 0.0;
    return {Vec3(-r, -r, z0), Vec3(r, r, z0 + h_)};
  }
  Tessellated Tessellate(const Tolerance& tol) const override {
    const Tolerance t = Clamped(tol, std::max(r1_, r2_));
    return r1_ == r2_ ? Cylinder(r1_, h_, t, center_) : Cone(r1_, r2_, h_, t, center_);
  }
  std::string Describe() const override {
    return r1_ == r2_ ? Format("cylinder", {{"r", r1_}, {"h", h_}}) : Format("cone", {{"r1", r1_}, {"r2", r2_}, {"h", h_}});
  }

 private:
  double r1_, r2_, h_;
  bool center_;
};

class TorusPrimitive final : public Shape {
 public:
  TorusPrimitive(double major, double minor) : major_(major), minor_(minor) {}
  BBox Bounds() const override {
    const double r = major_ + minor_;
    return {Vec3(-r, -r, -minor_), Vec3(r, r, minor_)};
  }
  Tessellated Tessellate(const Tolerance& tol) const override { return Torus(major_, minor_, Clamped(tol, minor_)); }
  std::string Describe() const override { return Format("torus", {{"major", major_}, {"minor", minor_}}); }

 private:
  double major_, minor_;
};

class Callable final : public Shape {
 public:
  Callable(const BBox& bounds, std::function<Tessellated(const Tolerance&)> f, std::string description)
      : bounds_(bounds), f_(std::move(f)), description_(std::move(description)) {}
  BBox Bounds() const override { return bounds_; }
  Tessellated Tessellate(const Tolerance& tol) const override { return f_(tol); }
  std::string Describe() const override { return description_; }

 private:
  BBox bounds_;
  std::function<Tessellated(const Tolerance&)> f_;
  std::string description_;
};

}  // namespace

ShapePtr MeshShape(Mesh mesh) {
  mesh.CheckIndices("MeshShape");
  if (mesh.Empty()) throw InvalidInput("MeshShape: the mesh has no triangles");
  return std::make_shared<FixedMesh>(std::move(mesh));
}

ShapePtr SphereShape(double r) {
  CheckPositive(r, "r", "SphereShape");
  return std::make_shared<SpherePrimitive>(r);
}

ShapePtr CylinderShape(double r, double h, bool center) {
  CheckPositive(r, "r", "CylinderShape");
  CheckPositive(h, "h", "CylinderShape");
  return std::make_shared<ConePrimitive>(r, r, h, center);
}

ShapePtr ConeShape(double r1, double r2, double h, bool center) {
  CheckNonNegative(r1, "r1", "ConeShape");
  CheckNonNegative(r2, "r2", "ConeShape");
  CheckPositive(h, "h", "ConeShape");
  if (r1 == 0 && r2 == 0) throw InvalidInput("ConeShape: at least one radius must be positive");
  return std::make_shared<ConePrimitive>(r1, r2, h, center);
}

ShapePtr TorusShape(double major, double minor) {
  CheckPositive(major, "major", "TorusShape");
  CheckPositive(minor, "minor", "TorusShape");
  if (!(major > minor)) throw InvalidInput("TorusShape: the major radius must exceed the minor radius");
  return std::make_shared<TorusPrimitive>(major, minor);
}

ShapePtr FunctionShape(const BBox& bounds, std::function<Tessellated(const Tolerance&)> tessellate, std::string description) {
  if (bounds.Empty() || !bounds.min.allFinite() || !bounds.max.allFinite())
    throw InvalidInput("FunctionShape: the bounds must be a finite, non-empty box");
  if (!tessellate) throw InvalidInput("FunctionShape: no tessellating function");
  return std::make_shared<Callable>(bounds, std::move(tessellate), std::move(description));
}

}  // namespace gestalt
