// The controllers of a scene (nb.Scene): one per part (a robot or a lone module), each seeing only its
// own modules' jets and polarities and its own actuated joints, in the order the parts were given. A
// joint docked during the run goes to the part of its parent module (else of its child) if that part's
// controller adopts it. A part sees the face sensors on its own modules, in the scene's order (so a
// robot with sensory feedback steers in a scene as it does alone).
#pragma once

#include "neubot/controllers/controller.hpp"

#include <utility>
#include <vector>

namespace neubot {

class SceneController final : public Controller {
public:
    // Throws std::invalid_argument when the parts' joint counts do not add up to n_actuated; their
    // counts and kinds are checked against the robot by check_spec.
    SceneController(const ControllerSpec& spec, int n_actuated, const std::vector<SensorSpec>& sensors = {});
    void setpoints(const ControllerInput& in, std::vector<double>& out) override;
    void actuate(const ControllerInput& in, Actuators& out) override;
    bool actuates() const override;
    double torque(std::size_t k) const override;
    bool adopt_joint(int parent, int child) override;
    int signal_count() const override;
    void signals(double* out) const override;

private:
    struct Part {
        std::unique_ptr<Controller> controller;
        int first_module, n_modules;
        std::vector<int> joints;  // its joints' places in the scene's setpoints
        std::vector<double> angles, setpoints;
        Actuators actuators;
        std::vector<int> sensors;      // its sensors' places in the scene's readings
        std::vector<double> readings;  // theirs, copied each step
        // What the part's controller is given: its own joints' angles, modules and readings.
        ControllerInput input(const ControllerInput& scene);
    };
    std::vector<Part> parts_;
    std::vector<std::pair<int, int>> owner_;  // per scene joint: its part and its place among the part's
    int n_joints_ = 0;                        // the scene's controlled joints so far
};

}  // namespace neubot
