// Plain data describing one episode: the robot, the physics settings and what to record.
// These structs mirror the Python spec (neubot.Robot, neubot.Settings) field by field; the bindings
// copy Python objects into them, and nothing here refers to Python. PhysicsSettings and the recorded
// arrays of EpisodeResult are generated from the field lists of fields.hpp.
#pragma once

#include "neubot/fields.hpp"
#include "neubot/neural/cpg.hpp"

#include <array>
#include <cstdint>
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

struct PhysicsSettings {
#define NEUBOT_MEMBER(type, name, value, doc) type name = value;
    NEUBOT_PHYSICS_FIELDS(NEUBOT_MEMBER)
#undef NEUBOT_MEMBER
};

struct ModuleSpec {
    Vec3 position{0, 0, 0};
    Quat orientation{1, 0, 0, 0};
    Vec3 velocity{0, 0, 0};
    Vec3 angular_velocity{0, 0, 0};
    double mass = 1.0;  // resolved by Python (neutral buoyancy unless set)
    double side = 0.1;
    Vec3 external_force{0, 0, 0};         // constant, world frame, at the centre [N]
    Vec3 external_torque{0, 0, 0};        // constant, world frame [N m]
    FacePolarity polarity = kAllAttract;  // at the start; controllers may change it (magnets.hpp)
};

// Two docked faces. The joint is a hinge about the parent face's outward normal.
struct JointSpec {
    int parent = 0;
    int parent_face = 0;
    int child = 1;
    int child_face = 0;
    bool actuated = true;  // a joint that is not actuated is rigid
};

struct SineSpec {
    double amplitude = 0.0;  // [rad]
    double frequency = 1.0;  // [Hz]
    double phase_lag = 0.0;  // [rad] between successive actuated joints
    double offset = 0.0;     // [rad]
};

// Coupled neural oscillators (thesis ch. 10): `count` copies of one unit network, one per actuated joint
// in joint order, coupled by synaptic spreading. setpoint_k = gain * output_k + offset_k.
struct CpgSpec {
    std::vector<double> tau, bias;      // the unit network (LeakyNetwork's dense form)
    std::vector<double> weights;        // n x n row-major, w[target * n + source]
    std::vector<double> drive_weights;  // n x n_drive
    int n_drive = 2;
    int motor_left = 0, motor_right = 4;
    std::vector<CpgCoupling> couplings;
    std::vector<double> drive;             // n_drive tonic levels (BS_l, BS_r), the same for every oscillator
    std::vector<double> offsets;           // one per oscillator [rad]
    double gain = 5.0;                     // Table A.4 'force': the output's amplification (appendix A.3)
    double dt = LeakyNetwork::kDefaultDt;  // the network's own integration step [s]
    std::uint64_t seed = 0;                // the small asymmetry every episode starts from
    // Sensory feedback (ch. 12's future work): each step, drive level d of every oscillator becomes
    //   clip(drive[d] + sum_s feedback[d * n_sensors + s] * x_s, drive_min, drive_max)
    // where x_s is sensor s's reading (RobotSpec::sensors order); with feedback_normalise, a light sensor's
    // x_s is its share of the sum of the light readings (so that only the direction of the light counts,
    // not its distance). Empty feedback: the constant drive above, as in the thesis.
    std::vector<double> feedback;  // n_drive x n_sensors, row-major
    bool feedback_normalise = false;
    double drive_min = 0.8, drive_max = 1.3;  // where the Table 9.3 oscillator oscillates (oscillators.md)
};

// Continuous rotation (thesis ch. 11.6, type_osc 3): the setpoint of actuated joint k turns at
// directions[k] * speed, so the PID makes the joint spin at that constant speed. Joints whose direction
// is 0 are driven by the CPG of ControllerSpec::cpg instead (one oscillator each, in joint order): the
// robots mixing oscillation and rotation that ch. 12 asks for.
struct RotationSpec {
    double speed = 0.8;           // [rad/s]
    std::vector<int> directions;  // one per actuated joint: +1, -1, or 0 (oscillating)
};

// A time-stamped command of the schedule controller, applied at the first step starting at or after t.
//   "thrust":   jet `jet` (-1: all eight) of `module` fires at `value` [N] from then on;
//   "polarity": the rings of face `face` of `module` become `inner`, `outer` (kAttract, kNeutral, kRepel);
//   "release":  both rings of that face repel, which undocks it (ch. 6.4: "the decoupling is done by
//               changing the polarity of the rings of one module so that the magnet forces become repulsive");
//   "drive":    the base controller's setpoints are multiplied by `value` from then on (0: hold still).
struct Command {
    double t = 0.0;
    std::string kind = "thrust";
    int module = 0;
    int face = 0;
    int jet = -1;
    double value = 0.0;
    int inner = kAttract, outer = kAttract;
};

// A lone module steering itself on its jets (controllers/homing_controller.hpp).
struct HomingSpec {
    std::string target = "pose";           // "pose": to position/yaw; "face": dock its face 0 onto a free face
    Vec3 position{0, 0, 0};                // "pose" [m]
    double yaw = 0.0;                      // "pose": heading of its +x axis about z [rad]
    std::vector<int> target_faces;         // "face": the faces of other modules it may dock onto (empty: any)
    double range = 2.0;                    // "face": how far its sensor sees [m]
    double start = 0.0;                    // [s]: idle, its magnets neutral, until then
    int offer = 1;                         // the face it makes attract once docked (-1: none)
    double kp = 0.5, kd = 2.0;             // position gains [N/m], [N s/m]
    double kp_yaw = 0.01, kd_yaw = 0.005;  // heading gains [N m/rad], [N m s/rad]
};

struct ControllerSpec {
    // "none" (hold 0), "sine", "cpg", "rotation"; "jet" (constant jet thrusts, joints held); "schedule"
    // (the commands, with the joints driven by the controller of kind `base`, built from the other fields);
    // "homing"; "scene" (one controller per part of a scene, each on its own modules and joints).
    std::string kind = "none";
    SineSpec sine;
    CpgSpec cpg;
    RotationSpec rotation;
    std::vector<double> jet_thrust;  // "jet": one thrust per jet [N], for every module
    std::vector<Command> commands;   // "schedule", sorted by time
    std::string base = "none";       // "schedule": the kind that drives the joints
    HomingSpec homing;
    std::vector<ControllerSpec> parts;  // "scene": in order, each on consecutive modules and joints
    std::vector<int> part_modules;      // "scene": how many modules each part has
    std::vector<int> part_actuated;     // "scene": and how many actuated joints
};

// A triangle mesh replacing the three boxes as collision shape (ch. 6.2), in module units
// (vertices scaled so that the module's side maps to 1).
struct MeshSpec {
    std::vector<double> vertices;  // x0 y0 z0 x1 ...
    std::vector<int> triangles;    // i0 j0 k0 i1 ...
    bool empty() const { return triangles.empty(); }
};

// A sensor on one face of a module, read every step (sensors.hpp).
struct SensorSpec {
    int module = 0;
    int face = 0;
    std::string kind = "light";  // "light" or "proximity"
    double range = 1.0;          // proximity: how far along the face normal it looks [m]
    bool occlusion = false;      // light: a ray test; anything between the face and a light hides it
};

struct RobotSpec {
    std::vector<ModuleSpec> modules;
    std::vector<JointSpec> joints;
    ControllerSpec controller;
    MeshSpec mesh;
    std::vector<SensorSpec> sensors;
};

// A point light. With a path (times increasing, one point each) it moves along the points, linearly
// interpolated, staying at the first before times[0] and at the last after times.back().
struct LightSpec {
    Vec3 position{0, 0, 0};  // used when the path is empty
    double intensity = 1.0;  // I: a sensor facing it at distance d reads I / d^2
    std::vector<double> times;
    std::vector<Vec3> points;
};

// A fixed box in the water: modules collide with it and sensors see it.
struct ObstacleSpec {
    Vec3 position{0, 0, 0};
    Vec3 size{1, 1, 1};  // edge lengths along the box's own axes [m]
    Quat orientation{1, 0, 0, 0};
};

struct EpisodeSpec {
    RobotSpec robot;
    PhysicsSettings settings;
    std::vector<LightSpec> lights;
    std::vector<ObstacleSpec> obstacles;
    double duration = 30.0;     // [s]
    double sample_every = 1.0;  // [s]
};

struct Event {
    double t = 0.0;
    std::string kind;  // "dock", "undock", "joint_broken", "unstable", "nan", "ode_error"
    int joint = -1;    // the joint concerned, or -1
    std::string detail;
    std::array<int, 2> modules{-1, -1};  // dock, undock, joint_broken: the two modules (parent, child)
    std::array<int, 2> faces{-1, -1};    // and their faces
    double offset = 0.0;                 // dock: the child's turn about the parent face's normal [rad]
};

// Everything recorded in one episode. Arrays are row-major, one row per sample.
struct EpisodeResult {
    std::string status = "ok";  // "ok", "nan", "unstable", "stacked", "ode_error"
    int n_modules = 0;
    int n_joints = 0;
    long steps = 0;  // physics steps taken
    int n_signals = 0;
    int n_sensors = 0;
#define NEUBOT_ARRAY(name, shape, doc) std::vector<double> name;
    NEUBOT_RECORDED_ARRAYS(NEUBOT_ARRAY)
#undef NEUBOT_ARRAY
    std::vector<Event> events;
    std::size_t samples() const { return t.size(); }
};

}  // namespace neubot
