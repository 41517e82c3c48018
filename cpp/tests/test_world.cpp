// Whole episodes: terminal velocity, the implicit PID, guards, joint breaking and determinism; the sine's ramp.
#include "neubot/controllers/sine_controller.hpp"
#include "neubot/episode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

using namespace neubot;

namespace {

// Module 1 sits on face 0 (+x) of module 0, turned half a circle about z so that its own face 0 looks back.
EpisodeSpec bar(bool actuated) {
    EpisodeSpec spec;
    spec.settings.seabed = false;
    ModuleSpec a, b;
    b.position = {0.1, 0, 0};
    b.orientation = {0, 0, 0, 1};
    spec.robot.modules = {a, b};
    spec.robot.joints = {JointSpec{0, 0, 1, 0, actuated}};
    return spec;
}

double last_speed_x(const EpisodeResult& r) {
    const std::size_t s = r.samples();
    return (r.com[3 * (s - 1)] - r.com[3 * (s - 2)]) / (r.t[s - 1] - r.t[s - 2]);
}

}  // namespace

TEST(Episode, LoneModuleReachesTerminalVelocity) {
    EpisodeSpec spec;
    spec.settings.seabed = false;
    ModuleSpec m;
    m.external_force = {1.0, 0, 0};
    spec.robot.modules = {m};
    spec.duration = 20.0;
    spec.sample_every = 0.5;
    const EpisodeResult r = run_episode(spec);
    ASSERT_EQ(r.status, "ok");
    const double expected = std::sqrt(2 * 1.0 / (1000 * 0.01 * 1.0));
    EXPECT_NEAR(last_speed_x(r), expected, 1e-3 * expected);
}

TEST(Sine, RampGrowsTheAmplitudeFromZero) {
    SineSpec spec;
    spec.amplitude = 2.0;
    spec.frequency = 0.25;  // sin(2 pi f t) = 1 at t = 1
    spec.ramp = 4.0;
    SineController sine(spec);
    ControllerInput in;
    std::vector<double> out(1);
    for (double t : {0.0, 1.0, 4.0, 5.0}) {
        in.t = t;
        sine.setpoints(in, out);
        EXPECT_NEAR(out[0], 2.0 * std::min(1.0, t / 4.0) * std::sin(M_PI * t / 2), 1e-12) << t;
    }
}

TEST(Episode, ImplicitPidFollowsBackwardEulerLaw) {
    // Both readings of the gains (motor.hpp): the same law, with kd = C K_D (literal) or C K_D dt (per step).
    for (MotorReading reading : {MotorReading::literal, MotorReading::per_step}) {
        EpisodeSpec spec = bar(true);
        spec.settings.rho = 0;  // no water: the joint alone
        spec.settings.g = 0;
        spec.settings.ki = 0;
        spec.settings.world_cfm = 1e-10;
        spec.settings.motor = reading;
        spec.robot.controller.kind = "sine";
        spec.robot.controller.sine.amplitude = 0;
        spec.robot.controller.sine.offset = 0.5;  // a constant setpoint of 0.5 rad
        spec.duration = 3.0;
        spec.sample_every = spec.settings.dt;
        const EpisodeResult r = run_episode(spec);
        ASSERT_EQ(r.status, "ok");

        const PhysicsSettings& s = spec.settings;
        const bool literal = reading == MotorReading::literal;
        const double inertia = 0.5 * (1.0 * 0.01 / 6.0);  // reduced inertia of two cubes about the joint axis
        const double h = s.dt, kp = s.force * s.kp, kd = s.force * s.kd * (literal ? 1.0 : h);
        double theta = 0, rate = 0, worst = 0;
        for (std::size_t k = 1; k < r.samples(); ++k) {
            rate = (inertia * rate / h - kp * (theta - 0.5)) / (inertia / h + kp * h + kd);
            theta += h * rate;
            worst = std::max(worst, std::abs(r.joint_angles[k] - theta));
        }
        EXPECT_LT(worst, 1e-4) << "largest gap to the backward-Euler PD law (rad), literal " << literal;
        if (literal) {  // over-damped: it gets there without overshooting
            EXPECT_GT(r.joint_angles.back(), 0.45);
            EXPECT_LT(r.joint_angles.back(), 0.5 + 1e-6);
        }
    }
}

TEST(Episode, ThesisGainsStayStableOnAChain) {
    // The explicit PD at Table A.4 gains blows up on such chains (dt kd / I ~ 3); the implicit one must not.
    EpisodeSpec spec = bar(true);
    spec.robot.controller.kind = "sine";
    spec.robot.controller.sine.amplitude = 1.0;
    spec.robot.controller.sine.frequency = 2.0;
    spec.duration = 30.0;
    const EpisodeResult r = run_episode(spec);
    EXPECT_EQ(r.status, "ok");
    for (double a : r.joint_angles) EXPECT_LT(std::abs(a), 1.2);
}

TEST(Episode, StackedModulesAreReportedNotSimulated) {
    EpisodeSpec spec;
    ModuleSpec a, b;
    b.position = {0.05, 0, 0};
    spec.robot.modules = {a, b};
    const EpisodeResult r = run_episode(spec);
    EXPECT_EQ(r.status, "stacked");
    EXPECT_EQ(r.steps, 0);
    EXPECT_EQ(find_overlaps(spec).size(), 1u);
}

TEST(Episode, NonFiniteSetpointEndsWithNan) {
    EpisodeSpec spec = bar(true);
    spec.robot.controller.kind = "sine";
    spec.robot.controller.sine.amplitude = std::nan("");
    const EpisodeResult r = run_episode(spec);
    EXPECT_EQ(r.status, "nan");
}

TEST(Episode, HugeForceEndsAsUnstableWithoutCrashing) {
    EpisodeSpec spec;
    ModuleSpec m;
    m.external_force = {1e9, 0, 0};
    spec.robot.modules = {m};
    spec.settings.seabed = false;
    const EpisodeResult r = run_episode(spec);
    EXPECT_TRUE(r.status == "unstable" || r.status == "nan") << r.status;
    EXPECT_LT(r.steps, 100);
}

TEST(Episode, OverloadedJointBreaks) {
    EpisodeSpec spec = bar(false);
    spec.settings.merge_rigid = false;  // a fixed joint; a merged rigid group has no joint to break
    spec.robot.modules[0].external_force = {-30, 0, 0};
    spec.robot.modules[1].external_force = {30, 0, 0};
    spec.duration = 1.0;
    const EpisodeResult r = run_episode(spec);
    ASSERT_EQ(r.status, "ok");
    ASSERT_FALSE(r.events.empty());
    EXPECT_EQ(r.events[0].kind, "joint_broken");
    EXPECT_EQ(r.events[0].joint, 0);
    EXPECT_TRUE(std::isnan(r.joint_angles.back()));
}

// Issue 21, item 4: an episode whose outcome a break fixes ends there, with what it recorded until then.
TEST(Episode, EndWhenBrokenStopsAtTheBreakWithTheSamplesSoFar) {
    EpisodeSpec spec = bar(true);
    spec.robot.modules[0].external_force = {-30, 0, 0};
    spec.robot.modules[1].external_force = {30, 0, 0};
    spec.duration = 5.0;
    spec.sample_every = 0.0075;  // every step: the arrays end at the step of the break
    const EpisodeResult whole = run_episode(spec);
    spec.end_when_broken = true;
    const EpisodeResult ended = run_episode(spec);
    ASSERT_EQ(whole.status, "ok");
    ASSERT_EQ(ended.status, "broken");
    ASSERT_EQ(ended.events.size(), 2u);
    EXPECT_EQ(ended.events[0].kind, "joint_broken");
    EXPECT_EQ(ended.events[1].kind, "broken");
    EXPECT_EQ(ended.events[1].t, ended.events[0].t);
    EXPECT_LT(ended.steps, whole.steps / 10);
    const std::size_t s = ended.samples();
    EXPECT_EQ(ended.t.back(), ended.events[0].t);  // the last sample is the state the break left
    EXPECT_EQ(std::vector<double>(whole.com.begin(), whole.com.begin() + 3 * s), ended.com);  // bit for bit
}

// Issue 21, item 2: a wall-clock budget ends an episode that would run too long, with its own status.
TEST(Episode, AWallClockBudgetEndsTheEpisode) {
    EpisodeSpec spec = bar(true);
    spec.robot.controller.kind = "sine";
    spec.robot.controller.sine.amplitude = 1.0;
    spec.duration = 5e5;  // 67 million steps: minutes of work
    spec.max_seconds = 0.2;
    const auto t0 = std::chrono::steady_clock::now();
    const EpisodeResult r = run_episode(spec);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, "over_budget");
    EXPECT_EQ(r.events.back().kind, "over_budget");
    EXPECT_LT(wall, 2.0);  // far below the episode's length; the budget is checked every 32 steps
    EXPECT_GT(r.steps, 100);
    spec.duration = 1.0;  // an episode within its budget is the episode without one
    const EpisodeResult within = run_episode(spec);
    spec.max_seconds = 0.0;
    EXPECT_EQ(within.status, "ok");
    EXPECT_EQ(within.positions, run_episode(spec).positions);
}

TEST(Episode, DeterministicAlsoOnThreads) {
    EpisodeSpec spec = bar(true);
    spec.robot.controller.kind = "sine";
    spec.robot.controller.sine.amplitude = 0.8;
    spec.robot.modules[0].external_force = {0, 0.3, 0.1};
    spec.duration = 5.0;
    const EpisodeResult one = run_episode(spec);
    const std::vector<EpisodeResult> many = run_episodes({spec, spec, spec, spec}, 2);
    for (const EpisodeResult& r : many) {
        EXPECT_EQ(r.positions, one.positions);
        EXPECT_EQ(r.joint_angles, one.joint_angles);
    }
}

TEST(Episode, BadSpecsThrowCleanly) {
    EpisodeSpec spec = bar(true);
    spec.robot.controller.kind = "cpg";  // no network, no offsets: the controller cannot be built
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
    spec = bar(true);
    spec.robot.joints.push_back(JointSpec{0, 0, 1, 1, true});  // face 0 of module 0 holds two modules
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
    spec = bar(true);
    spec.robot.joints[0].child_face = 7;
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
}

TEST(Episode, RotatingJointTurnsPastPiAtConstantSpeed) {
    EpisodeSpec spec = bar(true);
    spec.robot.controller.kind = "rotation";
    spec.robot.controller.rotation.speed = 1.0;
    spec.robot.controller.rotation.directions = {-1};
    spec.duration = 12.0;
    spec.sample_every = 1.0;
    const EpisodeResult r = run_episode(spec);
    ASSERT_EQ(r.status, "ok");
    // The angle is counted across turns (ODE's wraps at pi) and follows the ramp -t with a steady lag.
    const std::size_t s = r.samples();
    const double last = r.joint_angles[s - 1], before = r.joint_angles[s - 2];
    EXPECT_LT(last, -2.0 * M_PI);
    EXPECT_NEAR(last - before, -1.0, 1e-2);
    for (std::size_t k = 1; k < s; ++k) EXPECT_LT(r.joint_angles[k], r.joint_angles[k - 1]);
}

// The torque reading of Table A.4's rot_vel: no PID, a constant torque on the hinge; the pair spins up
// until the water's rotational drag balances it, faster under a larger torque, and the other way round
// for direction -1.
TEST(Episode, RotationByTorqueSpinsUpToWhereDragBalancesIt) {
    auto spin = [](double torque, int direction) {
        EpisodeSpec spec = bar(true);
        spec.robot.controller.kind = "rotation";
        spec.robot.controller.rotation.drive = RotationDrive::torque;
        spec.robot.controller.rotation.torque = torque;
        spec.robot.controller.rotation.directions = {direction};
        spec.duration = 12.0;
        spec.sample_every = 1.0;
        const EpisodeResult r = run_episode(spec);
        EXPECT_EQ(r.status, "ok");
        return r.joint_angles;
    };
    const std::vector<double> a = spin(0.4, 1), b = spin(0.8, 1), back = spin(0.4, -1);
    const std::size_t s = a.size();
    const double settled = a[s - 1] - a[s - 2];  // rad per second over the last second
    EXPECT_GT(settled, 1.0);
    EXPECT_NEAR(a[s - 2] - a[s - 3], settled, 0.01 * settled);  // steady: drag balances the torque
    EXPECT_GT(b[s - 1] - b[s - 2], 1.3 * settled);
    for (std::size_t k = 0; k < s; ++k) EXPECT_NEAR(back[k], -a[k], 1e-6 * (1.0 + std::abs(a[k])));
    EXPECT_EQ(spin(0.0, 1), std::vector<double>(s, 0.0));  // no torque, no PID: the free pair stays put
}

TEST(Episode, RotationRefusesDirectionsThatDoNotFitTheJoints) {
    EpisodeSpec spec = bar(true);
    spec.robot.controller.kind = "rotation";
    spec.robot.controller.rotation.directions = {1, 1};
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
    spec.robot.controller.rotation.directions = {2};
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
}
