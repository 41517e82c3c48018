// Continuous rotation (thesis ch. 11.6): each rotating joint's setpoint advances at a constant speed,
//   setpoint_k(t) = direction_k * speed * t,
// and the ch. 6.6 PID makes the joint follow it. The thesis's Table A.4 calls rot_vel "the magnitude of
// the torque" yet says it gives "PI/4 / second"; we drive a speed (the text of 11.6: "a very simple
// controller which makes the motors turn at a given angular velocity") through the same PID as the
// oscillators, so that a robot mixing both kinds of joints uses one motor model. Joints with direction 0
// follow a CPG over just those joints (the mixed robots of ch. 12).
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
