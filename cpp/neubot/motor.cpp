#include "neubot/motor.hpp"

#include <cmath>

namespace neubot {

namespace {

// The factor that turns a derivative per step into one per second (and a sum per step into an integral).
double per_step(const PhysicsSettings& s) { return s.motor == MotorReading::per_step ? s.dt : 1.0; }

}  // namespace

PidMotor::PidMotor(dJointID hinge, const PhysicsSettings& s)
    : hinge_(hinge),
      kp_(s.force * s.kp),
      ki_(s.force * s.ki / per_step(s)),
      kd_(s.force * s.kd * per_step(s)),
      h_(s.dt) {
    const double stiffness = h_ * kp_ + kd_;
    dJointSetHingeParam(hinge_, dParamFMax, dInfinity);
    dJointSetHingeParam(hinge_, dParamCFM, stiffness > 0 ? 1.0 / stiffness : 0.0);
}

namespace {

// A step turns a joint by far less than pi (the guards stop spins above max_angular_speed), so a jump of
// the wrapped angle by more than pi is ODE wrapping it: a turn, whose sign the jump gives.
long wraps(double before, double now) { return now - before > M_PI ? -1 : (now - before < -M_PI ? 1 : 0); }

}  // namespace

void PidMotor::sense() {
    const double raw = dJointGetHingeAngle(hinge_);
    turns_ += wraps(raw_, raw);
    raw_ = raw;
    angle_ = raw + 2.0 * M_PI * static_cast<double>(turns_);
}

void PidMotor::push(double torque) {
    dJointSetHingeParam(hinge_, dParamFMax, 0.0);  // no velocity row: the hinge turns freely under the torque
    dJointAddHingeTorque(hinge_, torque);
}

void PidMotor::drive(double setpoint) {
    const double error = angle_ - setpoint;
    integral_ += error * h_;
    const double stiffness = h_ * kp_ + kd_;
    if (stiffness <= 0) {  // no gains: a free hinge
        dJointSetHingeParam(hinge_, dParamFMax, 0.0);
        return;
    }
    // ODE's hinge motor acts on body 1 relative to body 2 with the sign of the hinge angle.
    const double target_rate = -(kp_ * error + ki_ * integral_) / stiffness;
    dJointSetHingeParam(hinge_, dParamVel, target_rate);
}

}  // namespace neubot
