#include "neubot/controllers/schedule_controller.hpp"

namespace neubot {
namespace {

std::unique_ptr<Controller> make_base(const ControllerSpec& spec, int n_actuated,
                                      const std::vector<SensorSpec>& sensors) {
    ControllerSpec base = spec;
    base.kind = spec.base;  // a joint controller, and the commands sorted: check_spec
    return make_controller(base, n_actuated, sensors);
}

}  // namespace

ScheduleController::ScheduleController(const ControllerSpec& spec, int n_actuated,
                                       const std::vector<SensorSpec>& sensors)
    : commands_(spec.commands), base_(make_base(spec, n_actuated, sensors)) {}

void ScheduleController::setpoints(const ControllerInput& in, std::vector<double>& out) {
    base_->setpoints(in, out);
    if (drive_ != 1.0)
        for (double& x : out) x *= drive_;
}

void ScheduleController::actuate(const ControllerInput& in, Actuators& out) {
    // The step nearest each command's time: the first whose start is past t - dt/2.
    for (; next_ < commands_.size() && commands_[next_].t < in.t + 0.5 * in.dt; ++next_) {
        const Command& c = commands_[next_];
        switch (c.kind) {
            case CommandKind::thrust:
                for (int j = 0; j < kJets; ++j)
                    if (c.jet < 0 || c.jet == j) out.thrust[c.module][j] = c.value;
                break;
            case CommandKind::polarity:
                out.polarity[c.module][c.face * kRings] = c.inner;
                out.polarity[c.module][c.face * kRings + 1] = c.outer;
                break;
            case CommandKind::drive:
                drive_ = c.value;
                break;
            case CommandKind::release:
                out.polarity[c.module][c.face * kRings] = kRepel;
                out.polarity[c.module][c.face * kRings + 1] = kRepel;
                break;
        }
    }
}

}  // namespace neubot
