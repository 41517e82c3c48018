// Where a joint holds each of its two bodies, in that body's frame. ODE keeps these to itself (a hinge's
// axis on body 2, a fixed joint's offset and relative rotation), and the tree step (tree_step.hpp) needs
// them to write the joint's rows, so the World records them when it makes the joint.
#pragma once

#include <ode/ode.h>
#include <Eigen/Dense>

namespace neubot {

struct JointFrames {
    bool hinge = false;
    Eigen::Vector3d anchor1{0, 0, 0}, anchor2{0, 0, 0};  // hinge: the anchor, in body 1's and body 2's frame
    Eigen::Vector3d axis1{0, 0, 1}, axis2{0, 0, 1};      // hinge: its axis, likewise
    Eigen::Vector3d offset{0, 0, 0};                     // fixed: body 1's centre from body 2's, body 1's frame
    Eigen::Quaterniond relative{1, 0, 0, 0};             // fixed: body 2's rotation relative to body 1's
};

// The frames of a hinge about `axis` through `anchor` (world frame) between b1 and b2 as they stand.
JointFrames hinge_frames(dBodyID b1, dBodyID b2, const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis);
// The frames of a fixed joint that holds b1 and b2 as they stand (as dJointSetFixed records them).
JointFrames fixed_frames(dBodyID b1, dBodyID b2);

}  // namespace neubot
