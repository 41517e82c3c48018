// The water model of thesis ch. 6.3: buoyancy, inertial drag per face, viscous drag on rotation.
//
// For a cube of side s, face area A = s^2, in water of density rho:
//   buoyancy            F_B = rho g s^3, upwards, at the centre.
//   translational drag  for each face f not covered by a docked neighbour, with outward unit normal n_f
//                       and centre c_f = x + (s/2) n_f, let u_f = (v + w x (c_f - x)) . n_f be the speed of
//                       the face centre into the water; if u_f > 0 the face feels
//                       F_f = -1/2 rho A C_D u_f^2 n_f, applied at c_f (so it also makes a torque).
//   rotational drag     the thesis's F_R = L C_T v^2, made dimensionally whole: about each principal axis k
//                       of the module, each uncovered face parallel to k moves tangentially at
//                       |w_k| s/2 and feels 1/2 rho A C_T (w_k s/2)^2 at lever s/2, so
//                       T_k = -n_k(faces) * 1/2 rho A C_T (s/2)^3 w_k |w_k|,
//                       n_k = number of uncovered faces whose normal is perpendicular to axis k (4 for a
//                       lone cube). Face drag cannot resist rotation (rotation moves a face centre only in
//                       its own plane), so the two terms do not overlap.
// Gravity m g is applied by ODE; a module of mass rho s^3 is neutrally buoyant.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace neubot {

struct WaterParams {
    double rho = 1000.0;
    double g = 9.81;
    double c_d = 1.0;
    double c_t = 1.0;
};

// Kinematic state of one rigid module, world frame.
struct BodyState {
    Eigen::Vector3d x;  // centre
    Eigen::Matrix3d R;  // module frame -> world
    Eigen::Vector3d v;  // linear velocity of the centre
    Eigen::Vector3d w;  // angular velocity
};

struct Wrench {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();   // world frame
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // about the centre, world frame
};

// covered[f] is true where a neighbour is docked on face f (that face is out of the water flow).
Wrench water_wrench(const BodyState& s, double side, const std::array<bool, 6>& covered, const WaterParams& p);

}  // namespace neubot
