// Constant thrust on the eight jets of every module (nb.JetController): the simplest way to make lone
// modules swim (ch. 3.1.2). Joints, if any, hold their placement angle.
#pragma once

#include "neubot/controllers/controller.hpp"

namespace neubot {

class JetController final : public Controller {
public:
    // Throws std::invalid_argument unless `thrust` holds kJets values [N] (each finite and >= 0: check_spec).
    explicit JetController(const std::vector<double>& thrust);
    void setpoints(const ControllerInput&, std::vector<double>& out) override;
    void actuate(const ControllerInput&, Actuators& out) override;
    bool actuates() const override { return true; }

private:
    std::array<double, kJets> thrust_{};
};

}  // namespace neubot
