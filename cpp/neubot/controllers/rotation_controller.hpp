// Continuous rotation (thesis ch. 11.6), in one of two readings (RotationSpec::drive), since the thesis
// gives both: its text speaks of "a very simple controller which makes the motors turn at a given angular
// velocity", its Table A.4 of rot_vel as "the magnitude of the torque applied on the module in direction
// of the hinge axis ... applied on the 2 modules in contrary sens".
//   speed:  each rotating joint's setpoint advances at a constant speed, setpoint_k(t) = direction_k *
//           speed * t, and the ch. 6.6 PID makes the joint follow it (one motor model for both kinds of
//           joint);
//   torque: the joint's PID is off and a constant torque direction_k * torque acts on its two modules in
//           opposite senses (ODE's hinge torque); the water's drag sets the speed it reaches.
// Joints with direction 0 follow a CPG over just those joints (the mixed robots of ch. 12).
#pragma once

#include "neubot/controllers/controller.hpp"
#include "neubot/controllers/cpg_controller.hpp"

#include <memory>

namespace neubot {

class RotationController final : public Controller {
public:
    // Throws std::invalid_argument when the directions do not fit n_actuated joints. The CPG (if any)
    // may take feedback from the sensors.
    RotationController(const ControllerSpec& spec, int n_actuated, const std::vector<SensorSpec>& sensors = {});
    void setpoints(const ControllerInput& in, std::vector<double>& out) override;
    double torque(std::size_t k) const override;
    int signal_count() const override { return cpg_ ? cpg_->signal_count() : 0; }
    void signals(double* out) const override {
        if (cpg_) cpg_->signals(out);
    }

private:
    RotationSpec spec_;
    std::vector<int> oscillating_;        // the actuated joints the CPG drives, in joint order
    std::unique_ptr<CpgController> cpg_;  // null when every joint rotates
    std::vector<double> cpg_setpoints_;
};

}  // namespace neubot
