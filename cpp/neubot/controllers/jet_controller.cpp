#include "neubot/controllers/jet_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace neubot {

JetController::JetController(const std::vector<double>& thrust) {
    if (thrust.size() != static_cast<std::size_t>(kJets))
        throw std::invalid_argument("jet: " + std::to_string(thrust.size()) + " thrusts for " + std::to_string(kJets) +
                                    " jets");
    for (int j = 0; j < kJets; ++j) {
        if (!(std::isfinite(thrust[j]) && thrust[j] >= 0))
            throw std::invalid_argument("jet: the thrust of jet " + std::to_string(j) + " must be finite and >= 0");
        thrust_[j] = thrust[j];
    }
}

void JetController::setpoints(const ControllerInput&, std::vector<double>& out) {
    for (double& x : out) x = 0.0;
}

void JetController::actuate(const ControllerInput&, Actuators& out) {
    for (auto& t : out.thrust) t = thrust_;
}

}  // namespace neubot
