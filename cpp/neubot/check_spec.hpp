// The bounds every EpisodeSpec must keep before any of it reaches ODE.
//
// Debian's ODE is built with assertions on, and an assertion (a NaN quaternion inside dWorldStep, a
// singular mass) ends the process: the handler can only throw through ODE's own frames, after which the
// world cannot be destroyed. So nothing that can make ODE assert may reach it. The rule behind the
// numbers: every quantity is finite and bounded so that the products formed in one step (gains times
// errors, forces over masses, angular velocity times dt) stay far below the largest double; physically
// failing motion within these bounds is stopped by the World's guards with a status.
//
// The bounds themselves are NEUBOT_BOUNDS (fields.hpp, as constants in spec.hpp's namespace bounds).
// The World checks every spec here (the one place every entry point passes); Settings.validate in Python
// asks the same function, so that a settings file names the line of a bad value.
#pragma once

#include "neubot/spec.hpp"

#include <string>
#include <string_view>

namespace neubot {

// Whether `status` is one of NEUBOT_STATUSES.
bool is_status(std::string_view status);

// Each throws std::invalid_argument naming the field ("Settings.kp: ...", "module 3: mass ..."): first
// each field's own bounds (the lists of fields.hpp), then the relations between fields and the robot.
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
