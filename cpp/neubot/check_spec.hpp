// The bounds every EpisodeSpec must keep before any of it reaches ODE.
//
// Debian's ODE is built with assertions on, and an assertion (a NaN quaternion inside dWorldStep, a
// singular mass) ends the process: the handler can only throw through ODE's own frames, after which the
// world cannot be destroyed. So nothing that can make ODE assert may reach it. The rule behind the
// numbers: every quantity is finite and bounded so that the products formed in one step (gains times
// errors, forces over masses, angular velocity times dt) stay far below the largest double; physically
// failing motion within these bounds is stopped by the World's guards with a status.
//
// The World checks every spec here (the one place every entry point passes); Settings.validate in Python
// asks the same function, so that a settings file names the line of a bad value.
#pragma once

#include "neubot/spec.hpp"

#include <string>

namespace neubot {

namespace bounds {
constexpr double kMinDt = 1e-6;                    // [s]
constexpr double kMaxDt = 0.1;                     // [s]
constexpr double kMaxSteps = 1e8;                  // per episode: about 20 minutes of a 6-module snake
constexpr double kMaxSamples = 1e6;                // recorded samples per episode
constexpr double kMaxGain = 1e6;                   // force * kp, force * kd, force * ki
constexpr double kMaxCoefficient = 1e6;            // g, rho, c_d, c_t, cfm, max_angular_speed
constexpr double kMaxLength = 1e6;                 // |positions|, |seabed_z|, |surface_z| [m]
constexpr double kMinSide = 1e-3, kMaxSide = 1e3;  // module side [m]
constexpr double kMinMass = 1e-6, kMaxMass = 1e9;  // module mass [kg]
constexpr double kMaxSpeed = 1e3;                  // initial |v| [m/s] and |w| [rad/s]: the World's runaway bound
constexpr double kMaxLoad = 1e9;                   // |external_force| [N], |external_torque| [N m]
constexpr double kMaxSetpoint = 1e6;               // |setpoint| [rad] beyond which a step ends as "unstable"
constexpr double kMaxMeshExtent = 1.0;             // |vertex coordinate| in units of the side (a unit cube is 0.5)
constexpr double kMaxIntensity = 1e9;              // a light's I (a face facing it at 1 m reads I)
constexpr double kMaxFeedbackGain = 1e6;           // |CPG feedback gain| (sensory_drive.hpp)
constexpr int kMinMeshTriangles = 4;               // a tetrahedron
constexpr double kMinMeshVolume = 1e-3;            // enclosed volume in units of side^3 (a unit cube is 1)
}  // namespace bounds

// Each throws std::invalid_argument naming the field ("Settings.kp: ...", "module 3: mass ...").
void check_physics(const PhysicsSettings& s);
void check_spec(const EpisodeSpec& spec);

// What is wrong with a collision mesh, or "" if it is usable: indices in range, coordinates within
// kMaxMeshExtent, enough non-degenerate triangles, closed (every edge shared by exactly two triangles,
// once in each direction) and enclosing a volume. *triangle is set to the offending triangle, or -1.
std::string mesh_problem(const MeshSpec& mesh, int* triangle);
// The enclosed volume, negative when the faces are wound inward; indices must be in range.
double signed_volume(const MeshSpec& mesh);

// Steps of an episode, after check_spec: duration / dt rounded to the nearest step.
long episode_steps(const EpisodeSpec& spec);

}  // namespace neubot
