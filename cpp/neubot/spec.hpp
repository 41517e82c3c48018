// Plain data describing one episode: the robot, the physics settings and what to record.
// These structs mirror the Python spec (neubot.Robot, neubot.Settings) field by field; the bindings
// copy Python objects into them, and nothing here refers to Python.
#pragma once

#include "neubot/neural/cpg.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace neubot {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // (w, x, y, z), as ODE stores it

// Thesis Table A.4 plus what the thesis leaves implicit (module size, seabed, guards).
struct PhysicsSettings {
    double dt = 0.0075;              // time step [s]
    double g = 9.81;                 // gravitational acceleration [m/s^2]
    double rho = 1000.0;             // density of water [kg/m^3]
    double c_d = 1.0;                // translational drag coefficient (ch. 6.3)
    double c_t = 1.0;                // rotational drag coefficient (ch. 6.3)
    double module_mu = 0.4;          // contact friction coefficient
    double module_bounce = 0.0;      // contact restitution
    double module_cfm = 0.15;        // contact constraint force mixing
    double module_erp = 0.2;         // contact error reduction
    double joint_force_limit = 11.0; // a joint whose constraint force exceeds this breaks [N]
    double world_cfm = 0.001;
    double world_erp = 0.2;
    double kp = 0.1;                 // PID gains (ch. 6.6)
    double ki = 0.0001;
    double kd = 0.07;
    double force = 5.0;              // C, the PID output multiplier
    bool seabed = true;              // a horizontal plane at z = seabed_z
    double seabed_z = -1.0;
    double surface_z = 10.0;         // water surface, for the depth sensor only
    double max_angular_speed = 30.0; // thesis 11.3 guard [rad/s], checked every guard_interval
    double guard_interval = 1.0;     // [s]
    double box_ratio = 0.7;          // cross-section of each of the three collision boxes / side (ch. 6.2)
};

struct ModuleSpec {
    Vec3 position{0, 0, 0};
    Quat orientation{1, 0, 0, 0};
    Vec3 velocity{0, 0, 0};
    Vec3 angular_velocity{0, 0, 0};
    double mass = 1.0;               // resolved by Python (neutral buoyancy unless set)
    double side = 0.1;
    Vec3 external_force{0, 0, 0};    // constant, world frame, at the centre [N]
    Vec3 external_torque{0, 0, 0};   // constant, world frame [N m]
};

// Two docked faces. The joint is a hinge about the parent face's outward normal.
struct JointSpec {
    int parent = 0;
    int parent_face = 0;
    int child = 1;
    int child_face = 0;
    bool actuated = true;            // a joint that is not actuated is rigid
};

struct SineSpec {
    double amplitude = 0.0;          // [rad]
    double frequency = 1.0;          // [Hz]
    double phase_lag = 0.0;          // [rad] between successive actuated joints
    double offset = 0.0;             // [rad]
};

// Coupled neural oscillators (thesis ch. 10): `count` copies of one unit network, one per actuated joint
// in joint order, coupled by synaptic spreading. setpoint_k = gain * output_k + offset_k.
struct CpgSpec {
    std::vector<double> tau, bias;   // the unit network (LeakyNetwork's dense form)
    std::vector<double> weights;     // n x n row-major, w[target * n + source]
    std::vector<double> drive_weights;  // n x n_drive
    int n_drive = 2;
    int motor_left = 0, motor_right = 4;
    std::vector<CpgCoupling> couplings;
    std::vector<double> drive;       // n_drive tonic levels (BS_l, BS_r), the same for every oscillator
    std::vector<double> offsets;     // one per oscillator [rad]
    double gain = 5.0;               // Table A.4 'force': the output's amplification (appendix A.3)
    double dt = 0.0025;              // the network's own integration step [s]
    std::uint64_t seed = 0;          // the small asymmetry every episode starts from
};

// Continuous rotation (thesis ch. 11.6, type_osc 3): the setpoint of actuated joint k turns at
// directions[k] * speed, so the PID makes the joint spin at that constant speed. Joints whose direction
// is 0 are driven by the CPG of ControllerSpec::cpg instead (one oscillator each, in joint order): the
// robots mixing oscillation and rotation that ch. 12 asks for.
struct RotationSpec {
    double speed = 0.8;              // [rad/s]
    std::vector<int> directions;     // one per actuated joint: +1, -1, or 0 (oscillating)
};

struct ControllerSpec {
    std::string kind = "none";       // "none" (hold 0), "sine", "cpg" or "rotation"
    SineSpec sine;
    CpgSpec cpg;
    RotationSpec rotation;
};

// A triangle mesh replacing the three boxes as collision shape (ch. 6.2), in module units
// (vertices scaled so that the module's side maps to 1).
struct MeshSpec {
    std::vector<double> vertices;    // x0 y0 z0 x1 ...
    std::vector<int> triangles;      // i0 j0 k0 i1 ...
    bool empty() const { return triangles.empty(); }
};

struct RobotSpec {
    std::vector<ModuleSpec> modules;
    std::vector<JointSpec> joints;
    ControllerSpec controller;
    MeshSpec mesh;
};

struct EpisodeSpec {
    RobotSpec robot;
    PhysicsSettings settings;
    double duration = 30.0;          // [s]
    double sample_every = 1.0;       // [s]
};

struct Event {
    double t = 0.0;
    std::string kind;                // "joint_broken", "unstable", "nan", "ode_error"
    int joint = -1;                  // the joint concerned, or -1
    std::string detail;
};

// Everything recorded in one episode. Arrays are row-major, one row per sample.
struct EpisodeResult {
    std::string status = "ok";       // "ok", "nan", "unstable", "stacked", "ode_error"
    int n_modules = 0;
    int n_joints = 0;
    long steps = 0;                  // physics steps taken
    std::vector<double> t;           // [S]
    std::vector<double> com;         // [S x 3] mass-weighted centre
    std::vector<double> positions;   // [S x M x 3]
    std::vector<double> quaternions; // [S x M x 4] (w, x, y, z)
    std::vector<double> joint_angles;// [S x J] hinge angle since placement; NaN for broken joints
    std::vector<double> setpoints;   // [S x J] controller setpoint per joint (0 for rigid ones)
    std::vector<double> depth;       // [S x M] pressure sensor: depth below the surface [m]
    int n_signals = 0;
    std::vector<double> neural;      // [S x n_signals] the controller's signals (CPG: each oscillator's output)
    std::vector<Event> events;
    std::size_t samples() const { return t.size(); }
};

}  // namespace neubot
