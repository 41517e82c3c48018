// Time-stamped commands run in C++ (nb.ScheduleController): jet thrusts, face polarities, releases and
// the joints' drive (spec.hpp's Command), each applied at the step nearest its time and held until
// changed; the joints are driven meanwhile by the controller of kind `base` (a CPG that swims while the
// tail lets go), its setpoints scaled by the drive (0: the joints hold still).
#pragma once

#include "neubot/controllers/controller.hpp"

namespace neubot {

class ScheduleController final : public Controller {
public:
    // The base a joint controller, the commands sorted and their indices within the robot: check_spec.
    // sensors: what a base CPG with feedback reads (make_controller).
    ScheduleController(const ControllerSpec& spec, int n_actuated, const std::vector<SensorSpec>& sensors = {});
    void setpoints(const ControllerInput& in, std::vector<double>& out) override;
    void actuate(const ControllerInput& in, Actuators& out) override;
    bool actuates() const override { return true; }
    double torque(std::size_t k) const override { return base_->torque(k) * drive_; }  // drive 0: none
    bool adopt_joint(int parent, int child) override { return base_->adopt_joint(parent, child); }
    int signal_count() const override { return base_->signal_count(); }
    void signals(double* out) const override { base_->signals(out); }

private:
    std::vector<Command> commands_;
    std::size_t next_ = 0;
    double drive_ = 1.0;
    std::unique_ptr<Controller> base_;
};

}  // namespace neubot
