#include "neubot/controllers/sensory_drive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace neubot {

SensoryDrive::SensoryDrive(const CpgSpec& spec, const std::vector<SensorSpec>& sensors)
    : base_(spec.drive),
      gains_(spec.feedback),
      levels_(spec.drive),
      n_sensors_(static_cast<int>(sensors.size())),
      normalise_(spec.feedback_normalise),
      lo_(spec.drive_min),
      hi_(spec.drive_max) {
    if (gains_.empty()) return;
    const std::size_t expected = spec.drive.size() * sensors.size();
    if (gains_.size() != expected)
        throw std::invalid_argument(
            "cpg: " + std::to_string(gains_.size()) + " feedback gains for " + std::to_string(spec.drive.size()) +
            " drive levels x " + std::to_string(sensors.size()) + " sensors (need " + std::to_string(expected) + ")");
    for (double g : gains_)
        if (!std::isfinite(g)) throw std::invalid_argument("cpg: feedback gains must be finite");
    if (!(std::isfinite(lo_) && std::isfinite(hi_) && lo_ <= hi_))
        throw std::invalid_argument("cpg: the drive range [drive_min, drive_max] must be finite and not empty");
    for (const SensorSpec& s : sensors) is_light_.push_back(s.kind == SensorKind::light);
}

const std::vector<double>& SensoryDrive::levels(const std::vector<double>& readings) {
    double light_sum = 0.0;
    if (normalise_)
        for (int s = 0; s < n_sensors_; ++s)
            if (is_light_[s]) light_sum += readings[s];
    for (std::size_t d = 0; d < base_.size(); ++d) {
        double bs = base_[d];
        for (int s = 0; s < n_sensors_; ++s) {
            double x = readings[s];
            if (normalise_ && is_light_[s]) x = light_sum > 0.0 ? x / light_sum : 0.0;
            bs += gains_[d * n_sensors_ + s] * x;
        }
        levels_[d] = std::clamp(bs, lo_, hi_);
    }
    return levels_;
}

}  // namespace neubot
