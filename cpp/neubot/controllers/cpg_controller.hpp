// The CPG controller of thesis appendix A.3 / ch. 10: coupled neural oscillators, one per actuated joint;
// each oscillator's output x(M_l) - x(M_r), amplified by `gain` and shifted by its offset gene, is the
// setpoint of its joint's PID. The network advances with the physics, in its own RK4 sub-steps. With
// feedback gains the tonic drive follows the face sensors (sensory_drive.hpp).
#pragma once

#include "neubot/controllers/controller.hpp"
#include "neubot/controllers/sensory_drive.hpp"
#include "neubot/neural/cpg.hpp"

namespace neubot {

class CpgController final : public Controller {
public:
    // Throws std::invalid_argument when the spec does not fit n_actuated joints (or its feedback the sensors).
    CpgController(const CpgSpec& spec, int n_actuated, const std::vector<SensorSpec>& sensors = {});
    void setpoints(const ControllerInput& in, std::vector<double>& out) override;
    int signal_count() const override { return cpg_.count(); }
    void signals(double* out) const override { cpg_.outputs(out); }

private:
    CpgSpec spec_;
    Cpg cpg_;
    SensoryDrive feedback_;  // inactive without feedback gains: the constant drive of the thesis
};

}  // namespace neubot
