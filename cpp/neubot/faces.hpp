// Face numbering of thesis Fig. 11.2, in the module frame: 0 = +x, 1 = -x, 2 = +y, 3 = -y, 4 = +z, 5 = -z.
#pragma once

#include <Eigen/Core>

namespace neubot {

constexpr int kFaces = 6;

inline Eigen::Vector3d face_normal(int face) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[face / 2] = (face % 2 == 0) ? 1.0 : -1.0;
    return n;
}

}  // namespace neubot
