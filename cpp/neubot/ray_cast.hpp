// Ray tests against what a face sensor can see (modules, obstacles, the seabed): the light sensors'
// occlusion and the proximity sensors (sensors.hpp).
#pragma once

#include <ode/ode.h>
#include <Eigen/Core>

#include <vector>

namespace neubot {

// What a ray can hit, each thing with a bounding sphere (the seabed: its half-space). A ray meets ODE's
// exact test (dCollide) only for the things whose sphere it passes through: most sensor rays pass by
// everything, and ODE's dSpaceCollide2 would pair a long ray with whatever lies in its bounding box
// (bench_sensors.py measures the cost). Modules move: move_module() gives their centres each step.
class RayScene {
public:
    RayScene() = default;
    // meshes: the modules' shapes are trimeshes, whose collider each cast holds the process lock for
    // (ode_runtime.hpp).
    explicit RayScene(dGeomID ray, bool meshes = false) : ray_(ray), meshes_(meshes) {}
    void add_plane(dGeomID plane);
    void add_obstacle(dGeomID box, const Eigen::Vector3d& centre, double radius);
    // Module k's space of geoms (k = the number added before); its centre is set by move_module.
    void add_module(dGeomID space, double radius);
    void move_module(int k, const Eigen::Vector3d& centre) { modules_[k].centre = centre; }
    // Distance from `from` along the unit vector `dir` to the first geom hit within `length`, or `length` if
    // none is; module `skip` (the sensor's own) is not seen.
    double cast(const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double length, int skip);

private:
    struct Target {
        dGeomID geom;
        Eigen::Vector3d centre;
        double radius;
    };
    struct Plane {
        dGeomID geom;
        Eigen::Vector3d normal;  // points into the water: n . p < offset is below the seabed
        double offset;
    };
    dGeomID ray_ = nullptr;  // in no space; owned by the World
    bool meshes_ = false;
    std::vector<Target> modules_, obstacles_;
    std::vector<Plane> planes_;
};

}  // namespace neubot
