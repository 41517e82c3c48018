#include "neubot/controllers/jet_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace neubot {

JetController::JetController(const std::vector<double>& thrust) {
    if (thrust.size() != static_cast<std::size_t>(kJets))
        throw std::invalid_argument("jet: " + std::to_string(thrust.size()) + " thrusts for " + std::to_string(kJets) +
                                    " jets");
    std::copy(thrust.begin(), thrust.end(), thrust_.begin());  // each finite and >= 0: check_spec
}

void JetController::setpoints(const ControllerInput&, std::vector<double>& out) {
    for (double& x : out) x = 0.0;
}

void JetController::actuate(const ControllerInput&, Actuators& out) {
    for (auto& t : out.thrust) t = thrust_;
}

}  // namespace neubot
