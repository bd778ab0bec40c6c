#include "kernel/mesh/tessellated_transform.h"

#include <Eigen/SVD>
#include <limits>

#include "kernel/core/error.h"
#include "kernel/mesh/internal/primitive_util.h"

namespace gestalt {

Tessellated Transformed(const Tessellated& tessellated, const Transform& t) {
  if (!t.IsAffine()) {
    throw InvalidInput("transforming a tessellated shape: a projective transform has no chordal bound "
                       "(transform its mesh instead)");
  }
  const Eigen::Matrix3d linear = t.Matrix().topLeftCorner<3, 3>();
  const Eigen::Vector3d sigma = Eigen::JacobiSVD<Eigen::Matrix3d>(linear).singularValues();  // descending
  Tessellated out;
  out.mesh = tessellated.mesh.Transformed(t);
  out.chordalError = tessellated.chordalError * sigma[0];
  // A similarity has equal singular values; 8 ulps of slack for the rounding of the SVD.
  const bool similarity = sigma[0] - sigma[2] <= 8 * std::numeric_limits<double>::epsilon() * sigma[0];
  out.angleError = similarity ? tessellated.angleError : internal::MaxNormalAngle(out.mesh);
  return out;
}

}  // namespace gestalt
