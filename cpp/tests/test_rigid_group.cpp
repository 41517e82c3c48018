// Rigid groups as one body (rigid_group.hpp): the merged body's mass, the modules' poses read through it,
// water on its faces, and that its joints neither break nor allow a hinge inside the group.
#include "neubot/episode.hpp"
#include "neubot/ode_runtime.hpp"
#include "neubot/rigid_group.hpp"
#include "neubot/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace neubot;

namespace {

// An L of three modules: 1 on face 0 (+x) of 0 (turned about z, as in test_world.cpp), 2 on face 2 (+y) of 1.
EpisodeSpec ell(bool actuated_second) {
    EpisodeSpec spec;
    spec.settings.seabed = false;
    ModuleSpec a, b, c;
    b.position = {0.1, 0, 0};
    b.orientation = {0, 0, 0, 1};
    c.position = {0.1, -0.1, 0};
    c.orientation = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};  // face 0 looks back along +y
    c.mass = 2.0;
    spec.robot.modules = {a, b, c};
    spec.robot.joints = {JointSpec{0, 0, 1, 0, false}, JointSpec{1, 2, 2, 0, actuated_second}};
    spec.duration = 1.0;
    return spec;
}

}  // namespace

TEST(RigidGroup, GroupsFollowRigidJointsOnly) {
    const std::vector<JointSpec> joints = {{0, 0, 1, 0, true}, {1, 1, 2, 0, false}, {3, 0, 2, 1, false}};
    EXPECT_EQ(rigid_groups(5, joints), (std::vector<int>{0, 1, 1, 1, 4}));
}

TEST(RigidGroup, OneBodyWithTheModulesMassAndPoses) {
    OdeThreadScope ode;
    const EpisodeSpec spec = ell(false);
    World world(spec);
    ASSERT_EQ(world.module(0).body(), world.module(2).body());
    dMass m;
    dBodyGetMass(world.module(0).body(), &m);
    EXPECT_DOUBLE_EQ(m.mass, 4.0);
    const dReal* com = dBodyGetPosition(world.module(0).body());
    EXPECT_NEAR(com[0], (0.1 + 2 * 0.1) / 4, 1e-15);
    EXPECT_NEAR(com[1], -0.2 / 4, 1e-15);
    for (int i = 0; i < 3; ++i) {
        double p[3], q[4];
        world.module(i).pose(p, q);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], spec.robot.modules[i].position[k], 1e-15);
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(q[k], spec.robot.modules[i].orientation[k], 1e-15);
    }
    const Eigen::Vector3d n = world.module(1).face_normal_world(2);
    EXPECT_NEAR(n.y(), -1.0, 1e-15);  // module 1 is turned half a circle: its +y face looks along -y
    const Eigen::Vector3d c = world.module(1).face_centre_world(2);
    EXPECT_NEAR(c.y(), -0.05, 1e-15);
}

TEST(RigidGroup, SpinningGroupKeepsItsModulesApart) {
    EpisodeSpec spec = ell(false);
    for (auto& m : spec.robot.modules) m.external_torque = {0, 0, 0.01};
    const EpisodeResult r = run_episode(spec);
    ASSERT_EQ(r.status, "ok");
    const std::size_t last = (r.samples() - 1) * 9;
    auto distance = [&](int i, int j) {
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += std::pow(r.positions[last + 3 * i + k] - r.positions[last + 3 * j + k], 2);
        return std::sqrt(d2);
    };
    EXPECT_NEAR(distance(0, 1), 0.1, 1e-12);
    EXPECT_NEAR(distance(1, 2), 0.1, 1e-12);
    EXPECT_NEAR(distance(0, 2), std::sqrt(0.02), 1e-12);
    EXPECT_GT(std::abs(r.quaternions[(r.samples() - 1) * 12 + 3]), 1e-3);  // it did turn
}

TEST(RigidGroup, MergedJointsDoNotBreakFixedOnesDo) {
    EpisodeSpec spec = ell(false);
    spec.robot.modules[0].external_force = {-30, 0, 0};
    spec.robot.modules[1].external_force = {30, 0, 0};
    EXPECT_TRUE(run_episode(spec).events.empty());
    spec.settings.merge_rigid = false;
    const EpisodeResult fixed = run_episode(spec);
    ASSERT_FALSE(fixed.events.empty());
    EXPECT_EQ(fixed.events[0].kind, "joint_broken");
}

TEST(RigidGroup, ModulesStackedInsideAGroupAreStillFound) {
    EpisodeSpec spec = ell(false);
    spec.robot.modules[2].position = {0.02, 0, 0};  // inside module 0, to which it is not docked
    using Pairs = std::vector<std::pair<int, int>>;
    EXPECT_EQ(find_overlaps(spec), (Pairs{{0, 2}}));  // 1 and 2 are docked
}

TEST(RigidGroup, HingeInsideAGroupIsRefused) {
    EpisodeSpec spec = ell(false);
    spec.robot.joints.push_back(JointSpec{0, 2, 2, 1, true});  // closes a loop through the rigid joints
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
}

namespace {

// A hook: rigid 0-1-2 along x; on 2's top face a hinge about z to 3; rigid 3-4 along x and 4-5 down, so
// that 5 starts beside 2 and swings through where 1 is when the hinge turns half a circle.
EpisodeSpec hook() {
    EpisodeSpec spec;
    spec.settings.seabed = false;
    const std::vector<Vec3> at = {{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}, {0.2, 0, 0.1}, {0.3, 0, 0.1}, {0.3, 0, 0}};
    for (const Vec3& p : at) {
        ModuleSpec m;
        m.position = p;
        spec.robot.modules.push_back(m);
    }
    spec.robot.joints = {
        {0, 0, 1, 1, false}, {1, 0, 2, 1, false}, {2, 4, 3, 5, true}, {3, 0, 4, 1, false}, {4, 5, 5, 4, false}};
    return spec;
}

}  // namespace

TEST(CollisionPairs, OneHingeKeepsSomePairsApartOthersAreTested) {
    OdeThreadScope ode;
    World world(hook());
    EXPECT_FALSE(world.may_touch(0, 2));  // one body
    EXPECT_FALSE(world.may_touch(2, 3));  // docked
    EXPECT_FALSE(world.may_touch(0, 3));  // 3 turns in place above 2, far from 0
    EXPECT_FALSE(world.may_touch(1, 3));
    EXPECT_FALSE(world.may_touch(2, 4));  // 4 circles above the line, level with 3
    EXPECT_TRUE(world.may_touch(1, 5));   // 5 swings through 1's place
    EXPECT_TRUE(world.may_touch(0, 5));
    EXPECT_TRUE(world.may_touch(2, 5));
    EXPECT_TRUE(world.may_touch(1, 4));
}
