#include "neubot/controllers/rotation_controller.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace neubot {

RotationController::RotationController(const ControllerSpec& spec, int n_actuated,
                                       const std::vector<SensorSpec>& sensors)
    : spec_(spec.rotation) {
    if (static_cast<int>(spec_.directions.size()) != n_actuated)
        throw std::invalid_argument("rotation: " + std::to_string(spec_.directions.size()) + " directions for " +
                                    std::to_string(n_actuated) + " actuated joints");
    for (int k = 0; k < n_actuated; ++k)  // each -1, 0 or 1, the speed finite: check_spec
        if (spec_.directions[k] == 0) oscillating_.push_back(k);
    if (!oscillating_.empty()) {
        cpg_ = std::make_unique<CpgController>(spec.cpg, static_cast<int>(oscillating_.size()), sensors);
        cpg_setpoints_.assign(oscillating_.size(), 0.0);
    }
}

double RotationController::torque(std::size_t k) const {
    if (spec_.drive != RotationDrive::torque || k >= spec_.directions.size() || spec_.directions[k] == 0)
        return std::numeric_limits<double>::quiet_NaN();
    return spec_.directions[k] * spec_.torque;
}

void RotationController::setpoints(const ControllerInput& in, std::vector<double>& out) {
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = spec_.directions[k] * spec_.speed * in.t;
    if (!cpg_) return;
    cpg_->setpoints(in, cpg_setpoints_);
    for (std::size_t i = 0; i < oscillating_.size(); ++i) out[oscillating_[i]] = cpg_setpoints_[i];
}

}  // namespace neubot
