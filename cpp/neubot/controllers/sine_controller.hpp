// The sine baseline of thesis ch. 8: a travelling wave along the actuated joints,
//   setpoint_j(t) = offset + a(t) * sin(2 pi f t - j * phase_lag),  j = 0, 1, ... in joint order,
// a(t) = amplitude * min(1, t / ramp): a soft start over the first `ramp` seconds (0: none, the thesis's).
#pragma once

#include "neubot/controllers/controller.hpp"

namespace neubot {

class SineController final : public Controller {
public:
    explicit SineController(const SineSpec& spec) : spec_(spec) {}
    void setpoints(const ControllerInput& in, std::vector<double>& out) override;
    // The wave goes on along any joint docked during the run: the next joint takes the next phase.
    bool adopt_joint(int, int) override { return true; }

private:
    SineSpec spec_;
};

}  // namespace neubot
