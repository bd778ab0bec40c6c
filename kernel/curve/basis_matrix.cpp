#include "kernel/curve/basis_matrix.h"

namespace gestalt {

Mat4 HermiteBasisMatrix() {
  // The inverse of the matrix of (x(0), x(1), x'(0), x'(1)) conditions (lecture 9.1.1).
  Mat4 m;
  m << 2, -3, 0, 1,
      -2, 3, 0, 0,
       1, -2, 1, 0,
       1, -1, 0, 0;
  return m;
}

Mat4 HermiteFromBezierMatrix() {
  Mat4 m;
  m << 1, 0, -3, 0,
       0, 0, 3, 0,
       0, 0, 0, -3,
       0, 1, 0, 3;
  return m;
}

Mat4 BezierBasisMatrix() {
  Mat4 m;
  m << -1, 3, -3, 1,
        3, -6, 3, 0,
       -3, 3, 0, 0,
        1, 0, 0, 0;
  return m;
}

Mat4 UniformBSplineBasisMatrix() {
  Mat4 m;
  m << -1, 3, -3, 1,
        3, -6, 0, 4,
       -3, 3, 3, 1,
        1, 0, 0, 0;
  return m / 6.0;
}

}  // namespace gestalt
