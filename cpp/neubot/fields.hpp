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
    X(bool, merge_rigid, true, "modules joined by rigid joints are one body (unbreakable; rigid_group.hpp)")

// EpisodeResult's recorded arrays, row-major, one row per sample: X(name, (shape of one sample), doc).
// The shape is written in terms of `r`, the EpisodeResult; () is a scalar per sample.
#define NEUBOT_RECORDED_ARRAYS(X)                                                               \
    X(t, (), "[S] time of each sample [s]")                                                     \
    X(com, (3), "[S x 3] mass-weighted centre")                                                 \
    X(positions, (r.n_modules, 3), "[S x M x 3]")                                               \
    X(quaternions, (r.n_modules, 4), "[S x M x 4] (w, x, y, z)")                                \
    X(joint_angles, (r.n_joints), "[S x J] hinge angle since placement; NaN for broken joints") \
    X(setpoints, (r.n_joints), "[S x J] controller setpoint per joint (0 for rigid ones)")      \
    X(depth, (r.n_modules), "[S x M] pressure sensor: depth below the surface [m]")             \
    X(neural, (r.n_signals), "[S x n_signals] the controller's signals (CPG: each oscillator's output)")
