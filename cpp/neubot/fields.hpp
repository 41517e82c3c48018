// The field lists of the spec structs and the name lists of their enums, one line per field or name (as
// MuJoCo's mjxmacro.h): each list is expanded into the struct or enum (spec.hpp), its Python binding
// (bind_physics.cpp), its checks (check_spec.cpp) and the tables Python loops over, so a new setting,
// controller field or recorded array is written here once.
#pragma once

// The field lists of the spec structs: X(type, name, default, check, lo, hi, doc), one line per field.
// spec.hpp expands each into its struct, bind_physics.cpp into the Python class (with `fields`,
// `defaults` and `bounds`, which Python validates with), check_spec.cpp into the field's range check,
// the one place each field is checked. `check` says how lo and hi bound the value (of each element, for
// an array or list):
//   closed  lo <= x <= hi, finite unless hi is infinite (an infinite friction or break limit: "never")
//   above   lo < x <= hi, finite
//   norm    finite, Euclidean norm at most hi (a vector)
//   unit    a unit quaternion
//   any     not bounded here: nested specs (checked field by field in turn), NaN that the guards turn
//           into a status, or a value whose bounds depend on others (check_spec.cpp's relations)
// A doc's first [bracket] is the unit, which messages give with the bound. A default holding commas is
// parenthesised. The bounds' names are NEUBOT_BOUNDS' (check_spec.hpp says why).

// PhysicsSettings: thesis Table A.4 plus what the thesis leaves implicit (module size, seabed, guards).
// Python's Settings takes its defaults from here; the products force * kp, ki, kd are bounded apart.
#define NEUBOT_PHYSICS_FIELDS(X)                                                                                     \
    X(double, dt, 0.0075, closed, kMinDt, kMaxDt, "time step [s]")                                                   \
    X(double, g, 9.81, closed, 0, kMaxCoefficient, "gravitational acceleration [m/s^2]")                             \
    X(double, rho, 1000.0, closed, 0, kMaxCoefficient, "density of water [kg/m^3]")                                  \
    X(double, c_d, 1.0, closed, 0, kMaxCoefficient, "translational drag coefficient (ch. 6.3)")                      \
    X(double, c_t, 1.0, closed, 0, kMaxCoefficient, "rotational drag coefficient (ch. 6.3)")                         \
    X(double, module_mu, 0.4, closed, 0, kInf, "contact friction coefficient")                                       \
    X(double, module_bounce, 0.0, closed, 0, 1, "contact restitution")                                               \
    X(double, module_cfm, 0.15, closed, 0, kMaxCoefficient, "contact constraint force mixing")                       \
    X(double, module_erp, 0.2, closed, 0, 1, "contact error reduction")                                              \
    X(int, module_contacts, 0, closed, 0, 1000000,                                                                   \
      "most contact points between two modules, their patch's stiffness kept (contact_patch.hpp); 0: all")           \
    X(double, joint_force_limit, 11.0, closed, 0, kInf, "a joint whose constraint force exceeds this breaks [N]")    \
    X(double, world_cfm, 0.001, closed, 0, kMaxCoefficient, "global constraint force mixing")                        \
    X(double, world_erp, 0.2, closed, 0, 1, "global error reduction")                                                \
    X(double, kp, 0.1, closed, 0, kMaxGain, "PID proportional gain (ch. 6.6)")                                       \
    X(double, ki, 0.0001, closed, 0, kMaxGain, "PID integral gain")                                                  \
    X(double, kd, 0.07, closed, 0, kMaxGain, "PID derivative gain")                                                  \
    X(double, force, 5.0, closed, 0, kMaxGain, "C, the PID output multiplier")                                       \
    X(Named<MotorReading>, motor, MotorReading::per_step, any, 0, 0,                                                 \
      "how the PID of ch. 6.6 reads its gains: per_step or literal (motor.hpp)")                                     \
    X(Named<JointBreak>, joint_break, JointBreak::total, any, 0, 0,                                                  \
      "which force breaks a joint above joint_force_limit: total or separating (world.cpp)")                         \
    X(double, joint_break_after, 0.0, closed, 0, kInf, "joints cannot break before this time [s] (world.cpp)")       \
    X(bool, seabed, true, any, 0, 1, "a horizontal plane at z = seabed_z")                                           \
    X(double, seabed_z, -1.0, closed, -kMaxLength, kMaxLength, "height of the seabed [m]")                           \
    X(double, surface_z, 10.0, closed, -kMaxLength, kMaxLength, "water surface, for the depth sensor only [m]")      \
    X(double, max_angular_speed, 30.0, closed, 1e-9, kMaxCoefficient,                                                \
      "thesis 11.3 guard [rad/s], checked every guard_interval")                                                     \
    X(double, guard_interval, 1.0, closed, 1e-9, kMaxLength, "[s]")                                                  \
    X(double, box_ratio, 0.7, above, 0, 1, "cross-section of each of the three collision boxes / side (ch. 6.2)")    \
    X(bool, magnets, false, any, 0, 1, "magnetic faces and docking (ch. 6.4); off in Part II")                       \
    /* Magnets and jets add to a module's load: bounded so that the sum stays near kMaxLoad. */                      \
    X(double, p_magnet, 9.0, closed, 0, kMaxCoefficient,                                                             \
      "force of one magnet ring pair at touching distance [N] (Table A.4)")                                          \
    X(double, magnet_depth, 0.005, closed, kMinSide * 1e-3, kMaxSide,                                                \
      "depth of the ring centres behind their face [m] (d_0 = 2 depth > 0)")                                         \
    X(double, magnet_range, 0.05, closed, 0, kMaxSide, "radius of a ring's sphere of action (ch. 6.4) [m]")          \
    X(double, dock_distance, 0.005, closed, 0, kMaxSide, "face centres closer than this dock [m]")                   \
    X(double, dock_angle, 0.1, closed, 0, M_PI, "face normals opposite within this angle dock [rad]")                \
    X(double, jet_max_thrust, 0.05, closed, 0, kMaxLoad / kJets,                                                     \
      "maximum thrust of one of the eight water jets [N] (ch. 3.1)")                                                 \
    X(double, ballast, 0.0, closed, 0, kMaxSide, "centre of mass below the centre [m]: a righting couple (ch. 3.1)") \
    X(bool, merge_rigid, true, any, 0, 1,                                                                            \
      "modules joined by rigid joints are one body (unbreakable; rigid_group.hpp)")                                  \
    X(int, dense_joints, 20, closed, 0, 1000000000,                                                                  \
      "a world with more joints than this steps with ODE's iterative QuickStep (world.hpp)")                         \
    X(int, dense_contacts, 0, closed, 0, 1000000000,                                                                 \
      "a step with more contact points than this steps with QuickStep too (world.hpp); 0: contacts do not count")    \
    X(int, quick_iterations, 40, closed, 1, 100000, "QuickStep's iterations per step")                               \
    X(Named<Solver>, solver, Solver::ode, any, 0, 0, "which step solves the constraints: ode or tree (tree_step.hpp)")

// One module at placement (Python resolves the mass: neutral buoyancy unless set).
#define NEUBOT_MODULE_FIELDS(X)                                                                             \
    X(Vec3, position, (Vec3{0, 0, 0}), closed, -kMaxLength, kMaxLength, "[m]")                              \
    X(Quat, orientation, (Quat{1, 0, 0, 0}), unit, 0, 0, "(w, x, y, z)")                                    \
    X(Vec3, velocity, (Vec3{0, 0, 0}), norm, 0, kMaxSpeed, "[m/s]")                                         \
    X(Vec3, angular_velocity, (Vec3{0, 0, 0}), norm, 0, kMaxSpeed, "[rad/s]")                               \
    X(double, mass, 1.0, closed, kMinMass, kMaxMass, "[kg]")                                                \
    X(double, side, 0.1, closed, kMinSide, kMaxSide, "[m]")                                                 \
    X(Vec3, external_force, (Vec3{0, 0, 0}), norm, 0, kMaxLoad, "constant, world frame, at the centre [N]") \
    X(Vec3, external_torque, (Vec3{0, 0, 0}), norm, 0, kMaxLoad, "constant, world frame [N m]")             \
    X(FacePolarity, polarity, kAllAttract, closed, kRepel, kAttract,                                        \
      "ring polarities at the start, by face * 2 + ring; controllers may change them (magnets.hpp)")

// Two docked faces; the joint is a hinge about the parent face's outward normal. Module indices are
// checked against the robot.
#define NEUBOT_JOINT_FIELDS(X)                                             \
    X(int, parent, 0, any, 0, 0, "module index")                           \
    X(int, parent_face, 0, closed, 0, 5, "face of the parent (Fig. 11.2)") \
    X(int, child, 1, any, 0, 0, "module index")                            \
    X(int, child_face, 0, closed, 0, 5, "face of the child")               \
    X(bool, actuated, true, any, 0, 1, "a joint that is not actuated is rigid")

// The sine baseline (ch. 8). Unbounded: a non-finite setpoint ends the episode as "nan".
#define NEUBOT_SINE_FIELDS(X)                                                        \
    X(double, amplitude, 0.0, any, 0, 0, "[rad]")                                    \
    X(double, frequency, 1.0, any, 0, 0, "[Hz]")                                     \
    X(double, phase_lag, 0.0, any, 0, 0, "[rad] between successive actuated joints") \
    X(double, offset, 0.0, any, 0, 0, "[rad]")                                       \
    X(double, ramp, 0.0, closed, 0, kHuge, "the amplitude grows from 0 over the first ramp seconds [s]")

// Coupled neural oscillators (ch. 10): the unit network is checked by LeakyNetwork and Cpg, the feedback
// against the sensors by check_spec.cpp; spec.hpp's CpgSpec says what each field does.
#define NEUBOT_CPG_FIELDS(X)                                                                              \
    X(std::vector<double>, tau, {}, any, 0, 0, "the unit network's time constants [s]")                   \
    X(std::vector<double>, bias, {}, any, 0, 0, "its biases")                                             \
    X(std::vector<double>, weights, {}, any, 0, 0, "n x n row-major, w[target * n + source]")             \
    X(std::vector<double>, drive_weights, {}, any, 0, 0, "n x n_drive")                                   \
    X(int, n_drive, 2, any, 0, 0, "drive levels")                                                         \
    X(int, motor_left, 0, any, 0, 0, "motoneuron M_l")                                                    \
    X(int, motor_right, 4, any, 0, 0, "motoneuron M_r")                                                   \
    X(std::vector<CpgCoupling>, couplings, {}, any, 0, 0, "synaptic spreading between oscillators")       \
    X(std::vector<double>, drive, {}, any, 0, 0, "n_drive tonic levels (BS_l, BS_r), every oscillator's") \
    X(std::vector<double>, offsets, {}, any, 0, 0, "one per oscillator [rad]")                            \
    X(double, gain, 5.0, any, 0, 0, "Table A.4 'force': the output's amplification (appendix A.3)")       \
    X(double, dt, LeakyNetwork::kDefaultDt, closed, kMinDt, kHuge,                                        \
      "the network's own integration step [s], as small as the physics step's bound: far below it one "   \
      "physics step would take minutes, between Ctrl-C's checks")                                         \
    X(std::uint64_t, seed, 0, any, 0, 0, "the small asymmetry every episode starts from")                 \
    X(std::vector<double>, feedback, {}, closed, -kMaxFeedbackGain, kMaxFeedbackGain,                     \
      "n_drive x n_sensors gains, row-major (empty: the constant drive of the thesis)")                   \
    X(bool, feedback_normalise, false, any, 0, 1, "a light sensor reads its share of the light readings") \
    X(double, drive_min, 0.8, closed, -kHuge, kHuge, "the fed-back drive's clip (oscillators.md)")        \
    X(double, drive_max, 1.3, closed, -kHuge, kHuge, "")

// Continuous rotation (ch. 11.6); one direction per actuated joint, 0 for those the CPG drives.
#define NEUBOT_ROTATION_FIELDS(X)                                                                       \
    X(double, speed, 0.8, closed, -kHuge, kHuge, "[rad/s]")                                             \
    X(std::vector<int>, directions, {}, closed, -1, 1, "+1, -1, or 0 (oscillating)")                    \
    X(Named<RotationDrive>, drive, RotationDrive::speed, any, 0, 0, "speed (a PID setpoint) or torque") \
    X(double, torque, 0.4, closed, 0, 1e6, "[N m] on each of the two modules, in opposite senses (torque)")

// A command of the schedule controller (spec.hpp's Command says what each kind does). Its module, face
// and value are bounded by kind and robot (check_spec.cpp).
#define NEUBOT_COMMAND_FIELDS(X)                                                                      \
    X(double, t, 0.0, closed, -kHuge, kHuge, "[s]")                                                   \
    X(Named<CommandKind>, kind, CommandKind::thrust, any, 0, 0, "thrust, polarity, release or drive") \
    X(int, module, 0, any, 0, 0, "module index")                                                      \
    X(int, face, 0, any, 0, 0, "polarity, release: the face")                                         \
    X(int, jet, -1, closed, -1, kJets - 1, "thrust: the jet (-1: all eight)")                         \
    X(double, value, 0.0, any, 0, 0, "thrust [N] or drive")                                           \
    X(int, inner, kAttract, closed, kRepel, kAttract, "polarity: the inner ring's")                   \
    X(int, outer, kAttract, closed, kRepel, kAttract, "polarity: the outer ring's")

// A lone module steering itself on its jets (controllers/homing_controller.hpp).
#define NEUBOT_HOMING_FIELDS(X)                                                                          \
    X(Named<HomingTarget>, target, HomingTarget::pose, any, 0, 0, "pose or face")                        \
    X(Vec3, position, (Vec3{0, 0, 0}), closed, -kHuge, kHuge, "pose: where to [m]")                      \
    X(double, yaw, 0.0, closed, -kHuge, kHuge, "pose: heading of its +x axis about z [rad]")             \
    X(std::vector<int>, target_faces, {}, closed, 0, 5, "face: the faces it may dock onto (empty: any)") \
    X(double, range, 2.0, closed, 0, kHuge, "face: how far its sensor sees [m]")                         \
    X(double, start, 0.0, closed, 0, kHuge, "[s]: idle, its magnets neutral, until then")                \
    X(int, offer, 1, closed, -1, 5, "the face it makes attract once docked, 1 to 5 (-1: none)")          \
    X(double, kp, 0.5, closed, 0, kHuge, "position gain [N/m]")                                          \
    X(double, kd, 2.0, closed, 0, kHuge, "[N s/m]")                                                      \
    X(double, kp_yaw, 0.01, closed, 0, kHuge, "heading gain [N m/rad]")                                  \
    X(double, kd_yaw, 0.005, closed, 0, kHuge, "[N m s/rad]")

// A robot's controller: `kind` picks which of the other fields it reads (spec.hpp's ControllerSpec).
#define NEUBOT_CONTROLLER_FIELDS(X)                                                                          \
    X(Named<ControllerKind>, kind, ControllerKind::none, any, 0, 0,                                          \
      "none, sine, cpg, rotation, jet, schedule, homing or scene")                                           \
    X(SineSpec, sine, {}, any, 0, 0, "sine")                                                                 \
    X(CpgSpec, cpg, {}, any, 0, 0, "cpg; rotation: drives the joints of direction 0")                        \
    X(RotationSpec, rotation, {}, any, 0, 0, "rotation")                                                     \
    X(std::vector<double>, jet_thrust, {}, closed, 0, kHuge, "jet: one thrust per jet [N], every module's")  \
    X(std::vector<Command>, commands, {}, any, 0, 0, "schedule: sorted by time")                             \
    X(Named<ControllerKind>, base, ControllerKind::none, any, 0, 0, "schedule: the kind driving the joints") \
    X(HomingSpec, homing, {}, any, 0, 0, "homing")                                                           \
    X(std::vector<ControllerSpec>, parts, {}, any, 0, 0, "scene: each on consecutive modules and joints")    \
    X(std::vector<int>, part_modules, {}, any, 0, 0, "scene: how many modules each part has")                \
    X(std::vector<int>, part_actuated, {}, any, 0, 0, "scene: and how many actuated joints")

// A collision mesh in module units (checked whole by mesh_problem).
#define NEUBOT_MESH_FIELDS(X)                                          \
    X(std::vector<double>, vertices, {}, any, 0, 0, "x0 y0 z0 x1 ...") \
    X(std::vector<int>, triangles, {}, any, 0, 0, "i0 j0 k0 i1 ...")

// A sensor on one face of a module (sensors.hpp).
#define NEUBOT_SENSOR_FIELDS(X)                                                                          \
    X(int, module, 0, any, 0, 0, "module index")                                                         \
    X(int, face, 0, closed, 0, 5, "face (Fig. 11.2)")                                                    \
    X(Named<SensorKind>, kind, SensorKind::light, any, 0, 0, "light or proximity")                       \
    X(double, range, 1.0, above, 0, kMaxLength, "proximity: how far along the face normal it looks [m]") \
    X(bool, occlusion, false, any, 0, 1, "light: a ray test; anything between the face and a light hides it")

#define NEUBOT_ROBOT_FIELDS(X)                                 \
    X(std::vector<ModuleSpec>, modules, {}, any, 0, 0, "")     \
    X(std::vector<JointSpec>, joints, {}, any, 0, 0, "")       \
    X(ControllerSpec, controller, {}, any, 0, 0, "")           \
    X(MeshSpec, mesh, {}, any, 0, 0, "empty: the three boxes") \
    X(std::vector<SensorSpec>, sensors, {}, any, 0, 0, "")

// A point light; with a path (increasing times, one point each) it moves along it (spec.hpp's LightSpec).
#define NEUBOT_LIGHT_FIELDS(X)                                                                               \
    X(Vec3, position, (Vec3{0, 0, 0}), closed, -kMaxLength, kMaxLength, "[m], when the path is empty")       \
    X(double, intensity, 1.0, closed, 0, kMaxIntensity, "I: a sensor facing it at distance d reads I / d^2") \
    X(std::vector<double>, times, {}, closed, -kHuge, kHuge, "[s]")                                          \
    X(std::vector<Vec3>, points, {}, closed, -kMaxLength, kMaxLength, "[m]")

// A fixed box in the water: modules collide with it and sensors see it.
#define NEUBOT_OBSTACLE_FIELDS(X)                                                                     \
    X(Vec3, position, (Vec3{0, 0, 0}), closed, -kMaxLength, kMaxLength, "[m]")                        \
    X(Vec3, size, (Vec3{1, 1, 1}), above, 0, kMaxLength, "edge lengths along the box's own axes [m]") \
    X(Quat, orientation, (Quat{1, 0, 0, 0}), unit, 0, 0, "(w, x, y, z)")

// One episode; duration and sample_every are bounded in steps of dt (check_spec.cpp).
#define NEUBOT_EPISODE_FIELDS(X)                                                                      \
    X(RobotSpec, robot, {}, any, 0, 0, "")                                                            \
    X(PhysicsSettings, settings, {}, any, 0, 0, "")                                                   \
    X(std::vector<LightSpec>, lights, {}, any, 0, 0, "")                                              \
    X(std::vector<ObstacleSpec>, obstacles, {}, any, 0, 0, "")                                        \
    X(double, duration, 30.0, any, 0, 0, "[s]")                                                       \
    X(double, sample_every, 1.0, any, 0, 0, "[s]")                                                    \
    X(bool, end_when_broken, false, any, 0, 1, "a joint that breaks ends the episode, status broken") \
    X(double, max_seconds, 0.0, closed, 0, kHuge, "wall-clock budget [s] (0: none), status over_budget")

// What happened during an episode (read-only in Python).
#define NEUBOT_EVENT_FIELDS(X)                                                                               \
    X(double, t, 0.0, any, 0, 0, "[s]")                                                                      \
    X(Named<EventKind>, kind, EventKind::ok, any, 0, 0, "a status, dock, undock or joint_broken")            \
    X(int, joint, -1, any, 0, 0, "the joint concerned, or -1")                                               \
    X(std::string, detail, {}, any, 0, 0, "")                                                                \
    X(IntPair, modules, (IntPair{-1, -1}), any, 0, 0, "dock, undock, joint_broken: the two (parent, child)") \
    X(IntPair, faces, (IntPair{-1, -1}), any, 0, 0, "and their faces")                                       \
    X(double, offset, 0.0, any, 0, 0, "dock: the child's turn about the parent face's normal [rad]")

// EpisodeResult's recorded arrays, row-major, one row per sample: X(name, (shape of one sample), doc).
// The shape is written in terms of `r`, the EpisodeResult; () is a scalar per sample.
#define NEUBOT_RECORDED_ARRAYS(X)                                                                            \
    X(t, (), "[S] time of each sample [s]")                                                                  \
    X(com, (3), "[S x 3] mass-weighted centre")                                                              \
    X(positions, (r.n_modules, 3), "[S x M x 3]")                                                            \
    X(quaternions, (r.n_modules, 4), "[S x M x 4] (w, x, y, z)")                                             \
    X(joint_angles, (r.n_joints),                                                                            \
      "[S x J] the spec's joints: hinge angle since placement; NaN once broken or undocked")                 \
    X(setpoints, (r.n_joints), "[S x J] controller setpoint per joint (0 for rigid ones)")                   \
    X(depth, (r.n_modules), "[S x M] pressure sensor: depth below the surface [m]")                          \
    X(neural, (r.n_signals), "[S x n_signals] the controller's signals (CPG: each oscillator's output)")     \
    X(thrust, (r.n_modules, kJets), "[S x M x 8] thrust of each jet [N] (propulsion.hpp)")                   \
    X(polarity, (r.n_modules, 6 * kRings), "[S x M x 12] ring polarities, [face * 2 + ring]: 1, 0, -1")      \
    X(sensor_values, (r.n_sensors), "[S x n_sensors] the robot's face sensors, in RobotSpec::sensors order") \
    X(contacts, (), "[S] contact points a step: the mean since the previous sample (0 at the first)")

// The bounds every spec keeps (check_spec.hpp says why): X(type, constant, Python name, value, doc).
// check_spec.hpp defines the constants from it, and Python reads them as neubot._core.BOUNDS.
#define NEUBOT_BOUNDS(X)                                                                                    \
    X(double, kMinDt, min_dt, 1e-6, "[s]")                                                                  \
    X(double, kMaxDt, max_dt, 0.1, "[s]")                                                                   \
    X(double, kMaxSteps, max_steps, 1e8, "per episode: about 20 minutes of a 6-module snake")               \
    X(double, kMaxSamples, max_samples, 1e6, "recorded samples per episode")                                \
    X(double, kMaxGain, max_gain, 1e6, "force * kp, force * kd, force * ki")                                \
    X(double, kMaxCoefficient, max_coefficient, 1e6, "g, rho, c_d, c_t, cfm, max_angular_speed")            \
    X(double, kMaxLength, max_length, 1e6, "|positions|, |seabed_z|, |surface_z| [m]")                      \
    X(double, kMinSide, min_side, 1e-3, "module side [m]")                                                  \
    X(double, kMaxSide, max_side, 1e3, "module side [m]")                                                   \
    X(double, kMinMass, min_mass, 1e-6, "module mass [kg]")                                                 \
    X(double, kMaxMass, max_mass, 1e9, "module mass [kg]")                                                  \
    X(double, kMaxSpeed, max_speed, 1e3, "initial |v| [m/s] and |w| [rad/s]: the World's runaway bound")    \
    X(double, kMaxLoad, max_load, 1e9, "|external_force| [N], |external_torque| [N m]")                     \
    X(double, kMaxSetpoint, max_setpoint, 1e6, "|setpoint| [rad] beyond which a step ends as \"unstable\"") \
    X(double, kMaxMeshExtent, max_mesh_extent, 1.0, "|vertex coordinate| in units of the side (cube: 0.5)") \
    X(double, kMaxIntensity, max_intensity, 1e9, "a light's I (a face facing it at 1 m reads I)")           \
    X(double, kMaxFeedbackGain, max_feedback_gain, 1e6, "|CPG feedback gain| (sensory_drive.hpp)")          \
    X(int, kMinMeshTriangles, min_mesh_triangles, 4, "a tetrahedron")                                       \
    X(double, kMinMeshVolume, min_mesh_volume, 1e-3, "enclosed volume in units of side^3 (a unit cube is 1)")

// The enums, X(name, doc): named.hpp makes each an enum class; Python sees the names as strings.
// How an episode ends, EpisodeResult::status. Python reads them as neubot._core.STATUSES.
#define NEUBOT_STATUSES(X)                                                                                     \
    X(ok, "the episode ran to its end")                                                                        \
    X(nan, "a non-finite value appeared: a setpoint, a water force or a module's state")                       \
    X(unstable, "a module spun past max_angular_speed (thesis 11.3) or ran away, or a setpoint ran away")      \
    X(stacked,                                                                                                 \
      "modules interpenetrate each other (thesis 11.3), an obstacle or the seabed at placement: nothing was "  \
      "simulated")                                                                                             \
    X(ode_error, "ODE itself reported an error (a last resort: the bounds keep it out of reach)")              \
    X(sunk, "a module fell through the seabed: heavier than its contacts hold (checked every guard_interval)") \
    X(broken, "a joint broke in an episode set to end there (end_when_broken: a task whose policy fails it)")  \
    X(over_budget, "the episode's wall-clock budget ran out (max_seconds): depends on the machine's speed")

// Events besides an episode's end (which records its status as an event of that kind).
#define NEUBOT_EVENT_KINDS(X)                                 \
    X(dock, "two faces docked (ch. 6.4): a new joint")        \
    X(undock, "a joint's faces repelled and it was released") \
    X(joint_broken, "a joint's constraint force exceeded joint_force_limit (thesis 6.4)")

// ControllerSpec::kind, each built by its entry in make_controller.cpp's table.
#define NEUBOT_CONTROLLER_KINDS(X)                                                           \
    X(none, "hold every joint at its placement angle")                                       \
    X(sine, "a travelling sine wave (ch. 8)")                                                \
    X(cpg, "coupled neural oscillators (ch. 10), with sensory feedback (ch. 12)")            \
    X(rotation, "continuous rotation (ch. 11.6), a CPG on the joints of direction 0")        \
    X(jet, "constant jet thrusts, joints held")                                              \
    X(schedule, "time-stamped commands, the joints driven by the controller of kind `base`") \
    X(homing, "a lone module steering itself on its jets")                                   \
    X(scene, "one controller per part of a scene")

#define NEUBOT_COMMAND_KINDS(X)                                                 \
    X(thrust, "jet `jet` (-1: all eight) of `module` fires at `value` [N]")     \
    X(polarity, "the rings of face `face` of `module` become `inner`, `outer`") \
    X(release, "both rings of that face repel, which undocks it (ch. 6.4)")     \
    X(drive, "the base controller's setpoints are multiplied by `value` (0: hold still)")

// Which step solves a world's constraints (world.cpp, tree_step.hpp).
#define NEUBOT_SOLVERS(X)                                                                           \
    X(ode, "ODE's dWorldStep, a dense exact solve (QuickStep past dense_joints or dense_contacts)") \
    X(tree, "along the joint tree in linear time, contacts in a small LCP; ODE's step where joints close a loop")

// How the PID of ch. 6.6 reads K_D and K_I (motor.hpp): the thesis's formula does not say whether its
// code differenced the angle per second or per step.
#define NEUBOT_ROTATION_DRIVES(X)                                            \
    X(speed, "the setpoint turns at `speed` and the joint's PID follows it") \
    X(torque, "Table A.4's rot_vel: a constant torque on the hinge, no PID; drag sets the speed")

// Which force breaks a joint above jointForceLimit (ch. 6.4: "in case of a too strong force which
// separate the modules, we break the joint"): the whole constraint force, or only the part that pulls
// the two modules apart along the joint's face normal.
#define NEUBOT_JOINT_BREAKS(X)                                                                 \
    X(total, "the magnitude of the whole force the joint applies (shear and compression too)") \
    X(separating, "the part of it that holds the modules together along the face normal")

#define NEUBOT_MOTOR_READINGS(X)                                                                        \
    X(literal, "as printed: K_D multiplies d(theta)/dt [rad/s], K_I the integral of the error [rad s]") \
    X(per_step, "as step-based code writes it: K_D the angle change per step, K_I the sum of errors per step")

#define NEUBOT_SENSOR_KINDS(X)                            \
    X(light, "sum over the lights of I cos(angle) / d^2") \
    X(proximity, "distance along the face normal to the nearest thing, at most range")

#define NEUBOT_HOMING_TARGETS(X)               \
    X(pose, "to position, its +x axis at yaw") \
    X(face, "dock its face 0 onto a free face of another module")
