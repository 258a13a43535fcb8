#pragma once
// Eigen aliases used across filosim. Units inside the program: µm, s, pN, Pa (= pN/µm²), mg
// (docs/architecture.md, "Mechanics"); names of quantities that cross into I/O carry their unit.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace filosim {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Quat = Eigen::Quaterniond;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Mat3X = Eigen::Matrix3Xd;   ///< 3×n, one column per point
using Mat3Xi = Eigen::Matrix3Xi;  ///< 3×n, one column per triangle (node indices)
using Mat4Xi = Eigen::Matrix4Xi;  ///< 4×n, one column per tetrahedron (node indices)
using Vec3i = Eigen::Vector3i;

}  // namespace filosim
