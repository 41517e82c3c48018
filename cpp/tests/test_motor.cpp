// The two readings of the ch. 6.6 PID (PhysicsSettings::motor, motor.hpp) against their analytic response
// to a sine setpoint: amplitude ratio and phase at 0.5, 1 and 2 Hz, on two modules without water.
#include "neubot/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

using namespace neubot;

namespace {

constexpr double kInertia = 0.5 * (1.0 * 0.01 / 6.0);  // reduced inertia of two 1 kg, 0.1 m cubes [kg m^2]

struct Response {
    double ratio, phase;  // amplitude of the joint / of the setpoint; phase of the joint - of the setpoint
};

// The joint's steady response to the setpoint sin(2 pi f t), fitted over the last 8 periods of 20 s.
Response simulated(MotorReading reading, double f) {
    EpisodeSpec spec;
    spec.settings.seabed = false;
    spec.settings.rho = 0;  // no water: the joint alone
    spec.settings.g = 0;
    spec.settings.ki = 0;
    spec.settings.world_cfm = 1e-10;
    spec.settings.motor = reading;
    ModuleSpec parent, child;  // the child on face 0 (+x) of the parent, turned so that its face 0 looks back
    child.position = {0.1, 0, 0};
    child.orientation = {0, 0, 0, 1};
    spec.robot.modules = {parent, child};
    spec.robot.joints = {JointSpec{0, 0, 1, 0, true}};
    spec.robot.controller.kind = "sine";
    spec.robot.controller.sine.amplitude = 1.0;
    spec.robot.controller.sine.frequency = f;
    spec.duration = 20.0;
    spec.sample_every = spec.settings.dt;
    const EpisodeResult r = run_episode(spec);
    EXPECT_EQ(r.status, "ok");
    const double w = 2 * M_PI * f, from = spec.duration - 8.0 / f;
    double s = 0, c = 0, n = 0;
    for (std::size_t k = 0; k < r.samples(); ++k) {
        if (r.t[k] < from) continue;
        s += r.joint_angles[k] * std::sin(w * r.t[k]);
        c += r.joint_angles[k] * std::cos(w * r.t[k]);
        n += 1;
    }
    // a sin(wt) + b cos(wt) = R sin(wt + phase): a = 2 <x sin>, b = 2 <x cos> over whole periods
    const double in_phase = 2 * s / n, quadrature = 2 * c / n;
    return {std::hypot(in_phase, quadrature), std::atan2(quadrature, in_phase)};
}

// The exact response of the law the motor applies (backward Euler, motor.hpp): with D = I/h + kp h + kd,
// rate[n+1] = (I rate[n] / h - kp (theta[n] - s[n])) / D and theta[n+1] = theta[n] + h rate[n+1], so
// theta(z) / s(z) = (kp / D) / ((z - 1)(z - I / (h D)) / (h z) + kp / D), at z = exp(i w h).
Response discrete_law(double kp, double kd, double h, double f) {
    const double D = kInertia / h + kp * h + kd;
    const std::complex<double> z = std::exp(std::complex<double>(0, 2 * M_PI * f * h));
    const std::complex<double> H = (kp / D) / ((z - 1.0) * (z - kInertia / (h * D)) / (h * z) + kp / D);
    return {std::abs(H), std::arg(H)};
}

// The continuous law the thesis prints, I theta'' + kd theta' + kp (theta - s) = 0.
Response continuous_law(double kp, double kd, double f) {
    const double w = 2 * M_PI * f;
    const std::complex<double> H = kp / std::complex<double>(kp - kInertia * w * w, kd * w);
    return {std::abs(H), std::arg(H)};
}

}  // namespace

TEST(Motor, LiteralReadingIsTheLagOfKdOverKp) {
    const PhysicsSettings s;  // Table A.4: kp = C K_P = 0.5, kd = C K_D = 0.35, a lag of 0.7 s
    for (double f : {0.5, 1.0, 2.0}) {
        const Response got = simulated(MotorReading::literal, f);
        const Response law = discrete_law(s.force * s.kp, s.force * s.kd, s.dt, f);
        const Response printed = continuous_law(s.force * s.kp, s.force * s.kd, f);
        std::printf("literal  %.1f Hz: ratio %.4f phase %+.4f rad (law %.4f %+.4f; as printed %.4f %+.4f)\n", f,
                    got.ratio, got.phase, law.ratio, law.phase, printed.ratio, printed.phase);
        EXPECT_NEAR(got.ratio, law.ratio, 2e-3 * law.ratio) << f << " Hz";
        EXPECT_NEAR(got.phase, law.phase, 2e-3) << f << " Hz";
        // and the thesis's formula itself, to within the step's discretisation: 41 %, 22 %, 11 %
        EXPECT_NEAR(got.ratio, printed.ratio, 0.03 * printed.ratio) << f << " Hz";
        EXPECT_NEAR(got.phase, printed.phase, 0.06) << f << " Hz";
        const double lag = 1.0 / std::sqrt(1.0 + std::pow(2 * M_PI * f * s.kd / s.kp, 2));
        EXPECT_NEAR(got.ratio, lag, 0.03 * lag) << f << " Hz: the first-order lag K_D / K_P";
    }
}

TEST(Motor, PerStepReadingTakesKdTimesDtAndKiOverDt) {
    const PhysicsSettings s;
    for (double f : {0.5, 1.0, 2.0}) {
        const Response got = simulated(MotorReading::per_step, f);
        const Response law = discrete_law(s.force * s.kp, s.force * s.kd * s.dt, s.dt, f);
        std::printf("per_step %.1f Hz: ratio %.4f phase %+.4f rad (law %.4f %+.4f)\n", f, got.ratio, got.phase,
                    law.ratio, law.phase);
        EXPECT_NEAR(got.ratio, law.ratio, 2e-3 * law.ratio) << f << " Hz";
        EXPECT_NEAR(got.phase, law.phase, 2e-3) << f << " Hz";
        EXPECT_GT(got.ratio, 0.95) << f << " Hz: the joint follows its setpoint";
    }
}
