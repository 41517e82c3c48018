// How a lone module swims (thesis ch. 3.1.2): eight water jets, and ballast that keeps it upright.
//
// Jets. The text gives eight jets and no geometry (Fig. 3.1 shows some of them); this is our layout, in
// the module frame, positions in units of the side:
//
//   jet  at             thrust      what it does
//   0    (-1/2, +1/2, 0)  +x          forward, turning clockwise (seen from above)
//   1    (-1/2, -1/2, 0)  +x          forward, turning anticlockwise
//   2    (+1/2, +1/2, 0)  -x          backward, turning anticlockwise
//   3    (+1/2, -1/2, 0)  -x          backward, turning clockwise
//   4    (0, -1/2, 0)     +y          sideways, through the centre
//   5    (0, +1/2, 0)     -y
//   6    (0, 0, -1/2)     +z          up, through the centre
//   7    (0, 0, +1/2)     -z          down
//
// The four horizontal jets sit on the vertical edges (out of the docking faces' rings), so that pairs of
// them give surge and yaw; 4 and 5 give sway, 6 and 7 heave: the four degrees of freedom of a ballasted
// module. Each jet pushes along its thrust direction with 0 <= thrust <= jet_max_thrust.
//
// Ballast. The module's centre of mass lies `ballast` below its geometric centre, where buoyancy acts;
// ODE bodies keep their mass centre at the body origin, so the couple is applied as a torque:
// gravity m g at -h R e_z relative to the centre gives T = h m g (R e_z) x e_z, which turns the module's
// +z face back up (roll and pitch are restored; yaw and translation are free).
#pragma once

#include "neubot/spec.hpp"
#include "neubot/water.hpp"

#include <Eigen/Core>

#include <array>

namespace neubot {

using JetThrust = std::array<double, kJets>;  // [N] per jet

// Position (units of the side) and thrust direction of each jet, module frame.
Eigen::Vector3d jet_position(int jet);
Eigen::Vector3d jet_direction(int jet);

// Force and torque (about the centre) of the jets, world frame; thrusts clamped to [0, max_thrust].
Wrench jet_wrench(const BodyState& s, double side, const JetThrust& thrust, double max_thrust);

// The righting couple of ballast h [m] on a module of mass m [kg], world frame.
Eigen::Vector3d ballast_torque(const BodyState& s, double mass, double g, double h);

}  // namespace neubot
