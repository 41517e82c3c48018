#include "neubot/check_spec.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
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

// lo <= x <= hi, finite unless hi is infinite (an infinite friction or break limit means "never").
void in_range(const char* field, double x, double lo, double hi) {
    if (!(x >= lo && x <= hi) || (std::isinf(x) && !std::isinf(hi)))
        fail(std::string("Settings.") + field + " must be in [" + num(lo) + ", " + num(hi) + "], got " + num(x));
}

bool polarity_ok(int p) { return p == kAttract || p == kNeutral || p == kRepel; }

void vector_bound(const std::string& where, const Vec3& v, double bound, const char* unit) {
    double norm2 = 0;
    for (double x : v) {
        if (!std::isfinite(x)) fail(where + " must be finite");
        norm2 += x * x;
    }
    if (std::sqrt(norm2) > bound) fail(where + " must be at most " + num(bound) + " " + unit + " in size");
}

Eigen::Vector3d corner(const MeshSpec& mesh, int t, int k) {
    const double* v = &mesh.vertices[3 * static_cast<std::size_t>(mesh.triangles[3 * static_cast<std::size_t>(t) + k])];
    return {v[0], v[1], v[2]};
}

// Twice the area, along the normal given by the winding.
Eigen::Vector3d triangle_normal(const MeshSpec& mesh, int t) {
    const Eigen::Vector3d a = corner(mesh, t, 0);
    return (corner(mesh, t, 1) - a).cross(corner(mesh, t, 2) - a);
}

void check_point(const std::string& where, const Vec3& p) {
    for (double x : p)
        if (!(std::abs(x) <= kMaxLength)) fail(where + " must be finite and within " + num(kMaxLength) + " m");
}

void check_unit(const std::string& where, const Quat& q) {
    double q2 = 0;
    for (double x : q) q2 += x * x;
    if (!(std::abs(std::sqrt(q2) - 1.0) <= 1e-6)) fail(where + " must be a unit quaternion");
}

void check_module(int i, const ModuleSpec& m) {
    const std::string where = "module " + std::to_string(i) + ": ";
    if (!(m.side >= kMinSide && m.side <= kMaxSide))
        fail(where + "side must be in [" + num(kMinSide) + ", " + num(kMaxSide) + "] m, got " + num(m.side));
    if (!(m.mass >= kMinMass && m.mass <= kMaxMass))
        fail(where + "mass must be in [" + num(kMinMass) + ", " + num(kMaxMass) + "] kg, got " + num(m.mass));
    for (double x : m.position)
        if (!(std::abs(x) <= kMaxLength)) fail(where + "position must be within " + num(kMaxLength) + " m");
    check_unit(where + "orientation", m.orientation);
    vector_bound(where + "velocity", m.velocity, kMaxSpeed, "m/s");
    vector_bound(where + "angular_velocity", m.angular_velocity, kMaxSpeed, "rad/s");
    vector_bound(where + "external_force", m.external_force, kMaxLoad, "N");
    vector_bound(where + "external_torque", m.external_torque, kMaxLoad, "N m");
    for (int k = 0; k < 6 * kRings; ++k)
        if (!polarity_ok(m.polarity[k]))
            fail(where + "face " + std::to_string(k / kRings) + ": the " + (k % kRings ? "outer" : "inner") +
                 " ring's polarity must be 1 (attract), 0 (neutral) or -1 (repel), got " +
                 std::to_string(m.polarity[k]));
}

// The schedule controller's commands: indices within the robot, values within the bounds.
void check_command(std::size_t k, const Command& c, int n_modules, const std::string& part) {
    const std::string where = part + "schedule command " + std::to_string(k) + " (t = " + num(c.t) + " s): ";
    if (!std::isfinite(c.t)) fail(where + "the time must be finite");
    if (c.kind != "thrust" && c.kind != "polarity" && c.kind != "release" && c.kind != "drive")
        fail(where + "unknown kind '" + c.kind + "' (thrust, polarity, release or drive)");
    if (c.kind == "drive") {
        if (!(std::abs(c.value) <= kMaxGain)) fail(where + "drive must be within +-" + num(kMaxGain));
        return;
    }
    if (c.module < 0 || c.module >= n_modules)
        fail(where + "module " + std::to_string(c.module) + " does not exist (" + std::to_string(n_modules) +
             " modules)");
    const std::string at = "module " + std::to_string(c.module);
    if (c.kind == "thrust") {
        if (c.jet < -1 || c.jet >= kJets)
            fail(where + at + ": jet " + std::to_string(c.jet) + " does not exist (0 to 7)");
        if (!(c.value >= 0 && c.value <= kMaxLoad))
            fail(where + at + ": thrust must be in [0, " + num(kMaxLoad) + "] N");
        return;
    }
    if (c.face < 0 || c.face > 5) fail(where + at + ": face " + std::to_string(c.face) + " does not exist (0 to 5)");
    if (c.kind == "polarity" && !(polarity_ok(c.inner) && polarity_ok(c.outer)))
        fail(where + at + ", face " + std::to_string(c.face) + ": polarities must be 1, 0 or -1");
}

void check_feedback(const CpgSpec& c, std::size_t n_sensors, const std::string& part) {
    if (c.feedback.empty()) return;
    if (c.feedback.size() != c.drive.size() * n_sensors)
        fail(part + "controller feedback: " + std::to_string(c.feedback.size()) + " gains for " +
             std::to_string(c.drive.size()) + " drive levels x " + std::to_string(n_sensors) + " sensors");
    for (double g : c.feedback)
        if (!(std::abs(g) <= kMaxFeedbackGain))
            fail(part + "controller feedback: gains must be finite and at most " + num(kMaxFeedbackGain) + " in size");
    for (double d : c.drive)
        if (!(std::abs(d) <= kMaxFeedbackGain)) fail(part + "controller drive levels must be finite");
    if (!(std::isfinite(c.drive_min) && std::isfinite(c.drive_max) && c.drive_min <= c.drive_max))
        fail(part + "controller feedback: drive_min <= drive_max must be finite, got [" + num(c.drive_min) + ", " +
             num(c.drive_max) + "]");
}

// What only the robot can tell: the modules a schedule names, how a scene's parts share the modules, and
// the feedback gains against the sensors a controller sees (those on modules first .. first + n_modules).
void check_controller(const ControllerSpec& c, int first, int n_modules, const std::vector<SensorSpec>& sensors,
                      const std::string& part) {
    if (c.kind == "schedule")
        for (std::size_t k = 0; k < c.commands.size(); ++k) check_command(k, c.commands[k], n_modules, part);
    if (c.kind != "scene") {
        const auto seen = std::count_if(sensors.begin(), sensors.end(), [&](const SensorSpec& s) {
            return s.module >= first && s.module < first + n_modules;
        });
        return check_feedback(c.cpg, static_cast<std::size_t>(seen), part);
    }
    long total = 0;
    for (int n : c.part_modules) total += n;
    if (total != n_modules || c.part_modules.size() != c.parts.size())
        fail("scene: the parts hold " + std::to_string(total) + " modules, the world " + std::to_string(n_modules));
    for (std::size_t p = 0; p < c.parts.size(); ++p) {
        check_controller(c.parts[p], first, c.part_modules[p], sensors, "scene part " + std::to_string(p) + ": ");
        first += c.part_modules[p];
    }
}

void check_sensor(std::size_t k, const SensorSpec& s, const RobotSpec& robot) {
    const std::string where = "sensor " + std::to_string(k) + " (module " + std::to_string(s.module) + ", face " +
                              std::to_string(s.face) + "): ";
    if (s.module < 0 || s.module >= static_cast<int>(robot.modules.size())) fail(where + "no such module");
    if (s.face < 0 || s.face > 5) fail(where + "faces are numbered 0 to 5");
    if (s.kind != "light" && s.kind != "proximity")
        fail(where + "kind must be \"light\" or \"proximity\", got \"" + s.kind + "\"");
    if (!(s.range > 0 && s.range <= kMaxLength)) fail(where + "range must be in (0, " + num(kMaxLength) + "] m");
}

void check_light(std::size_t k, const LightSpec& l) {
    const std::string where = "light " + std::to_string(k) + ": ";
    check_point(where + "position", l.position);
    if (!(l.intensity >= 0 && l.intensity <= kMaxIntensity))
        fail(where + "intensity must be in [0, " + num(kMaxIntensity) + "], got " + num(l.intensity));
    if (l.times.size() != l.points.size())
        fail(where + "the path needs one time per point (" + std::to_string(l.times.size()) + " times, " +
             std::to_string(l.points.size()) + " points)");
    for (std::size_t i = 0; i < l.times.size(); ++i) {
        if (!std::isfinite(l.times[i]) || (i > 0 && !(l.times[i] > l.times[i - 1])))
            fail(where + "the path's times must be finite and increasing");
        check_point(where + "path point " + std::to_string(i), l.points[i]);
    }
}

}  // namespace

void check_physics(const PhysicsSettings& s) {
    const double inf = INFINITY;
    in_range("dt", s.dt, kMinDt, kMaxDt);
    in_range("g", s.g, 0, kMaxCoefficient);
    in_range("rho", s.rho, 0, kMaxCoefficient);
    in_range("c_d", s.c_d, 0, kMaxCoefficient);
    in_range("c_t", s.c_t, 0, kMaxCoefficient);
    in_range("module_mu", s.module_mu, 0, inf);
    in_range("module_bounce", s.module_bounce, 0, 1);
    in_range("module_cfm", s.module_cfm, 0, kMaxCoefficient);
    in_range("module_erp", s.module_erp, 0, 1);
    in_range("joint_force_limit", s.joint_force_limit, 0, inf);
    in_range("world_cfm", s.world_cfm, 0, kMaxCoefficient);
    in_range("world_erp", s.world_erp, 0, 1);
    // The gains act only as products with force (C of ch. 6.6): bound the products, then each factor.
    for (auto [name, gain] : {std::pair{"kp", s.kp}, {"ki", s.ki}, {"kd", s.kd}}) {
        in_range(name, gain, 0, kMaxGain);
        if (!(s.force * gain <= kMaxGain))
            fail(std::string("Settings.") + name + ": force * " + name + " = " + num(s.force * gain) +
                 " must be at most " + num(kMaxGain));
    }
    in_range("force", s.force, 0, kMaxGain);
    in_range("seabed_z", s.seabed_z, -kMaxLength, kMaxLength);
    in_range("surface_z", s.surface_z, -kMaxLength, kMaxLength);
    in_range("max_angular_speed", s.max_angular_speed, 1e-9, kMaxCoefficient);
    in_range("guard_interval", s.guard_interval, 1e-9, kMaxLength);
    if (!(s.box_ratio > 0 && s.box_ratio <= 1)) fail("Settings.box_ratio must be in (0, 1], got " + num(s.box_ratio));
    // Magnets and jets add to a module's load: bounded so that the sum stays near kMaxLoad.
    in_range("p_magnet", s.p_magnet, 0, kMaxCoefficient);
    in_range("magnet_depth", s.magnet_depth, kMinSide * 1e-3, kMaxSide);  // d_0 = 2 depth > 0
    in_range("magnet_range", s.magnet_range, 0, kMaxSide);
    in_range("dock_distance", s.dock_distance, 0, kMaxSide);
    in_range("dock_angle", s.dock_angle, 0, M_PI);
    in_range("jet_max_thrust", s.jet_max_thrust, 0, kMaxLoad / kJets);
    in_range("ballast", s.ballast, 0, kMaxSide);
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
        check_module(i, robot.modules[i]);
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
        if (js.parent_face < 0 || js.parent_face > 5 || js.child_face < 0 || js.child_face > 5)
            fail(where + "faces are numbered 0 to 5");
    }
    for (std::size_t k = 0; k < robot.sensors.size(); ++k) check_sensor(k, robot.sensors[k], robot);
    check_controller(robot.controller, 0, m, robot.sensors, "");
    for (std::size_t k = 0; k < spec.lights.size(); ++k) check_light(k, spec.lights[k]);
    for (std::size_t k = 0; k < spec.obstacles.size(); ++k) {
        const ObstacleSpec& o = spec.obstacles[k];
        const std::string where = "obstacle " + std::to_string(k) + ": ";
        check_point(where + "position", o.position);
        for (double x : o.size)
            if (!(x > 0 && x <= kMaxLength)) fail(where + "size must be in (0, " + num(kMaxLength) + "] m per axis");
        check_unit(where + "orientation", o.orientation);
    }
    if (!robot.mesh.empty() || !robot.mesh.vertices.empty()) {
        int t;
        const std::string problem = mesh_problem(robot.mesh, &t);
        if (!problem.empty())
            fail("mesh" + (t >= 0 ? " triangle " + std::to_string(t) : std::string()) + ": " + problem);
    }
}

bool is_status(const std::string& status) {
#define NEUBOT_IS(name, doc) \
    if (status == #name) return true;
    NEUBOT_STATUSES(NEUBOT_IS)
#undef NEUBOT_IS
    return false;
}

long episode_steps(const EpisodeSpec& spec) { return std::lround(spec.duration / spec.settings.dt); }

}  // namespace neubot
