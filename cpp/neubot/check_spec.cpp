#include "neubot/check_spec.hpp"

#include <Eigen/Geometry>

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

void check_module(int i, const ModuleSpec& m) {
    const std::string where = "module " + std::to_string(i) + ": ";
    if (!(m.side >= kMinSide && m.side <= kMaxSide))
        fail(where + "side must be in [" + num(kMinSide) + ", " + num(kMaxSide) + "] m, got " + num(m.side));
    if (!(m.mass >= kMinMass && m.mass <= kMaxMass))
        fail(where + "mass must be in [" + num(kMinMass) + ", " + num(kMaxMass) + "] kg, got " + num(m.mass));
    for (double x : m.position)
        if (!(std::abs(x) <= kMaxLength)) fail(where + "position must be within " + num(kMaxLength) + " m");
    double q2 = 0;
    for (double x : m.orientation) q2 += x * x;
    if (!(std::abs(std::sqrt(q2) - 1.0) <= 1e-6)) fail(where + "orientation must be a unit quaternion");
    vector_bound(where + "velocity", m.velocity, kMaxSpeed, "m/s");
    vector_bound(where + "angular_velocity", m.angular_velocity, kMaxSpeed, "rad/s");
    vector_bound(where + "external_force", m.external_force, kMaxLoad, "N");
    vector_bound(where + "external_torque", m.external_torque, kMaxLoad, "N m");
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
    for (int i = 0; i < m; ++i) check_module(i, robot.modules[i]);
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
        const auto& js = robot.joints[j];
        const std::string where = "joint " + std::to_string(j) + ": ";
        if (js.parent < 0 || js.parent >= m || js.child < 0 || js.child >= m || js.parent == js.child)
            fail(where + "bad module indices");
        if (js.parent_face < 0 || js.parent_face > 5 || js.child_face < 0 || js.child_face > 5)
            fail(where + "faces are numbered 0 to 5");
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
