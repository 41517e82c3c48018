// Bindings of the physics: the spec structs field by field (PhysicsSettings and the recorded arrays
// from the lists of neubot/fields.hpp), episodes with the GIL released, results as NumPy arrays.
// Conversions only.
#include "neubot/check_spec.hpp"
#include "neubot/episode.hpp"
#include "neubot/obj_mesh.hpp"
#include "neubot/propulsion.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace py = pybind11;
using namespace neubot;

namespace {

py::array_t<double> as_array(const std::vector<double>& v, std::vector<py::ssize_t> shape) {
    py::array_t<double> a(shape);
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

}  // namespace

void bind_physics(py::module_& m) {
    // Generated from NEUBOT_PHYSICS_FIELDS; `fields` and `defaults` let Python loop over them.
    py::class_<PhysicsSettings> physics(m, "PhysicsSettings");
    physics.def(py::init<>());
    py::list physics_fields;
    py::dict physics_defaults;
    const PhysicsSettings defaults;
#define NEUBOT_BIND(type, name, value, doc)                    \
    physics.def_readwrite(#name, &PhysicsSettings::name, doc); \
    physics_fields.append(#name);                              \
    physics_defaults[#name] = defaults.name;
    NEUBOT_PHYSICS_FIELDS(NEUBOT_BIND)
#undef NEUBOT_BIND
    physics.attr("fields") = py::tuple(physics_fields);
    physics.attr("defaults") = physics_defaults;

    py::class_<ModuleSpec>(m, "ModuleSpec")
        .def(py::init<>())
        .def_readwrite("position", &ModuleSpec::position)
        .def_readwrite("orientation", &ModuleSpec::orientation)
        .def_readwrite("velocity", &ModuleSpec::velocity)
        .def_readwrite("angular_velocity", &ModuleSpec::angular_velocity)
        .def_readwrite("mass", &ModuleSpec::mass)
        .def_readwrite("side", &ModuleSpec::side)
        .def_readwrite("external_force", &ModuleSpec::external_force)
        .def_readwrite("external_torque", &ModuleSpec::external_torque)
        .def_readwrite("polarity", &ModuleSpec::polarity);

    py::class_<JointSpec>(m, "JointSpec")
        .def(py::init<>())
        .def_readwrite("parent", &JointSpec::parent)
        .def_readwrite("parent_face", &JointSpec::parent_face)
        .def_readwrite("child", &JointSpec::child)
        .def_readwrite("child_face", &JointSpec::child_face)
        .def_readwrite("actuated", &JointSpec::actuated);

    py::class_<SineSpec>(m, "SineSpec")
        .def(py::init<>())
        .def_readwrite("amplitude", &SineSpec::amplitude)
        .def_readwrite("frequency", &SineSpec::frequency)
        .def_readwrite("phase_lag", &SineSpec::phase_lag)
        .def_readwrite("offset", &SineSpec::offset);

    // CpgCoupling is bound with the neural part (bind_neural.cpp).
    py::class_<CpgSpec>(m, "CpgSpec")
        .def(py::init<>())
        .def_readwrite("tau", &CpgSpec::tau)
        .def_readwrite("bias", &CpgSpec::bias)
        .def_readwrite("weights", &CpgSpec::weights)
        .def_readwrite("drive_weights", &CpgSpec::drive_weights)
        .def_readwrite("n_drive", &CpgSpec::n_drive)
        .def_readwrite("motor_left", &CpgSpec::motor_left)
        .def_readwrite("motor_right", &CpgSpec::motor_right)
        .def_readwrite("couplings", &CpgSpec::couplings)
        .def_readwrite("drive", &CpgSpec::drive)
        .def_readwrite("offsets", &CpgSpec::offsets)
        .def_readwrite("gain", &CpgSpec::gain)
        .def_readwrite("dt", &CpgSpec::dt)
        .def_readwrite("seed", &CpgSpec::seed)
        .def_readwrite("feedback", &CpgSpec::feedback)
        .def_readwrite("feedback_normalise", &CpgSpec::feedback_normalise)
        .def_readwrite("drive_min", &CpgSpec::drive_min)
        .def_readwrite("drive_max", &CpgSpec::drive_max);

    py::class_<RotationSpec>(m, "RotationSpec")
        .def(py::init<>())
        .def_readwrite("speed", &RotationSpec::speed)
        .def_readwrite("directions", &RotationSpec::directions);

    py::class_<Command>(m, "Command")
        .def(py::init<>())
        .def_readwrite("t", &Command::t)
        .def_readwrite("kind", &Command::kind)
        .def_readwrite("module", &Command::module)
        .def_readwrite("face", &Command::face)
        .def_readwrite("jet", &Command::jet)
        .def_readwrite("value", &Command::value)
        .def_readwrite("inner", &Command::inner)
        .def_readwrite("outer", &Command::outer);

    py::class_<HomingSpec>(m, "HomingSpec")
        .def(py::init<>())
        .def_readwrite("target", &HomingSpec::target)
        .def_readwrite("position", &HomingSpec::position)
        .def_readwrite("yaw", &HomingSpec::yaw)
        .def_readwrite("target_faces", &HomingSpec::target_faces)
        .def_readwrite("range", &HomingSpec::range)
        .def_readwrite("start", &HomingSpec::start)
        .def_readwrite("offer", &HomingSpec::offer)
        .def_readwrite("kp", &HomingSpec::kp)
        .def_readwrite("kd", &HomingSpec::kd)
        .def_readwrite("kp_yaw", &HomingSpec::kp_yaw)
        .def_readwrite("kd_yaw", &HomingSpec::kd_yaw);

    py::class_<ControllerSpec>(m, "ControllerSpec")
        .def(py::init<>())
        .def_readwrite("kind", &ControllerSpec::kind)
        .def_readwrite("sine", &ControllerSpec::sine)
        .def_readwrite("cpg", &ControllerSpec::cpg)
        .def_readwrite("rotation", &ControllerSpec::rotation)
        .def_readwrite("jet_thrust", &ControllerSpec::jet_thrust)
        .def_readwrite("commands", &ControllerSpec::commands)
        .def_readwrite("base", &ControllerSpec::base)
        .def_readwrite("homing", &ControllerSpec::homing)
        .def_readwrite("parts", &ControllerSpec::parts)
        .def_readwrite("part_modules", &ControllerSpec::part_modules)
        .def_readwrite("part_actuated", &ControllerSpec::part_actuated);

    py::class_<MeshSpec>(m, "MeshSpec")
        .def(py::init<>())
        .def_readwrite("vertices", &MeshSpec::vertices)
        .def_readwrite("triangles", &MeshSpec::triangles);

    py::class_<SensorSpec>(m, "SensorSpec")
        .def(py::init<>())
        .def_readwrite("module", &SensorSpec::module)
        .def_readwrite("face", &SensorSpec::face)
        .def_readwrite("kind", &SensorSpec::kind)
        .def_readwrite("range", &SensorSpec::range)
        .def_readwrite("occlusion", &SensorSpec::occlusion);

    py::class_<LightSpec>(m, "LightSpec")
        .def(py::init<>())
        .def_readwrite("position", &LightSpec::position)
        .def_readwrite("intensity", &LightSpec::intensity)
        .def_readwrite("times", &LightSpec::times)
        .def_readwrite("points", &LightSpec::points);

    py::class_<ObstacleSpec>(m, "ObstacleSpec")
        .def(py::init<>())
        .def_readwrite("position", &ObstacleSpec::position)
        .def_readwrite("size", &ObstacleSpec::size)
        .def_readwrite("orientation", &ObstacleSpec::orientation);

    py::class_<RobotSpec>(m, "RobotSpec")
        .def(py::init<>())
        .def_readwrite("modules", &RobotSpec::modules)
        .def_readwrite("joints", &RobotSpec::joints)
        .def_readwrite("controller", &RobotSpec::controller)
        .def_readwrite("mesh", &RobotSpec::mesh)
        .def_readwrite("sensors", &RobotSpec::sensors);

    py::class_<EpisodeSpec>(m, "EpisodeSpec")
        .def(py::init<>())
        .def_readwrite("robot", &EpisodeSpec::robot)
        .def_readwrite("settings", &EpisodeSpec::settings)
        .def_readwrite("lights", &EpisodeSpec::lights)
        .def_readwrite("obstacles", &EpisodeSpec::obstacles)
        .def_readwrite("duration", &EpisodeSpec::duration)
        .def_readwrite("sample_every", &EpisodeSpec::sample_every);

    py::class_<Event>(m, "Event")
        .def_readonly("t", &Event::t)
        .def_readonly("kind", &Event::kind)
        .def_readonly("joint", &Event::joint)
        .def_readonly("detail", &Event::detail)
        .def_readonly("modules", &Event::modules)
        .def_readonly("faces", &Event::faces)
        .def_readonly("offset", &Event::offset);

    // The arrays are generated from NEUBOT_RECORDED_ARRAYS, each as (samples, *shape of one sample).
    py::class_<EpisodeResult> result(m, "EpisodeResult");
    result.def_readonly("status", &EpisodeResult::status)
        .def_readonly("steps", &EpisodeResult::steps)
        .def_readonly("events", &EpisodeResult::events);
    py::list arrays;
#define NEUBOT_SHAPE(...) __VA_ARGS__
#define NEUBOT_BIND(name, shape, doc)                                                             \
    result.def_property_readonly(                                                                 \
        #name,                                                                                    \
        [](const EpisodeResult& r) {                                                              \
            return as_array(r.name, {static_cast<py::ssize_t>(r.samples()), NEUBOT_SHAPE shape}); \
        },                                                                                        \
        doc);                                                                                     \
    arrays.append(#name);
    NEUBOT_RECORDED_ARRAYS(NEUBOT_BIND)
#undef NEUBOT_BIND
#undef NEUBOT_SHAPE
    result.attr("arrays") = py::tuple(arrays);

    // Ctrl-C: between chunks of steps the C++ side asks Python's signal handlers (with the GIL taken
    // back for that moment); a raised KeyboardInterrupt stops the episodes and is re-raised here.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Interrupted&) {
            if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
        }
    });
    static const KeepGoing python_signals = [] {
        py::gil_scoped_acquire gil;
        return PyErr_CheckSignals() == 0;
    };
    m.def(
        "run_episode", [](const EpisodeSpec& spec) { return run_episode(spec, python_signals); }, py::arg("spec"),
        py::call_guard<py::gil_scoped_release>(), "Run one episode in C++ with the GIL released.");
    m.def(
        "run_episodes",
        [](const std::vector<EpisodeSpec>& specs, int threads) { return run_episodes(specs, threads, python_signals); },
        py::arg("specs"), py::arg("threads"), py::call_guard<py::gil_scoped_release>(),
        "Run independent episodes on C++ threads.");
    py::dict bounds_dict, statuses;
#define NEUBOT_BIND(type, name, key, value, doc) bounds_dict[#key] = bounds::name;
    NEUBOT_BOUNDS(NEUBOT_BIND)
#undef NEUBOT_BIND
    m.attr("BOUNDS") = bounds_dict;
#define NEUBOT_BIND(name, doc) statuses[#name] = doc;
    NEUBOT_STATUSES(NEUBOT_BIND)
#undef NEUBOT_BIND
    m.attr("STATUSES") = statuses;
    // The jets of propulsion.hpp: (position in units of the side, thrust direction) per jet, module frame.
    py::list jets;
    for (int j = 0; j < kJets; ++j) {
        const Eigen::Vector3d p = jet_position(j), d = jet_direction(j);
        jets.append(py::make_tuple(py::make_tuple(p.x(), p.y(), p.z()), py::make_tuple(d.x(), d.y(), d.z())));
    }
    m.attr("JETS") = py::tuple(jets);
    m.def("check_physics", &check_physics, py::arg("settings"),
          "Raise ValueError naming the field if the settings are outside the bounds ODE can take.");
    m.def("find_overlaps", &find_overlaps, py::arg("spec"),
          "Pairs of modules that interpenetrate at placement, docked pairs excepted.");
    m.def("read_obj", &read_obj, py::arg("path"), "Read a Wavefront .obj file into a MeshSpec.");
}
