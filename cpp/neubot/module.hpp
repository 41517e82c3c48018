// The abstract module of thesis ch. 5: one rigid body with docking faces, collision geometry and sensors.
// A new module type subclasses Module, builds its body and geometry in its constructor and says how the
// environment pushes on it; the World treats every module alike.
//
// Modules joined by rigid joints share one ODE body (rigid_group.hpp): body() is then the group's body,
// and everything else here (state, faces, pose, wrench) is still the module's own, read from the group's
// pose through the module's fixed offset in it. Forces at world points (dBodyAddForceAtPos on body())
// stay correct either way.
#pragma once

#include "neubot/spec.hpp"
#include "neubot/water.hpp"

#include <ode/ode.h>

#include <array>
#include <vector>

namespace neubot {

class Module {
public:
    virtual ~Module();
    Module(const Module&) = delete;
    Module& operator=(const Module&) = delete;

    dBodyID body() const { return body_; }
    double side() const { return side_; }
    double mass() const { return mass_; }
    const std::vector<dGeomID>& geoms() const { return geoms_; }
    // The module's own collision space, holding its geoms (the World collides module spaces first, so
    // docked pairs are skipped before any of their geoms is looked at).
    dSpaceID space() const { return space_; }
    // Radius of a sphere about the centre that holds the collision shape (a cheap first test).
    double bounding_radius() const { return bounding_radius_; }

    // A face with a docked neighbour is out of the flow (ch. 6.3).
    void set_covered(int face, bool covered) { covered_[face] = covered; }
    const std::array<bool, 6>& covered() const { return covered_; }

    // Puts this module into the rigid body `group` (already placed and given its mass): the geoms move
    // onto it at their present world pose and the module's own body is destroyed (the group's body
    // belongs to the World). Done once, at build time.
    void join(dBodyID group);

    BodyState state() const;
    Eigen::Vector3d centre() const;
    // Centre and orientation (w, x, y, z) of the module, as recorded.
    void pose(double position[3], double quaternion[4]) const;
    // Adds w (force at the module's centre, torque) to the body for the coming step.
    void add_wrench(const Wrench& w) const;
    Eigen::Vector3d face_centre_world(int face) const;
    Eigen::Vector3d face_normal_world(int face) const;

    // Forces of the environment on this module for the coming step (water and any constant external load).
    virtual Wrench environment_wrench(const WaterParams& water) const = 0;
    // Pressure sensor (ch. 3.1.2): depth of the centre below the surface [m].
    virtual double depth(double surface_z) const;

protected:
    Module(dWorldID world, const ModuleSpec& spec);

    dBodyID body_ = nullptr;
    dSpaceID space_ = nullptr;
    std::vector<dGeomID> geoms_;
    double side_;
    double mass_;
    double bounding_radius_ = 0.0;
    Eigen::Vector3d external_force_;
    Eigen::Vector3d external_torque_;
    std::array<bool, 6> covered_{};
    // Where the module sits in a shared body (join): centre and rotation in the body's frame.
    bool shares_body_ = false;
    Eigen::Vector3d offset_x_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3d offset_R_ = Eigen::Matrix3d::Identity();
    dQuaternion offset_q_{1, 0, 0, 0};
};

}  // namespace neubot
