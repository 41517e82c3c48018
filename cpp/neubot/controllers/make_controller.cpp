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
namespace {

using Sensors = std::vector<SensorSpec>;
using Built = std::unique_ptr<Controller>;

// How each kind is built: one specialisation per name of NEUBOT_CONTROLLER_KINDS (a kind added there
// without one here fails to link).
template <ControllerKind K>
Built build(const ControllerSpec& spec, int n_actuated, const Sensors& sensors);

template <>
Built build<ControllerKind::none>(const ControllerSpec&, int, const Sensors&) {
    return std::make_unique<HoldController>();
}
template <>
Built build<ControllerKind::sine>(const ControllerSpec& spec, int, const Sensors&) {
    return std::make_unique<SineController>(spec.sine);
}
template <>
Built build<ControllerKind::cpg>(const ControllerSpec& spec, int n_actuated, const Sensors& sensors) {
    return std::make_unique<CpgController>(spec.cpg, n_actuated, sensors);
}
template <>
Built build<ControllerKind::rotation>(const ControllerSpec& spec, int n_actuated, const Sensors& sensors) {
    return std::make_unique<RotationController>(spec, n_actuated, sensors);
}
template <>
Built build<ControllerKind::jet>(const ControllerSpec& spec, int, const Sensors&) {
    return std::make_unique<JetController>(spec.jet_thrust);
}
template <>
Built build<ControllerKind::schedule>(const ControllerSpec& spec, int n_actuated, const Sensors& sensors) {
    return std::make_unique<ScheduleController>(spec, n_actuated, sensors);
}
template <>
Built build<ControllerKind::homing>(const ControllerSpec& spec, int, const Sensors&) {
    return std::make_unique<HomingController>(spec.homing);
}
template <>
Built build<ControllerKind::scene>(const ControllerSpec& spec, int n_actuated, const Sensors& sensors) {
    return std::make_unique<SceneController>(spec, n_actuated, sensors);
}

using Builder = Built (*)(const ControllerSpec&, int, const Sensors&);
#define NEUBOT_BUILDER(name, doc) &build<ControllerKind::name>,
constexpr Builder kBuilders[] = {NEUBOT_CONTROLLER_KINDS(NEUBOT_BUILDER)};
#undef NEUBOT_BUILDER

}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, int n_actuated, const Sensors& sensors) {
    if (!spec.kind.valid()) throw std::invalid_argument("controller: kind must be " + enum_names<ControllerKind>());
    return kBuilders[static_cast<std::size_t>(static_cast<ControllerKind>(spec.kind))](spec, n_actuated, sensors);
}

}  // namespace neubot
