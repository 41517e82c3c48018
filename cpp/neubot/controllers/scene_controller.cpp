#include "neubot/controllers/scene_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace neubot {

SceneController::SceneController(const ControllerSpec& spec, int n_actuated, const std::vector<SensorSpec>& sensors) {
    int module = 0, joint = 0;  // the parts' counts fit the modules: check_spec
    for (std::size_t p = 0; p < spec.parts.size(); ++p) {
        Part part;
        part.first_module = module;
        part.n_modules = spec.part_modules[p];
        std::vector<SensorSpec> own;
        for (std::size_t k = 0; k < sensors.size(); ++k)
            if (sensors[k].module >= module && sensors[k].module < module + part.n_modules) {
                own.push_back(sensors[k]);
                part.sensors.push_back(static_cast<int>(k));
            }
        part.readings.assign(own.size(), 0.0);
        part.controller = make_controller(spec.parts[p], spec.part_actuated[p], own);
        for (int k = 0; k < spec.part_actuated[p]; ++k) {
            part.joints.push_back(joint + k);
            owner_.emplace_back(static_cast<int>(p), k);
        }
        part.angles.assign(part.joints.size(), 0.0);
        part.setpoints.assign(part.joints.size(), 0.0);
        part.actuators.thrust.assign(part.n_modules, {});
        part.actuators.polarity.assign(part.n_modules, kAllAttract);
        module += part.n_modules;
        joint += spec.part_actuated[p];
        parts_.push_back(std::move(part));
    }
    if (joint != n_actuated)
        throw std::invalid_argument("scene: the parts have " + std::to_string(joint) + " actuated joints, the world " +
                                    std::to_string(n_actuated));
    n_joints_ = joint;
}

bool SceneController::adopt_joint(int parent, int child) {
    for (int module : {parent, child})
        for (Part& p : parts_)
            if (module >= p.first_module && module < p.first_module + p.n_modules &&
                p.controller->adopt_joint(parent, child)) {
                owner_.emplace_back(static_cast<int>(&p - parts_.data()), static_cast<int>(p.joints.size()));
                p.joints.push_back(n_joints_++);
                p.angles.push_back(0.0);
                p.setpoints.push_back(0.0);
                return true;
            }
    return false;
}

double SceneController::torque(std::size_t k) const {
    const auto [part, local] = owner_[k];
    return parts_[part].controller->torque(static_cast<std::size_t>(local));
}

ControllerInput SceneController::Part::input(const ControllerInput& scene) {
    ControllerInput local = scene;
    local.angles = &angles;
    local.first_module = scene.first_module + first_module;
    if (scene.sensors) {
        for (std::size_t k = 0; k < sensors.size(); ++k) readings[k] = (*scene.sensors)[sensors[k]];
        local.sensors = &readings;
    }
    return local;
}

void SceneController::setpoints(const ControllerInput& in, std::vector<double>& out) {
    for (Part& p : parts_) {
        for (std::size_t k = 0; k < p.joints.size(); ++k) p.angles[k] = (*in.angles)[p.joints[k]];
        p.controller->setpoints(p.input(in), p.setpoints);
        for (std::size_t k = 0; k < p.joints.size(); ++k) out[p.joints[k]] = p.setpoints[k];
    }
}

void SceneController::actuate(const ControllerInput& in, Actuators& out) {
    for (Part& p : parts_) {
        std::copy_n(out.thrust.begin() + p.first_module, p.n_modules, p.actuators.thrust.begin());
        std::copy_n(out.polarity.begin() + p.first_module, p.n_modules, p.actuators.polarity.begin());
        p.controller->actuate(p.input(in), p.actuators);
        std::copy(p.actuators.thrust.begin(), p.actuators.thrust.end(), out.thrust.begin() + p.first_module);
        std::copy(p.actuators.polarity.begin(), p.actuators.polarity.end(), out.polarity.begin() + p.first_module);
    }
}

bool SceneController::actuates() const {
    return std::any_of(parts_.begin(), parts_.end(), [](const Part& p) { return p.controller->actuates(); });
}

int SceneController::signal_count() const {
    int n = 0;
    for (const Part& p : parts_) n += p.controller->signal_count();
    return n;
}

void SceneController::signals(double* out) const {
    for (const Part& p : parts_) {
        p.controller->signals(out);
        out += p.controller->signal_count();
    }
}

}  // namespace neubot
