#include "neubot/controllers/cpg_controller.hpp"

#include <stdexcept>
#include <string>

namespace neubot {
namespace {

Cpg build(const CpgSpec& s, int n_actuated) {
    if (static_cast<int>(s.offsets.size()) != n_actuated)
        throw std::invalid_argument("cpg: " + std::to_string(s.offsets.size()) + " offsets for " +
                                    std::to_string(n_actuated) + " actuated joints (one oscillator per joint)");
    if (n_actuated < 1) throw std::invalid_argument("cpg: the robot has no actuated joint");
    const LeakyNetwork unit(s.tau, s.bias, s.weights, s.drive_weights, s.n_drive);
    Cpg cpg(unit, n_actuated, s.couplings, s.motor_left, s.motor_right, s.dt);
    cpg.set_drive_all(s.drive);
    cpg.reset(s.seed);
    return cpg;
}

}  // namespace

CpgController::CpgController(const CpgSpec& spec, int n_actuated, const std::vector<SensorSpec>& sensors)
    : spec_(spec), cpg_(build(spec, n_actuated)), feedback_(spec, sensors) {}

void CpgController::setpoints(const ControllerInput& in, std::vector<double>& out) {
    for (std::size_t k = 0; k < out.size(); ++k)
        out[k] = spec_.gain * cpg_.output(static_cast<int>(k)) + spec_.offsets[k];
    if (feedback_.active() && in.sensors) cpg_.set_drive_all(feedback_.levels(*in.sensors));
    cpg_.step(in.dt);
}

}  // namespace neubot
