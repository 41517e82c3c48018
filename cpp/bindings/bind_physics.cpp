// Bindings of the physics: the spec structs field by field (generated from the lists of neubot/fields.hpp,
// each class with `fields`, `defaults` and `bounds` for Python to validate with), episodes with the GIL
// released, results as NumPy arrays. Conversions only.
#include "bindings/named_caster.hpp"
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

const char* check_name(Check c) {
    static const char* const names[] = {"closed", "above", "norm", "unit", "any"};
    return names[static_cast<int>(c)];
}

// name -> doc of each value of E, in order.
template <class E>
py::dict names_of() {
    py::dict d;
    for (std::size_t k = 0; k < enum_count<E>(); ++k) d[EnumTraits<E>::kNames[k]] = EnumTraits<E>::kDocs[k];
    return d;
}

}  // namespace

// The class of Struct from its field list: each field an attribute (read-only for results), and the
// class attributes fields (the names in order), defaults and bounds {name: (check, lo, hi)}.
#define NEUBOT_BIND_FIELD(type, name, value, check, lo, hi, doc) \
    if (readonly)                                                \
        cls.def_readonly(#name, &Bound::name, doc);              \
    else                                                         \
        cls.def_readwrite(#name, &Bound::name, doc);             \
    fields.append(#name);                                        \
    defaults[#name] = defaults_of.name;                          \
    field_bounds[#name] = py::make_tuple(check_name(Check::check), double(lo), double(hi));
#define NEUBOT_BIND_STRUCT(Struct, LIST, result) \
    {                                            \
        using namespace bounds;                  \
        using Bound = Struct;                    \
        const bool readonly = result;            \
        py::class_<Struct> cls(m, #Struct);      \
        if (!readonly) cls.def(py::init<>());    \
        py::list fields;                         \
        py::dict defaults, field_bounds;         \
        const Struct defaults_of{};              \
        LIST(NEUBOT_BIND_FIELD)                  \
        cls.attr("fields") = py::tuple(fields);  \
        cls.attr("defaults") = defaults;         \
        cls.attr("bounds") = field_bounds;       \
    }

void bind_physics(py::module_& m) {
    // In the order they nest (a default is a bound object). CpgCoupling is bound with the neural part.
    NEUBOT_BIND_STRUCT(PhysicsSettings, NEUBOT_PHYSICS_FIELDS, false)
    NEUBOT_BIND_STRUCT(ModuleSpec, NEUBOT_MODULE_FIELDS, false)
    NEUBOT_BIND_STRUCT(JointSpec, NEUBOT_JOINT_FIELDS, false)
    NEUBOT_BIND_STRUCT(SineSpec, NEUBOT_SINE_FIELDS, false)
    NEUBOT_BIND_STRUCT(CpgSpec, NEUBOT_CPG_FIELDS, false)
    NEUBOT_BIND_STRUCT(RotationSpec, NEUBOT_ROTATION_FIELDS, false)
    NEUBOT_BIND_STRUCT(Command, NEUBOT_COMMAND_FIELDS, false)
    NEUBOT_BIND_STRUCT(HomingSpec, NEUBOT_HOMING_FIELDS, false)
    NEUBOT_BIND_STRUCT(ControllerSpec, NEUBOT_CONTROLLER_FIELDS, false)
    NEUBOT_BIND_STRUCT(MeshSpec, NEUBOT_MESH_FIELDS, false)
    NEUBOT_BIND_STRUCT(SensorSpec, NEUBOT_SENSOR_FIELDS, false)
    NEUBOT_BIND_STRUCT(RobotSpec, NEUBOT_ROBOT_FIELDS, false)
    NEUBOT_BIND_STRUCT(LightSpec, NEUBOT_LIGHT_FIELDS, false)
    NEUBOT_BIND_STRUCT(ObstacleSpec, NEUBOT_OBSTACLE_FIELDS, false)
    NEUBOT_BIND_STRUCT(EpisodeSpec, NEUBOT_EPISODE_FIELDS, false)
    NEUBOT_BIND_STRUCT(Event, NEUBOT_EVENT_FIELDS, true)
#undef NEUBOT_BIND_STRUCT
#undef NEUBOT_BIND_FIELD

    // The arrays are generated from NEUBOT_RECORDED_ARRAYS, each as (samples, *shape of one sample).
    py::class_<EpisodeResult> result(m, "EpisodeResult");
    result.def_readonly("status", &EpisodeResult::status)
        .def_readonly("steps", &EpisodeResult::steps)
        .def_readonly("tree_steps", &EpisodeResult::tree_steps, "of the steps, those the tree solver took")
        .def_readonly("lcp_errors", &EpisodeResult::lcp_errors,
                      "of the steps, those whose contacts ODE's dense LCP solver could not solve (a failed pivot)")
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
    py::dict bounds_dict;
#define NEUBOT_BIND(type, name, key, value, doc) bounds_dict[#key] = bounds::name;
    NEUBOT_BOUNDS(NEUBOT_BIND)
#undef NEUBOT_BIND
    m.attr("BOUNDS") = bounds_dict;
    // The names Python spells each enum's values with (fields.hpp), name -> doc.
    m.attr("STATUSES") = names_of<Status>();
    m.attr("EVENT_KINDS") = names_of<EventKind>();
    m.attr("CONTROLLER_KINDS") = names_of<ControllerKind>();
    m.attr("COMMAND_KINDS") = names_of<CommandKind>();
    m.attr("SENSOR_KINDS") = names_of<SensorKind>();
    m.attr("MOTOR_READINGS") = names_of<MotorReading>();
    m.attr("JOINT_BREAKS") = names_of<JointBreak>();
    m.attr("ROTATION_DRIVES") = names_of<RotationDrive>();
    m.attr("SOLVERS") = names_of<Solver>();
    m.attr("HOMING_TARGETS") = names_of<HomingTarget>();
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
