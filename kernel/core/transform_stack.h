// TransformStack: hierarchical modelling as in section 4.3 of the lecture (the scooter).
//
// The current transform maps the local frame of the part being built to the root frame.
// Each call post-multiplies it, as OpenGL's glTranslate / glRotate / glScale do, so the
// transforms applied to a sub-structure are written in reverse order of their effect:
//   stack.Translate(at); stack.Scale(size); mesh = Box(unit).Transformed(stack.Top());
// scales the unit cube first, then moves it. Push saves the current transform, Pop restores it.
#pragma once

#include <vector>

#include "kernel/core/transform.h"

namespace gestalt {

class TransformStack {
 public:
  TransformStack() : stack_{Transform()} {}

  const Transform& Top() const { return stack_.back(); }
  std::size_t Depth() const { return stack_.size() - 1; }

  void Push() { stack_.push_back(stack_.back()); }
  void Pop();  // throws InvalidInput when nothing was pushed

  void Apply(const Transform& t) { stack_.back() = stack_.back() * t; }
  void Translate(const Vec3& d) { Apply(Transform::Translate(d)); }
  void Scale(const Vec3& s) { Apply(Transform::Scale(s)); }
  void RotateDegrees(double degrees, const Vec3& axis) { Apply(Transform::RotateDegrees(degrees, axis)); }
  void Rotate(double radians, const Vec3& axis) { Apply(Transform::Rotate(radians, axis)); }
  void LoadIdentity() { stack_.back() = Transform(); }

 private:
  std::vector<Transform> stack_;
};

}  // namespace gestalt
