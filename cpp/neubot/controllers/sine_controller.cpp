#include "neubot/controllers/sine_controller.hpp"

#include <cmath>

namespace neubot {

void SineController::setpoints(const ControllerInput& in, std::vector<double>& out) {
    const double phase = 2.0 * M_PI * spec_.frequency * in.t;
    const double amplitude = in.t < spec_.ramp ? spec_.amplitude * in.t / spec_.ramp : spec_.amplitude;
    for (std::size_t j = 0; j < out.size(); ++j)
        out[j] = spec_.offset + amplitude * std::sin(phase - static_cast<double>(j) * spec_.phase_lag);
}

}  // namespace neubot
