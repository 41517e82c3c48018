#include "neubot/check_spec.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace neubot {
namespace {

using namespace bounds;

std::string num(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

// The checks of fields.hpp's `check` column, on one number.
bool within(Check check, double x, double lo, double hi) {
    if (check == Check::above) return x > lo && x <= hi && std::isfinite(x);
    return x >= lo && x <= hi && (!std::isinf(x) || std::isinf(hi));  // closed
}

std::string bounds_text(Check check, double lo, double hi) {
    if (lo == -kHuge && hi == kHuge) return "finite";
    const std::string op = check == Check::above ? " > " : " >= ";
    if (hi == kHuge) return "finite and" + op + num(lo);
    return std::string("in ") + (check == Check::above ? "(" : "[") + num(lo) + ", " + num(hi) + "]";
}

// " m" for a doc "... [m] ...": the unit a message gives a bound in (the first bracket of its doc).
std::string unit_of(std::string_view doc) {
    const auto open = doc.find('['), close = doc.find(']');
    return open < close && close != std::string_view::npos ? " " + std::string(doc.substr(open + 1, close - open - 1))
                                                           : "";
}

// Numbers, and arrays and lists of them (of each element): what a bound applies to.
template <class T>
struct Bounded : std::is_arithmetic<T> {};
template <class T, std::size_t N>
struct Bounded<std::array<T, N>> : Bounded<T> {};
template <class T>
struct Bounded<std::vector<T>> : Bounded<T> {};

// Whether every number in x is within; else *bad is the first that is not.
template <class T>
bool all_within(const T& x, Check check, double lo, double hi, double* bad) {
    if constexpr (std::is_arithmetic_v<T>) {
        *bad = static_cast<double>(x);
        return within(check, *bad, lo, hi);
    } else {
        for (const auto& e : x)
            if (!all_within(e, check, lo, hi, bad)) return false;
        return true;
    }
}

// One field against the bounds of its line in fields.hpp; `where` names the struct ("module 3: ").
template <class E>
void check_field(const std::string& where, const char* field, const Named<E>& x, Check, double, double, const char*) {
    if (!x.valid()) fail(where + field + " must be " + enum_names<E>());
}

template <class T>
void check_field(const std::string& where, const char* field, const T& x, Check check, double lo, double hi,
                 const char* doc) {
    if constexpr (Bounded<T>::value) {
        double bad = 0;
        if (check == Check::closed || check == Check::above) {
            // Worded only to fail: "must be in [0, 1], got 2 m".
            const auto must = [&] {
                return " must be " + bounds_text(check, lo, hi) + ", got " + num(bad) + unit_of(doc);
            };
            if constexpr (std::is_arithmetic_v<T>) {
                if (!all_within(x, check, lo, hi, &bad)) fail(where + field + must());
            } else {
                for (std::size_t k = 0; k < x.size(); ++k)
                    if (!all_within(x[k], check, lo, hi, &bad))
                        fail(where + field + "[" + std::to_string(k) + "]" + must());
            }
        } else if constexpr (std::is_same_v<T, Vec3>) {
            if (check == Check::norm) {
                if (!all_within(x, Check::closed, -kHuge, kHuge, &bad)) fail(where + field + " must be finite");
                if (std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) > hi)
                    fail(where + field + " must be at most " + num(hi) + unit_of(doc) + " in size");
            }
        } else if constexpr (std::is_same_v<T, Quat>) {
            if (check == Check::unit) {
                double q2 = 0;
                for (double c : x) q2 += c * c;
                if (!(std::abs(std::sqrt(q2) - 1.0) <= 1e-6)) fail(where + field + " must be a unit quaternion");
            }
        }
    }
}

// check_fields(where, s): every field of s against its bounds, generated from its list.
#define NEUBOT_CHECK_FIELD(type, name, value, check, lo, hi, doc) \
    check_field(where, #name, s.name, Check::check, lo, hi, doc);
#define NEUBOT_FIELD_CHECKS(Struct, LIST) \
    void check_fields(const std::string& where, const Struct& s) { LIST(NEUBOT_CHECK_FIELD) }
NEUBOT_FIELD_CHECKS(ModuleSpec, NEUBOT_MODULE_FIELDS)
NEUBOT_FIELD_CHECKS(JointSpec, NEUBOT_JOINT_FIELDS)
NEUBOT_FIELD_CHECKS(SineSpec, NEUBOT_SINE_FIELDS)
NEUBOT_FIELD_CHECKS(CpgSpec, NEUBOT_CPG_FIELDS)
NEUBOT_FIELD_CHECKS(RotationSpec, NEUBOT_ROTATION_FIELDS)
NEUBOT_FIELD_CHECKS(Command, NEUBOT_COMMAND_FIELDS)
NEUBOT_FIELD_CHECKS(HomingSpec, NEUBOT_HOMING_FIELDS)
NEUBOT_FIELD_CHECKS(ControllerSpec, NEUBOT_CONTROLLER_FIELDS)
NEUBOT_FIELD_CHECKS(SensorSpec, NEUBOT_SENSOR_FIELDS)
NEUBOT_FIELD_CHECKS(LightSpec, NEUBOT_LIGHT_FIELDS)
NEUBOT_FIELD_CHECKS(ObstacleSpec, NEUBOT_OBSTACLE_FIELDS)
NEUBOT_FIELD_CHECKS(PhysicsSettings, NEUBOT_PHYSICS_FIELDS)
#undef NEUBOT_FIELD_CHECKS
#undef NEUBOT_CHECK_FIELD

Eigen::Vector3d corner(const MeshSpec& mesh, int t, int k) {
    const double* v = &mesh.vertices[3 * static_cast<std::size_t>(mesh.triangles[3 * static_cast<std::size_t>(t) + k])];
    return {v[0], v[1], v[2]};
}

// Twice the area, along the normal given by the winding.
Eigen::Vector3d triangle_normal(const MeshSpec& mesh, int t) {
    const Eigen::Vector3d a = corner(mesh, t, 0);
    return (corner(mesh, t, 1) - a).cross(corner(mesh, t, 2) - a);
}

// The schedule controller's commands: indices within the robot, values within the bounds of their kind.
void check_command(std::size_t k, const Command& c, int n_modules, const std::string& part) {
    const std::string where = part + "schedule command " + std::to_string(k) + " (t = " + num(c.t) + " s): ";
    check_fields(where, c);
    if (c.kind == CommandKind::drive) {
        if (!(std::abs(c.value) <= kMaxGain)) fail(where + "drive must be within +-" + num(kMaxGain));
        return;
    }
    if (c.module < 0 || c.module >= n_modules)
        fail(where + "module " + std::to_string(c.module) + " does not exist (" + std::to_string(n_modules) +
             " modules)");
    const std::string at = "module " + std::to_string(c.module);
    if (c.kind == CommandKind::thrust) {
        if (!(c.value >= 0 && c.value <= kMaxLoad))
            fail(where + at + ": thrust must be in [0, " + num(kMaxLoad) + "] N");
        return;
    }
    if (c.face < 0 || c.face > 5) fail(where + at + ": face " + std::to_string(c.face) + " does not exist (0 to 5)");
}

void check_feedback(const CpgSpec& c, std::size_t n_sensors, const std::string& part) {
    if (c.feedback.empty()) return;
    if (c.feedback.size() != c.drive.size() * n_sensors)
        fail(part + "controller feedback: " + std::to_string(c.feedback.size()) + " gains for " +
             std::to_string(c.drive.size()) + " drive levels x " + std::to_string(n_sensors) + " sensors");
    for (double d : c.drive)
        if (!(std::abs(d) <= kMaxFeedbackGain)) fail(part + "controller drive levels must be finite");
    if (!(c.drive_min <= c.drive_max))
        fail(part + "controller feedback: drive_min must be at most drive_max, got [" + num(c.drive_min) + ", " +
             num(c.drive_max) + "]");
}

bool drives_joints(ControllerKind k) {
    return k == ControllerKind::none || k == ControllerKind::sine || k == ControllerKind::cpg ||
           k == ControllerKind::rotation;
}

// Each field of the controller's specs, then what only the robot can tell: the modules a schedule names,
// how a scene's parts share the modules, and the feedback gains against the sensors a controller sees
// (those on modules first .. first + n_modules).
void check_controller(const ControllerSpec& c, int first, int n_modules, const std::vector<SensorSpec>& sensors,
                      const std::string& part) {
    const std::string where = part + "controller: ";
    check_fields(where, c);
    check_fields(where + "sine.", c.sine);
    check_fields(where + "cpg.", c.cpg);
    check_fields(where + "rotation.", c.rotation);
    check_fields(where + "homing.", c.homing);
    if (c.homing.offer == 0) fail(where + "homing.offer must be 1 to 5 (face 0 docks), or -1 for none");
    if (c.kind == ControllerKind::jet && c.jet_thrust.size() != static_cast<std::size_t>(kJets))
        fail(where + "jet_thrust: " + std::to_string(c.jet_thrust.size()) + " thrusts for " + std::to_string(kJets) +
             " jets");
    if (c.kind == ControllerKind::schedule) {
        if (!drives_joints(c.base))
            fail(where + "schedule: the base controller must be none, sine, cpg or rotation, not '" + c.base.name() +
                 "'");
        for (std::size_t k = 0; k < c.commands.size(); ++k) check_command(k, c.commands[k], n_modules, part);
        if (!std::is_sorted(c.commands.begin(), c.commands.end(),
                            [](const Command& a, const Command& b) { return a.t < b.t; }))
            fail(where + "schedule: the commands must be sorted by time");
    }
    if (c.kind != ControllerKind::scene) {
        const auto seen = std::count_if(sensors.begin(), sensors.end(), [&](const SensorSpec& s) {
            return s.module >= first && s.module < first + n_modules;
        });
        return check_feedback(c.cpg, static_cast<std::size_t>(seen), part);
    }
    long total = 0;
    for (int n : c.part_modules) total += n;
    if (total != n_modules || c.part_modules.size() != c.parts.size())
        fail("scene: the parts hold " + std::to_string(total) + " modules, the world " + std::to_string(n_modules));
    if (c.part_actuated.size() != c.parts.size()) fail("scene: one module count and one joint count per part");
    for (std::size_t p = 0; p < c.parts.size(); ++p) {
        if (c.parts[p].kind == ControllerKind::scene) fail("scene: a part cannot be a scene");
        if (c.part_modules[p] < 1 || c.part_actuated[p] < 0)
            fail("scene: part " + std::to_string(p) + " has no module");
        check_controller(c.parts[p], first, c.part_modules[p], sensors, "scene part " + std::to_string(p) + ": ");
        first += c.part_modules[p];
    }
}

void check_sensor(std::size_t k, const SensorSpec& s, const RobotSpec& robot) {
    const std::string where = "sensor " + std::to_string(k) + " (module " + std::to_string(s.module) + ", face " +
                              std::to_string(s.face) + "): ";
    if (s.module < 0 || s.module >= static_cast<int>(robot.modules.size())) fail(where + "no such module");
    check_fields(where, s);
}

void check_light(std::size_t k, const LightSpec& l) {
    const std::string where = "light " + std::to_string(k) + ": ";
    check_fields(where, l);
    if (l.times.size() != l.points.size())
        fail(where + "the path needs one time per point (" + std::to_string(l.times.size()) + " times, " +
             std::to_string(l.points.size()) + " points)");
    for (std::size_t i = 1; i < l.times.size(); ++i)
        if (!(l.times[i] > l.times[i - 1])) fail(where + "the path's times must be increasing");
}

}  // namespace

void check_physics(const PhysicsSettings& s) {
    check_fields("Settings.", s);
    // The gains act only as products with force (C of ch. 6.6): each factor is bounded, and the products.
    for (auto [name, gain] : {std::pair{"kp", s.kp}, {"ki", s.ki}, {"kd", s.kd}})
        if (!(s.force * gain <= kMaxGain))
            fail(std::string("Settings.") + name + ": force * " + name + " = " + num(s.force * gain) +
                 " must be at most " + num(kMaxGain));
}

std::string mesh_problem(const MeshSpec& mesh, int* triangle) {
    *triangle = -1;
    if (mesh.vertices.size() % 3 != 0 || mesh.triangles.size() % 3 != 0)
        return "vertex and triangle arrays must come in triples";
    const long nv = static_cast<long>(mesh.vertices.size() / 3);
    const int nt = static_cast<int>(mesh.triangles.size() / 3);
    for (double x : mesh.vertices)
        if (!(std::abs(x) <= kMaxMeshExtent))
            return "a vertex lies outside [-" + num(kMaxMeshExtent) + ", " + num(kMaxMeshExtent) +
                   "] (the mesh is in units of the module's side: a unit cube spans -0.5 to 0.5)";
    if (nt < kMinMeshTriangles)
        return std::to_string(nt) + " triangle(s): a closed collision mesh needs at least " +
               std::to_string(kMinMeshTriangles);
    std::map<std::pair<int, int>, int> directed;  // edge (a, b) of a triangle, as wound -> triangle
    for (int t = 0; t < nt; ++t) {
        *triangle = t;
        const int* c = &mesh.triangles[3 * static_cast<std::size_t>(t)];
        for (int k = 0; k < 3; ++k)
            if (c[k] < 0 || c[k] >= nv) return "triangle index out of range";
        if (triangle_normal(mesh, t).norm() < 1e-9) return "a triangle has no area";
        for (int k = 0; k < 3; ++k)
            if (!directed.emplace(std::pair{c[k], c[(k + 1) % 3]}, t).second)
                return "an edge is used twice in the same direction (faces overlap or are wound inconsistently)";
    }
    for (const auto& [edge, t] : directed)
        if (!directed.count({edge.second, edge.first})) {
            *triangle = t;
            return "the mesh is not closed: edge " + std::to_string(edge.first + 1) + "-" +
                   std::to_string(edge.second + 1) + " belongs to one triangle only";
        }
    *triangle = -1;
    const double volume = signed_volume(mesh);
    if (!(std::abs(volume) >= kMinMeshVolume))
        return "the mesh encloses a volume of " + num(std::abs(volume)) + " side^3, below " + num(kMinMeshVolume);
    // ODE's trimesh collider needs outward normals (counter-clockwise seen from outside).
    if (volume < 0) return "the faces are wound inward (clockwise seen from outside)";
    return "";
}

double signed_volume(const MeshSpec& mesh) {
    double volume6 = 0;  // the divergence theorem: sum over triangles of a . (b - a) x (c - a)
    for (int t = 0; t < static_cast<int>(mesh.triangles.size() / 3); ++t)
        volume6 += corner(mesh, t, 0).dot(triangle_normal(mesh, t));
    return volume6 / 6;
}

void check_spec(const EpisodeSpec& spec) {
    check_physics(spec.settings);
    const double dt = spec.settings.dt;
    if (!(spec.duration >= 0 && spec.duration / dt <= kMaxSteps))
        fail("duration must be in [0, " + num(kMaxSteps) + " dt] (at most " + num(kMaxSteps) + " steps), got " +
             num(spec.duration) + " s at dt = " + num(dt) + " s");
    if (spec.duration > 0 && episode_steps(spec) == 0)
        fail("duration " + num(spec.duration) + " s is shorter than half a step (dt = " + num(dt) + " s)");
    // Samples are taken at steps (the step nearest each multiple of sample_every): no finer than dt.
    if (!(spec.sample_every >= dt * (1 - 1e-9)) || !std::isfinite(spec.sample_every))
        fail("sample_every must be finite and at least dt = " + num(dt) + " s, got " + num(spec.sample_every));
    if (!(spec.duration / spec.sample_every <= kMaxSamples))
        fail("duration / sample_every must be at most " + num(kMaxSamples) + " samples");
    const auto& robot = spec.robot;
    const int m = static_cast<int>(robot.modules.size());
    if (m == 0) fail("the robot has no module");
    for (int i = 0; i < m; ++i) {
        check_fields("module " + std::to_string(i) + ": ", robot.modules[i]);
        // The ballast's couple, at most h m g, is a torque like the external one.
        const double couple = spec.settings.ballast * robot.modules[i].mass * spec.settings.g;
        if (!(couple <= kMaxLoad))
            fail("module " + std::to_string(i) + ": ballast * mass * g = " + num(couple) + " N m must be at most " +
                 num(kMaxLoad));
    }
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        const auto& js = robot.joints[j];
        const std::string where = "joint " + std::to_string(j) + ": ";
        if (js.parent < 0 || js.parent >= m || js.child < 0 || js.child >= m || js.parent == js.child)
            fail(where + "bad module indices");
        check_fields(where, js);
    }
    for (std::size_t k = 0; k < robot.sensors.size(); ++k) check_sensor(k, robot.sensors[k], robot);
    check_controller(robot.controller, 0, m, robot.sensors, "");
    for (std::size_t k = 0; k < spec.lights.size(); ++k) check_light(k, spec.lights[k]);
    for (std::size_t k = 0; k < spec.obstacles.size(); ++k)
        check_fields("obstacle " + std::to_string(k) + ": ", spec.obstacles[k]);
    if (!robot.mesh.empty() || !robot.mesh.vertices.empty()) {
        int t;
        const std::string problem = mesh_problem(robot.mesh, &t);
        if (!problem.empty())
            fail("mesh" + (t >= 0 ? " triangle " + std::to_string(t) : std::string()) + ": " + problem);
    }
}

bool is_status(std::string_view status) {
    for (const char* name : EnumTraits<Status>::kNames)
        if (status == name) return true;
    return false;
}

long episode_steps(const EpisodeSpec& spec) { return std::lround(spec.duration / spec.settings.dt); }

}  // namespace neubot
