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
    Vec3 external_force{0, 0, 0};   // constant, world frame, at the centre [N]
    Vec3 external_torque{0, 0, 0};  // constant, world frame [N m]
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

struct ControllerSpec {
    std::string kind = "none";  // "none" (hold 0), "sine", "cpg" or "rotation"
    SineSpec sine;
    CpgSpec cpg;
    RotationSpec rotation;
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
    std::string kind;  // "joint_broken", "unstable", "nan", "ode_error"
    int joint = -1;    // the joint concerned, or -1
    std::string detail;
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
