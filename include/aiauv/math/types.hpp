#pragma once
// Eigen aliases used across aiauv-sim. Spatial 6-vectors are always ordered linear part first:
// twists nu = [v; omega] (m/s, rad/s) and wrenches f = [F; M] (N, N m).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aiauv {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Quat = Eigen::Quaterniond;

}  // namespace aiauv
