#include "kernel/csg/internal/exact_transform.h"

#include <array>

namespace gestalt::internal {
namespace {

using ExactFt = Epeck::Exact_kernel::FT;  // a GMP rational

// The coordinates of the point, when they are doubles (their intervals are points).
bool AsDoubles(const ExactPoint& p, std::array<double, 3>& c) {
  const auto& a = p.approx();
  if (a.x().inf() != a.x().sup() || a.y().inf() != a.y().sup() || a.z().inf() != a.z().sup()) return false;
  c = {a.x().inf(), a.y().inf(), a.z().inf()};
  return true;
}

}  // namespace

ExactPoint TransformExactly(const ExactPoint& p, const Mat4& m, const Epeck::Aff_transformation_3& aff) {
  std::array<double, 3> c;
  if (!AsDoubles(p, c)) return p.transform(aff);
  std::array<ExactFt, 3> e;
  std::array<double, 3> d;
  bool allDoubles = true;
  for (int i = 0; i < 3; ++i) {
    e[i] = m(i, 3);
    for (int j = 0; j < 3; ++j)
      if (m(i, j) != 0 && c[j] != 0) e[i] += ExactFt(m(i, j)) * ExactFt(c[j]);
    d[i] = e[i].get_d();
    allDoubles = allDoubles && ExactFt(d[i]) == e[i];
  }
  if (allDoubles) return {d[0], d[1], d[2]};
  return ExactPoint(ExactPoint::Rep(Epeck::Exact_kernel::Point_3(e[0], e[1], e[2])));
}

}  // namespace gestalt::internal
