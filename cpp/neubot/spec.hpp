// Plain data describing one episode: the robot, the physics settings and what to record.
// These structs mirror the Python spec (neubot.Robot, neubot.Settings) field by field; the bindings
// copy Python objects into them, and nothing here refers to Python. The structs, their enums and the
// recorded arrays of EpisodeResult are generated from the lists of fields.hpp.
#pragma once

#include "neubot/fields.hpp"
#include "neubot/named.hpp"
#include "neubot/neural/cpg.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace neubot {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // (w, x, y, z), as ODE stores it

constexpr int kJets = 8;   // water jets per module (ch. 3.1, Fig. 3.1)
constexpr int kRings = 2;  // magnet rings per face: 0 inner, 1 outer (ch. 6.4, Fig. 6.2 right)
// The polarity of one magnet ring (ch. 3.1.2: "neutral, attractive or repulsive").
constexpr int kRepel = -1, kNeutral = 0, kAttract = 1;
// Ring polarities of the six faces, [face * kRings + ring]; magnets attract by default.
using FacePolarity = std::array<int, 6 * kRings>;
constexpr FacePolarity kAllAttract{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
using IntPair = std::array<int, 2>;

// The bounds every spec keeps (check_spec.hpp says why), named in the field lists.
namespace bounds {
#define NEUBOT_BOUND(type, name, key, value, doc) constexpr type name = value;
NEUBOT_BOUNDS(NEUBOT_BOUND)
#undef NEUBOT_BOUND
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHuge = std::numeric_limits<double>::max();  // [-kHuge, kHuge]: any finite value
}  // namespace bounds

NEUBOT_ENUM(Status, NEUBOT_STATUSES, "episode status")
// An episode's end is recorded as an event of its status' kind: the statuses come first (event_kind).
#define NEUBOT_ALL_EVENT_KINDS(X) NEUBOT_STATUSES(X) NEUBOT_EVENT_KINDS(X)
NEUBOT_ENUM(EventKind, NEUBOT_ALL_EVENT_KINDS, "event kind")
constexpr EventKind event_kind(Status s) { return static_cast<EventKind>(s); }
NEUBOT_ENUM(ControllerKind, NEUBOT_CONTROLLER_KINDS, "controller kind")
NEUBOT_ENUM(CommandKind, NEUBOT_COMMAND_KINDS, "command kind")
NEUBOT_ENUM(SensorKind, NEUBOT_SENSOR_KINDS, "sensor kind")
NEUBOT_ENUM(HomingTarget, NEUBOT_HOMING_TARGETS, "homing target")
NEUBOT_ENUM(MotorReading, NEUBOT_MOTOR_READINGS, "motor reading")
NEUBOT_ENUM(JointBreak, NEUBOT_JOINT_BREAKS, "joint break")
NEUBOT_ENUM(RotationDrive, NEUBOT_ROTATION_DRIVES, "rotation drive")
NEUBOT_ENUM(Solver, NEUBOT_SOLVERS, "solver")

// How a field's lo and hi bound it (fields.hpp).
enum class Check { closed, above, norm, unit, any };

#define NEUBOT_MEMBER(type, name, value, check, lo, hi, doc) type name = value;

struct PhysicsSettings {
    NEUBOT_PHYSICS_FIELDS(NEUBOT_MEMBER)
};

struct ModuleSpec {
    NEUBOT_MODULE_FIELDS(NEUBOT_MEMBER)
};

// Two docked faces. The joint is a hinge about the parent face's outward normal.
struct JointSpec {
    NEUBOT_JOINT_FIELDS(NEUBOT_MEMBER)
};

struct SineSpec {
    NEUBOT_SINE_FIELDS(NEUBOT_MEMBER)
};

// Coupled neural oscillators (thesis ch. 10): `count` copies of one unit network, one per actuated joint
// in joint order, coupled by synaptic spreading. setpoint_k = gain * output_k + offset_k.
// Sensory feedback (ch. 12's future work): each step, drive level d of every oscillator becomes
//   clip(drive[d] + sum_s feedback[d * n_sensors + s] * x_s, drive_min, drive_max)
// where x_s is sensor s's reading (RobotSpec::sensors order); with feedback_normalise, a light sensor's
// x_s is its share of the sum of the light readings (so that only the direction of the light counts,
// not its distance). Empty feedback: the constant drive, as in the thesis. The default clip is where the
// Table 9.3 oscillator oscillates (oscillators.md).
struct CpgSpec {
    NEUBOT_CPG_FIELDS(NEUBOT_MEMBER)
};

// Continuous rotation (thesis ch. 11.6, type_osc 3): the setpoint of actuated joint k turns at
// directions[k] * speed, so the PID makes the joint spin at that constant speed. Joints whose direction
// is 0 are driven by the CPG of ControllerSpec::cpg instead (one oscillator each, in joint order): the
// robots mixing oscillation and rotation that ch. 12 asks for.
struct RotationSpec {
    NEUBOT_ROTATION_FIELDS(NEUBOT_MEMBER)
};

// A time-stamped command of the schedule controller, applied at the first step starting at or after t.
//   thrust:   jet `jet` (-1: all eight) of `module` fires at `value` [N] from then on;
//   polarity: the rings of face `face` of `module` become `inner`, `outer` (kAttract, kNeutral, kRepel);
//   release:  both rings of that face repel, which undocks it (ch. 6.4: "the decoupling is done by
//             changing the polarity of the rings of one module so that the magnet forces become repulsive");
//   drive:    the base controller's setpoints are multiplied by `value` from then on (0: hold still).
struct Command {
    NEUBOT_COMMAND_FIELDS(NEUBOT_MEMBER)
};

// A lone module steering itself on its jets (controllers/homing_controller.hpp): target pose goes to
// position/yaw, target face docks its face 0 onto a free face.
struct HomingSpec {
    NEUBOT_HOMING_FIELDS(NEUBOT_MEMBER)
};

// One struct for every kind, read by kind: none (hold 0), sine, cpg, rotation; jet (constant jet
// thrusts, joints held); schedule (the commands, with the joints driven by the controller of kind `base`,
// built from the other fields); homing; scene (one controller per part of a scene, each on its own
// modules and joints, in order).
struct ControllerSpec {
    NEUBOT_CONTROLLER_FIELDS(NEUBOT_MEMBER)
};

// A triangle mesh replacing the three boxes as collision shape (ch. 6.2), in module units
// (vertices scaled so that the module's side maps to 1).
struct MeshSpec {
    NEUBOT_MESH_FIELDS(NEUBOT_MEMBER)
    bool empty() const { return triangles.empty(); }
};

// A sensor on one face of a module, read every step (sensors.hpp).
struct SensorSpec {
    NEUBOT_SENSOR_FIELDS(NEUBOT_MEMBER)
};

struct RobotSpec {
    NEUBOT_ROBOT_FIELDS(NEUBOT_MEMBER)
};

// A point light. With a path (times increasing, one point each) it moves along the points, linearly
// interpolated, staying at the first before times[0] and at the last after times.back().
struct LightSpec {
    NEUBOT_LIGHT_FIELDS(NEUBOT_MEMBER)
};

// A fixed box in the water: modules collide with it and sensors see it.
struct ObstacleSpec {
    NEUBOT_OBSTACLE_FIELDS(NEUBOT_MEMBER)
};

struct EpisodeSpec {
    NEUBOT_EPISODE_FIELDS(NEUBOT_MEMBER)
};

struct Event {
    NEUBOT_EVENT_FIELDS(NEUBOT_MEMBER)
};

#undef NEUBOT_MEMBER

// Everything recorded in one episode. Arrays are row-major, one row per sample.
struct EpisodeResult {
    Named<Status> status = Status::ok;
    int n_modules = 0;
    int n_joints = 0;
    long steps = 0;       // physics steps taken
    long tree_steps = 0;  // of which the tree step took (PhysicsSettings::solver); ODE the others
    long lcp_errors = 0;  // of which dWorldStep's LCP solver could not pivot and solved inexactly
    int n_signals = 0;
    int n_sensors = 0;
#define NEUBOT_ARRAY(name, shape, doc) std::vector<double> name;
    NEUBOT_RECORDED_ARRAYS(NEUBOT_ARRAY)
#undef NEUBOT_ARRAY
    std::vector<Event> events;
    std::size_t samples() const { return t.size(); }
};

}  // namespace neubot
