#include "neubot/controllers/schedule_controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace neubot {
namespace {

std::unique_ptr<Controller> make_base(const ControllerSpec& spec, int n_actuated,
                                      const std::vector<SensorSpec>& sensors) {
    if (spec.base != "none" && spec.base != "sine" && spec.base != "cpg" && spec.base != "rotation")
        throw std::invalid_argument("schedule: the base controller must be none, sine, cpg or rotation, not '" +
                                    spec.base + "'");
    ControllerSpec base = spec;
    base.kind = spec.base;
    return make_controller(base, n_actuated, sensors);
}

}  // namespace

ScheduleController::ScheduleController(const ControllerSpec& spec, int n_actuated,
                                       const std::vector<SensorSpec>& sensors)
    : commands_(spec.commands), base_(make_base(spec, n_actuated, sensors)) {
    if (!std::is_sorted(commands_.begin(), commands_.end(),
                        [](const Command& a, const Command& b) { return a.t < b.t; }))
        throw std::invalid_argument("schedule: the commands must be sorted by time");
}

void ScheduleController::setpoints(const ControllerInput& in, std::vector<double>& out) {
    base_->setpoints(in, out);
    if (drive_ != 1.0)
        for (double& x : out) x *= drive_;
}

void ScheduleController::actuate(const ControllerInput& in, Actuators& out) {
    // The step nearest each command's time: the first whose start is past t - dt/2.
    for (; next_ < commands_.size() && commands_[next_].t < in.t + 0.5 * in.dt; ++next_) {
        const Command& c = commands_[next_];
        if (c.kind == "thrust") {
            for (int j = 0; j < kJets; ++j)
                if (c.jet < 0 || c.jet == j) out.thrust[c.module][j] = c.value;
        } else if (c.kind == "polarity") {
            out.polarity[c.module][c.face * kRings] = c.inner;
            out.polarity[c.module][c.face * kRings + 1] = c.outer;
        } else if (c.kind == "drive") {
            drive_ = c.value;
        } else {  // "release" (check_spec admits no other kind)
            out.polarity[c.module][c.face * kRings] = kRepel;
            out.polarity[c.module][c.face * kRings + 1] = kRepel;
        }
    }
}

}  // namespace neubot
