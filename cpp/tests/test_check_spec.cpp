// The bounds of check_spec.hpp, the mesh checks and overlap, and the last resort when ODE errs anyway.
#include "neubot/check_spec.hpp"
#include "neubot/episode.hpp"
#include "neubot/mesh_overlap.hpp"
#include "neubot/ode_runtime.hpp"
#include "neubot/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace neubot;

namespace {

MeshSpec unit_cube() {  // outward-wound, 12 triangles
    MeshSpec m;
    for (double x : {-.5, .5})
        for (double y : {-.5, .5})
            for (double z : {-.5, .5}) m.vertices.insert(m.vertices.end(), {x, y, z});
    const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& q : quads) m.triangles.insert(m.triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    return m;
}

std::string problem(const MeshSpec& m) {
    int t;
    return mesh_problem(m, &t);
}

void expect_invalid(const EpisodeSpec& spec, const std::string& words) {
    try {
        check_spec(spec);
        FAIL() << "accepted; expected: " << words;
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}

}  // namespace

TEST(CheckSpec, BoundsNameTheField) {
    EpisodeSpec spec;
    spec.robot.modules.resize(1);
    check_spec(spec);
    EpisodeSpec s = spec;
    s.settings.kp = INFINITY;
    expect_invalid(s, "Settings.kp");
    s = spec;
    s.settings.kp = 1e6;  // within its own bound, but force * kp is not
    expect_invalid(s, "force * kp");
    s = spec;
    s.robot.modules[0].angular_velocity = {1e150, 0, 0};
    expect_invalid(s, "module 0: angular_velocity");
    s = spec;
    s.duration = 1e20;
    expect_invalid(s, "steps");
    s = spec;
    s.sample_every = 1e-3;
    expect_invalid(s, "sample_every");
    s = spec;
    s.settings.module_mu = INFINITY;  // infinite friction is ODE's "no slip": allowed
    check_spec(s);
}

TEST(CheckSpec, MeshMustBeClosedBoundedAndOutward) {
    EXPECT_EQ(problem(unit_cube()), "");
    MeshSpec m = unit_cube();
    m.triangles.resize(m.triangles.size() - 3);
    EXPECT_NE(problem(m).find("not closed"), std::string::npos);
    m = unit_cube();
    m.vertices[2] = 1e6;
    EXPECT_NE(problem(m).find("outside"), std::string::npos);
    m = unit_cube();
    for (std::size_t k = 0; k < m.triangles.size(); k += 3) std::swap(m.triangles[k + 1], m.triangles[k + 2]);
    EXPECT_NEAR(signed_volume(m), -1.0, 1e-12);
    EXPECT_NE(problem(m).find("wound inward"), std::string::npos);
    m.triangles = {0, 1, 2};
    EXPECT_NE(problem(m).find("at least 4"), std::string::npos);
}

TEST(MeshOverlap, CoincidentAndHalfOverlapButTouchingDoesNot) {
    const MeshSpec cube = unit_cube();
    const Placement a{{0, 0, 0}, Eigen::Matrix3d::Identity(), 0.1};
    auto at = [](double x, double y) { return Placement{{x, y, 0}, Eigen::Matrix3d::Identity(), 0.1}; };
    EXPECT_TRUE(meshes_overlap(cube, a, at(0, 0)));
    EXPECT_TRUE(meshes_overlap(cube, a, at(0.05, 0)));
    EXPECT_TRUE(meshes_overlap(cube, a, at(0.099, 0)));
    EXPECT_FALSE(meshes_overlap(cube, a, at(0.1, 0)));
    EXPECT_FALSE(meshes_overlap(cube, a, at(0.1, 0.1)));
    const Placement turned{{0.09, 0, 0}, Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 0.1};
    EXPECT_TRUE(meshes_overlap(cube, a, turned));  // edges cross, no vertex inside the other
}

TEST(OdeError, AnAssertionInsideOdeEndsTheStepAndTheWorldIsLeftNotDestroyed) {
    // Past check_spec and the guards nothing should make ODE assert; force it to, to test the last resort.
    OdeThreadScope ode;
    EpisodeSpec spec;
    spec.robot.modules.resize(1);
    spec.settings.seabed = false;
    spec.settings.rho = 0;  // no water, whose forces would be caught as non-finite before ODE
    {
        World world(spec);
        dBodySetAngularVel(world.module(0).body(), 1e300, 1e300, 1e300);  // the quaternion update overflows
        world.step();
        EXPECT_EQ(world.status(), "ode_error");
        ASSERT_FALSE(world.events().empty());
        EXPECT_NE(world.events().back().detail.find("ODE"), std::string::npos);
        world.step();  // a no-op once ended
    }  // ~World must not abort
    EXPECT_EQ(run_episode(spec).status, "ok");  // and ODE still works afterwards
}

TEST(Interrupt, KeepGoingFalseStopsOneEpisodeAndABatch) {
    EpisodeSpec spec;
    spec.robot.modules.resize(1);
    spec.duration = 1e5;  // hours of simulated time: only the callback can end it
    int asked = 0;
    const KeepGoing stop_on_second = [&] { return ++asked < 2; };
    EXPECT_THROW(run_episode(spec, stop_on_second), Interrupted);
    EXPECT_EQ(asked, 2);
    asked = 0;
    EXPECT_THROW(run_episodes({spec, spec, spec}, 2, stop_on_second), Interrupted);
    spec.duration = 1.0;  // a callback that says go on changes nothing
    const EpisodeResult plain = run_episode(spec);
    EXPECT_EQ(run_episode(spec, [] { return true; }).positions, plain.positions);
}

TEST(CheckSpec, StatusesAreTheListedOnes) {
    for (const char* s : {"ok", "nan", "unstable", "stacked", "ode_error", "sunk", "broken"})
        EXPECT_TRUE(neubot::is_status(s)) << s;       // broken: an episode set to end when a joint breaks
    EXPECT_FALSE(neubot::is_status("joint_broken"));  // an event, not a status
    EXPECT_FALSE(neubot::is_status(""));
}
