#include "neubot/cube_module.hpp"

#include "neubot/faces.hpp"
#include "neubot/ode_eigen.hpp"

#include <algorithm>
#include <cmath>

namespace neubot {

Module::Module(dWorldID world, const ModuleSpec& spec)
    : side_(spec.side),
      mass_(spec.mass),
      external_force_(spec.external_force[0], spec.external_force[1], spec.external_force[2]),
      external_torque_(spec.external_torque[0], spec.external_torque[1], spec.external_torque[2]) {
    body_ = dBodyCreate(world);
    dMass m;
    dMassSetBoxTotal(&m, spec.mass, spec.side, spec.side, spec.side);
    dBodySetMass(body_, &m);
    dBodySetPosition(body_, spec.position[0], spec.position[1], spec.position[2]);
    const dQuaternion q{spec.orientation[0], spec.orientation[1], spec.orientation[2], spec.orientation[3]};
    dBodySetQuaternion(body_, q);
    dBodySetLinearVel(body_, spec.velocity[0], spec.velocity[1], spec.velocity[2]);
    dBodySetAngularVel(body_, spec.angular_velocity[0], spec.angular_velocity[1], spec.angular_velocity[2]);
}

Module::~Module() {
    for (dGeomID g : geoms_) dGeomDestroy(g);
    if (space_) dSpaceDestroy(space_);
    if (body_ && !shares_body_) dBodyDestroy(body_);  // a shared body goes with the world
}

void Module::join(dBodyID group) {
    const BodyState s = state();
    const Eigen::Matrix3d Rg = matrix3(dBodyGetRotation(group));
    offset_x_ = Rg.transpose() * (s.x - vec(dBodyGetPosition(group)));
    offset_R_ = Rg.transpose() * s.R;
    dQMultiply1(offset_q_, dBodyGetQuaternion(group), dBodyGetQuaternion(body_));
    for (dGeomID g : geoms_) {
        const Eigen::Vector3d at = vec(dGeomGetPosition(g));
        dMatrix3 R;
        dGeomCopyRotation(g, R);
        dGeomSetBody(g, group);
        dGeomSetOffsetWorldPosition(g, at.x(), at.y(), at.z());
        dGeomSetOffsetWorldRotation(g, R);
    }
    dBodyDestroy(body_);
    body_ = group;
    shares_body_ = true;
}

BodyState Module::state() const {
    BodyState s;
    s.x = vec(dBodyGetPosition(body_));
    s.R = matrix3(dBodyGetRotation(body_));
    s.v = vec(dBodyGetLinearVel(body_));
    s.w = vec(dBodyGetAngularVel(body_));
    if (shares_body_) {  // the body's state moved to the module's centre and frame
        const Eigen::Vector3d arm = s.R * offset_x_;
        s.x += arm;
        s.v += s.w.cross(arm);
        s.R = s.R * offset_R_;
    }
    return s;
}

Eigen::Vector3d Module::centre() const {
    const Eigen::Vector3d x = vec(dBodyGetPosition(body_));
    return shares_body_ ? Eigen::Vector3d(x + matrix3(dBodyGetRotation(body_)) * offset_x_) : x;
}

void Module::pose(double position[3], double quaternion[4]) const {
    const Eigen::Vector3d x = centre();
    for (int k = 0; k < 3; ++k) position[k] = x[k];
    const dReal* q = dBodyGetQuaternion(body_);
    if (shares_body_)
        dQMultiply0(quaternion, q, offset_q_);
    else
        for (int k = 0; k < 4; ++k) quaternion[k] = q[k];
}

void Module::add_wrench(const Wrench& w) const {
    if (shares_body_) {  // at the module's centre, off the body's
        const Eigen::Vector3d x = centre();
        dBodyAddForceAtPos(body_, w.force.x(), w.force.y(), w.force.z(), x.x(), x.y(), x.z());
    } else {
        dBodyAddForce(body_, w.force.x(), w.force.y(), w.force.z());
    }
    dBodyAddTorque(body_, w.torque.x(), w.torque.y(), w.torque.z());
}

Eigen::Vector3d Module::face_normal_world(int face) const {
    const Eigen::Vector3d n = shares_body_ ? Eigen::Vector3d(offset_R_ * face_normal(face)) : face_normal(face);
    dVector3 out;
    dBodyVectorToWorld(body_, n.x(), n.y(), n.z(), out);
    return {out[0], out[1], out[2]};
}

Eigen::Vector3d Module::face_centre_world(int face) const {
    const Eigen::Vector3d local = 0.5 * side_ * face_normal(face);
    const Eigen::Vector3d c = shares_body_ ? Eigen::Vector3d(offset_x_ + offset_R_ * local) : local;
    dVector3 out;
    dBodyGetRelPointPos(body_, c.x(), c.y(), c.z(), out);
    return {out[0], out[1], out[2]};
}

double Module::depth(double surface_z) const { return surface_z - centre().z(); }

CubeModule::CubeModule(dWorldID world, dSpaceID space, const ModuleSpec& spec, double box_ratio, dTriMeshDataID mesh)
    : Module(world, spec) {
    space_ = dSimpleSpaceCreate(space);
    dSpaceSetCleanup(space_, 0);  // the geoms are destroyed by ~Module
    if (mesh) {
        geoms_.push_back(dCreateTriMesh(space_, mesh, nullptr, nullptr, nullptr));
        dReal aabb[6];
        dGeomGetAABB(geoms_.back(), aabb);  // not yet moved: in the module frame, about the centre
        for (int k = 0; k < 3; ++k)
            bounding_radius_ += std::max(aabb[2 * k] * aabb[2 * k], aabb[2 * k + 1] * aabb[2 * k + 1]);
        bounding_radius_ = std::sqrt(bounding_radius_);
    } else {
        const double s = spec.side, a = box_ratio * spec.side;
        geoms_.push_back(dCreateBox(space_, s, a, a));
        geoms_.push_back(dCreateBox(space_, a, s, a));
        geoms_.push_back(dCreateBox(space_, a, a, s));
        bounding_radius_ = 0.5 * std::sqrt(s * s + 2 * a * a);  // corner of one box
    }
    for (dGeomID g : geoms_) dGeomSetBody(g, body_);
}

Wrench CubeModule::environment_wrench(const WaterParams& water) const {
    Wrench w = water_wrench(state(), side_, covered_, water);
    w.force += external_force_;
    w.torque += external_torque_;
    return w;
}

}  // namespace neubot
