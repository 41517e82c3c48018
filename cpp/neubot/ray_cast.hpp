// One ray test against everything in a collision space (modules, seabed, obstacles): what the light
// sensors' occlusion and the proximity sensors need.
#pragma once

#include <ode/ode.h>
#include <Eigen/Core>

namespace neubot {

// Distance from `from` along the unit vector `dir` to the first geom hit within `length`, or `length` if
// none is; the geoms of module `skip` (the sensor's own module) are not seen. `ray` is a ray geom in no
// space, reused from call to call. Meshes: the caller holds the trimesh lock (ode_runtime.hpp).
double ray_cast(dSpaceID space, dGeomID ray, const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double length,
                int skip);

}  // namespace neubot
