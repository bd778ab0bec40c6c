// Vector and matrix aliases on Eigen: the only third-party types allowed in public headers.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gestalt {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

}  // namespace gestalt
