// A controller turns time and sensor values into one setpoint per actuated joint, once per physics step
// (thesis ch. 5: "a module has one and only one controller"; here one controller drives the whole robot,
// which is what the thesis's coupled CPGs need).
#pragma once

#include "neubot/spec.hpp"

#include <array>
#include <limits>
#include <memory>
#include <vector>

namespace neubot {

class Module;

struct ControllerInput {
    double t = 0.0;                               // time at the start of the step [s]
    double dt = 0.0;                              // step [s]
    const std::vector<double>* angles = nullptr;  // current angle of each actuated joint [rad]
    // For controllers that sense other modules (homing): every module of the world and its ring
    // polarities; this controller's own modules are first_module onwards (its Actuators hold only those).
    const std::vector<std::unique_ptr<Module>>* modules = nullptr;
    const std::vector<FacePolarity>* polarity = nullptr;
    int first_module = 0;
    const std::vector<double>* sensors = nullptr;  // the face sensors' readings (RobotSpec::sensors order)
};

// What a controller commands besides joint setpoints (ch. 3.1: jets and magnet polarity), per module.
// The World keeps it from step to step: a command holds until changed.
struct Actuators {
    std::vector<std::array<double, kJets>> thrust;  // [N]; the World clamps each to [0, jet_max_thrust]
    std::vector<FacePolarity> polarity;             // kAttract, kNeutral, kRepel per ring (magnets.hpp)
};

class Controller {
public:
    virtual ~Controller() = default;
    // Writes the setpoint of each actuated joint [rad] into out (already sized).
    virtual void setpoints(const ControllerInput& in, std::vector<double>& out) = 0;
    // A joint this controller drives by a torque instead of a setpoint: the torque [N m] for slot k in
    // the coming step (after setpoints()), NaN for the joints whose PID follows their setpoint.
    virtual double torque(std::size_t /*k*/) const { return std::numeric_limits<double>::quiet_NaN(); }
    // Sets jets and polarities for the coming step (after setpoints()); most controllers leave them.
    virtual void actuate(const ControllerInput& /*in*/, Actuators& /*out*/) {}
    // Whether actuate() may change a polarity or a jet's thrust: if not, the World looks for docks that
    // repel only once, at the first step, and never at the jets, so that a robot without magnets or jets
    // pays nothing for them.
    virtual bool actuates() const { return false; }
    // A dock joined modules `parent` and `child` (World indices) by a new actuated joint: true if this
    // controller drives it from now on, as its last joint (setpoints() then gets one more); false, and
    // the joint holds its docking angle.
    virtual bool adopt_joint(int /*parent*/, int /*child*/) { return false; }
    // Internal signals worth recording (e.g. neural activity): how many, and their current values.
    virtual int signal_count() const { return 0; }
    virtual void signals(double* /*out*/) const {}
};

// Holds every joint at its placement angle.
class HoldController final : public Controller {
public:
    void setpoints(const ControllerInput&, std::vector<double>& out) override {
        for (double& x : out) x = 0.0;
    }
};

// sensors: the robot's face sensors, what a CPG with feedback reads, in this order (a schedule passes them
// to its base; a scene gives each part those on its own modules).
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, int n_actuated,
                                            const std::vector<SensorSpec>& sensors = {});

}  // namespace neubot
