#include "neubot/rigid_group.hpp"

#include <algorithm>
#include <numeric>

namespace neubot {
namespace {

int find(std::vector<int>& parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

void merge(dWorldID world, const std::vector<Module*>& members) {
    double total = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    for (const Module* m : members) {
        const BodyState s = m->state();
        total += m->mass();
        com += m->mass() * s.x;
        v += m->mass() * s.v;
        w += m->mass() * s.w;
    }
    com /= total;
    const BodyState first = members.front()->state();
    const Eigen::Matrix3d R0t = first.R.transpose();

    dBodyID body = dBodyCreate(world);
    dBodySetPosition(body, com.x(), com.y(), com.z());
    dBodySetQuaternion(body, dBodyGetQuaternion(members.front()->body()));
    dMass sum;
    dMassSetZero(&sum);
    for (const Module* m : members) {
        dMass own;  // in the module's frame, about its centre
        dBodyGetMass(m->body(), &own);
        const BodyState s = m->state();
        const Eigen::Matrix3d R = R0t * s.R;
        const dMatrix3 r{R(0, 0), R(0, 1), R(0, 2), 0, R(1, 0), R(1, 1), R(1, 2), 0, R(2, 0), R(2, 1), R(2, 2), 0};
        dMassRotate(&own, r);
        const Eigen::Vector3d at = R0t * (s.x - com);
        dMassTranslate(&own, at.x(), at.y(), at.z());
        dMassAdd(&sum, &own);
    }
    // Rounding leaves the centre a hair off the origin, where ODE requires it.
    dMassTranslate(&sum, -sum.c[0], -sum.c[1], -sum.c[2]);
    dBodySetMass(body, &sum);
    v /= total;
    w /= total;
    dBodySetLinearVel(body, v.x(), v.y(), v.z());
    dBodySetAngularVel(body, w.x(), w.y(), w.z());
    for (Module* m : members) m->join(body);
}

}  // namespace

std::vector<int> rigid_groups(int n_modules, const std::vector<JointSpec>& joints) {
    std::vector<int> parent(n_modules);
    std::iota(parent.begin(), parent.end(), 0);
    for (const JointSpec& j : joints) {
        if (j.actuated) continue;
        const int a = find(parent, j.parent), b = find(parent, j.child);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the group's lowest index
    }
    for (int i = 0; i < n_modules; ++i) parent[i] = find(parent, i);
    return parent;
}

void merge_rigid_groups(dWorldID world, const std::vector<int>& group,
                        const std::vector<std::unique_ptr<Module>>& modules) {
    std::vector<std::vector<Module*>> members(modules.size());
    for (std::size_t i = 0; i < modules.size(); ++i) members[group[i]].push_back(modules[i].get());
    for (const auto& g : members)
        if (g.size() > 1) merge(world, g);
}

}  // namespace neubot
