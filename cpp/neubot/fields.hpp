// The field lists of the spec structs, one line per field (as MuJoCo's mjxmacro.h): each list is expanded
// into the struct (spec.hpp), its Python binding (bind_physics.cpp) and the name tuples Python loops over,
// so a new setting or recorded array is written here once.
#pragma once

// PhysicsSettings: X(type, name, default, doc). Thesis Table A.4 plus what the thesis leaves implicit
// (module size, seabed, guards). Python's Settings takes its defaults from here.
#define NEUBOT_PHYSICS_FIELDS(X)                                                                     \
    X(double, dt, 0.0075, "time step [s]")                                                           \
    X(double, g, 9.81, "gravitational acceleration [m/s^2]")                                         \
    X(double, rho, 1000.0, "density of water [kg/m^3]")                                              \
    X(double, c_d, 1.0, "translational drag coefficient (ch. 6.3)")                                  \
    X(double, c_t, 1.0, "rotational drag coefficient (ch. 6.3)")                                     \
    X(double, module_mu, 0.4, "contact friction coefficient")                                        \
    X(double, module_bounce, 0.0, "contact restitution")                                             \
    X(double, module_cfm, 0.15, "contact constraint force mixing")                                   \
    X(double, module_erp, 0.2, "contact error reduction")                                            \
    X(double, joint_force_limit, 11.0, "a joint whose constraint force exceeds this breaks [N]")     \
    X(double, world_cfm, 0.001, "global constraint force mixing")                                    \
    X(double, world_erp, 0.2, "global error reduction")                                              \
    X(double, kp, 0.1, "PID proportional gain (ch. 6.6)")                                            \
    X(double, ki, 0.0001, "PID integral gain")                                                       \
    X(double, kd, 0.07, "PID derivative gain")                                                       \
    X(double, force, 5.0, "C, the PID output multiplier")                                            \
    X(bool, seabed, true, "a horizontal plane at z = seabed_z")                                      \
    X(double, seabed_z, -1.0, "height of the seabed [m]")                                            \
    X(double, surface_z, 10.0, "water surface, for the depth sensor only [m]")                       \
    X(double, max_angular_speed, 30.0, "thesis 11.3 guard [rad/s], checked every guard_interval")    \
    X(double, guard_interval, 1.0, "[s]")                                                            \
    X(double, box_ratio, 0.7, "cross-section of each of the three collision boxes / side (ch. 6.2)") \
    X(bool, magnets, false, "magnetic faces and docking (ch. 6.4); off in Part II")                  \
    X(double, p_magnet, 9.0, "force of one magnet ring pair at touching distance [N] (Table A.4)")   \
    X(double, magnet_depth, 0.005, "depth of the ring centres behind their face [m]")                \
    X(double, magnet_range, 0.05, "radius of a ring's sphere of action (ch. 6.4) [m]")               \
    X(double, dock_distance, 0.005, "face centres closer than this dock [m]")                        \
    X(double, dock_angle, 0.1, "face normals opposite within this angle dock [rad]")                 \
    X(double, jet_max_thrust, 0.05, "maximum thrust of one of the eight water jets [N] (ch. 3.1)")   \
    X(double, ballast, 0.0, "centre of mass below the centre [m]: a righting couple (ch. 3.1)")      \
    X(bool, merge_rigid, true, "modules joined by rigid joints are one body (unbreakable; rigid_group.hpp)")

// EpisodeResult's recorded arrays, row-major, one row per sample: X(name, (shape of one sample), doc).
// The shape is written in terms of `r`, the EpisodeResult; () is a scalar per sample.
#define NEUBOT_RECORDED_ARRAYS(X)                                                                        \
    X(t, (), "[S] time of each sample [s]")                                                              \
    X(com, (3), "[S x 3] mass-weighted centre")                                                          \
    X(positions, (r.n_modules, 3), "[S x M x 3]")                                                        \
    X(quaternions, (r.n_modules, 4), "[S x M x 4] (w, x, y, z)")                                         \
    X(joint_angles, (r.n_joints),                                                                        \
      "[S x J] the spec's joints: hinge angle since placement; NaN once broken or undocked")             \
    X(setpoints, (r.n_joints), "[S x J] controller setpoint per joint (0 for rigid ones)")               \
    X(depth, (r.n_modules), "[S x M] pressure sensor: depth below the surface [m]")                      \
    X(neural, (r.n_signals), "[S x n_signals] the controller's signals (CPG: each oscillator's output)") \
    X(thrust, (r.n_modules, kJets), "[S x M x 8] thrust of each jet [N] (propulsion.hpp)")               \
    X(polarity, (r.n_modules, 6 * kRings), "[S x M x 12] ring polarities, [face * 2 + ring]: 1, 0, -1")  \
    X(sensor_values, (r.n_sensors), "[S x n_sensors] the robot's face sensors, in RobotSpec::sensors order")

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

// How an episode ends, EpisodeResult::status: X(name, doc). Python reads them as neubot._core.STATUSES.
#define NEUBOT_STATUSES(X)                                                                                \
    X(ok, "the episode ran to its end")                                                                   \
    X(nan, "a non-finite value appeared: a setpoint, a water force or a module's state")                  \
    X(unstable, "a module spun past max_angular_speed (thesis 11.3) or ran away, or a setpoint ran away") \
    X(stacked, "modules interpenetrate at placement (thesis 11.3): nothing was simulated")                \
    X(ode_error, "ODE itself reported an error (a last resort: the bounds keep it out of reach)")
