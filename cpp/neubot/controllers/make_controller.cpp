#include "neubot/controllers/controller.hpp"
#include "neubot/controllers/cpg_controller.hpp"
#include "neubot/controllers/homing_controller.hpp"
#include "neubot/controllers/jet_controller.hpp"
#include "neubot/controllers/rotation_controller.hpp"
#include "neubot/controllers/scene_controller.hpp"
#include "neubot/controllers/schedule_controller.hpp"
#include "neubot/controllers/sine_controller.hpp"

#include <stdexcept>

namespace neubot {

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, int n_actuated,
                                            const std::vector<SensorSpec>& sensors) {
    if (spec.kind == "none") return std::make_unique<HoldController>();
    if (spec.kind == "sine") return std::make_unique<SineController>(spec.sine);
    if (spec.kind == "cpg") return std::make_unique<CpgController>(spec.cpg, n_actuated, sensors);
    if (spec.kind == "rotation") return std::make_unique<RotationController>(spec, n_actuated, sensors);
    if (spec.kind == "jet") return std::make_unique<JetController>(spec.jet_thrust);
    if (spec.kind == "schedule") return std::make_unique<ScheduleController>(spec, n_actuated, sensors);
    if (spec.kind == "homing") return std::make_unique<HomingController>(spec.homing);
    if (spec.kind == "scene") return std::make_unique<SceneController>(spec, n_actuated, sensors);
    throw std::invalid_argument("unknown controller kind '" + spec.kind + "'");
}

}  // namespace neubot
