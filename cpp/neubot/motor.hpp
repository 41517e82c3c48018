// The PID motor of thesis ch. 6.6 on a hinge joint:
//   T = C [ -K_P (theta - theta*) - K_D dtheta/dt - K_I integral(theta - theta*) dt ]
// (the thesis prints +K_I; with that sign the integral pushes away from the setpoint, so we use the
// stabilising sign; K_I is tiny at the Table A.4 value, 1e-4, either way).
//
// Why not an explicit torque: with 0.1 m, 1 kg cubes the reduced inertia about a joint is about
// 8.3e-4 kg m^2, and dt * C K_D / I = 0.0075 * 0.35 / 8.3e-4 = 3.2 > 2, past the stability limit of an
// explicit damper; chains of 2 to 6 modules blow up. So the proportional and derivative parts are
// solved implicitly by ODE, as a velocity-motor row softened by CFM (the spring-damper equivalence of
// the ODE manual, "How do I make a spring"): with kp = C K_P, kd = C K_D, h = dt,
//   target rate  = -kp (theta - theta*) / (h kp + kd),     CFM = 1 / (h kp + kd),
// which makes ODE apply T = -kp (theta_next - theta*) - kd dtheta_next/dt, i.e. the PD law evaluated at
// the end of the step (backward Euler), including all the coupling with the rest of the robot. It is
// stable for any gains and tends to the thesis's law as dt -> 0. The small integral part is explicit.
//
// Two readings of the gains (PhysicsSettings::motor), since the thesis does not say how its code took
// the derivative and the integral, and the choice sets how fast a joint follows its setpoint:
//   literal   K_D on d(theta)/dt [rad/s] and K_I on the integral of the error [rad s], as printed. The
//             joint is then a first-order lag of time constant K_D / K_P = 0.7 s at Table A.4's gains:
//             its amplitude ratio to a sine setpoint of frequency f is 1 / sqrt(1 + (2 pi f K_D/K_P)^2).
//   per_step  K_D on the angle change over one step and K_I on the sum of the errors of every step, as
//             step-based code often writes a PID: kd = C K_D dt and ki = C K_I / dt in the law above,
//             a lag of K_D dt / K_P = 5 ms, so the joint follows as far as its inertia and the water let it.
#pragma once

#include "neubot/spec.hpp"

#include <ode/ode.h>

namespace neubot {

class PidMotor {
public:
    PidMotor(dJointID hinge, const PhysicsSettings& s);
    // Reads the hinge once after each step (and once before the first): angle() until the next step.
    void sense();
    // Sets the motor for the coming step towards `setpoint` [rad] from angle().
    void drive(double setpoint);
    // Turns the motor off for good and applies `torque` [N m] on the hinge for the coming step: on body 1
    // about the axis and the opposite on body 2 (continuous rotation's torque reading).
    void push(double torque);
    // The hinge angle since placement, counted across turns: ODE's hinge angle wraps at +-pi, which a
    // continuously rotating joint (ch. 11.6) or a setpoint beyond pi would see as a jump of 2 pi.
    double angle() const { return angle_; }

private:
    dJointID hinge_;
    double kp_, ki_, kd_, h_;
    double integral_ = 0.0;
    double raw_ = 0.0;  // ODE's wrapped angle at the last sense()
    long turns_ = 0;    // whole turns made up to then
    double angle_ = 0.0;
};

}  // namespace neubot
