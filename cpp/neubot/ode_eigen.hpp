// ODE's vectors and 3x3 matrices as Eigen's, copied: ODE stores a rotation or an inertia tensor as 3x4,
// row-major, each row padded.
#pragma once

#include <ode/ode.h>
#include <Eigen/Dense>

namespace neubot {

inline Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

inline Eigen::Matrix3d matrix3(const dReal* m) {
    Eigen::Matrix3d M;
    M << m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10];
    return M;
}

}  // namespace neubot
