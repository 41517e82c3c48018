#include "neubot/mesh_overlap.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace neubot {
namespace {

constexpr double kShrink = 1e-3;
constexpr double kPi = 3.14159265358979323846;

using Points = std::vector<Eigen::Vector3d>;

// The mesh's vertices placed in the world, scaled by (1 - shrink) about the module's centre.
Points place(const MeshSpec& mesh, const Placement& p, double shrink) {
    Points out(mesh.vertices.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const Eigen::Vector3d local(mesh.vertices[3 * i], mesh.vertices[3 * i + 1], mesh.vertices[3 * i + 2]);
        out[i] = p.centre + p.rotation * (local * p.side * (1 - shrink));
    }
    return out;
}

// Generalised winding number of a closed mesh about q (Van Oosterom and Strackee's solid angle per
// triangle): +-1 inside (by the winding), 0 outside.
bool inside(const Eigen::Vector3d& q, const Points& v, const std::vector<int>& tri) {
    double solid = 0;
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
        const Eigen::Vector3d a = v[tri[t]] - q, b = v[tri[t + 1]] - q, c = v[tri[t + 2]] - q;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double num = a.dot(b.cross(c));
        const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        solid += 2 * std::atan2(num, den);
    }
    return std::abs(solid) > 2 * kPi;  // |winding| > 1/2
}

// Whether segment pq crosses triangle abc strictly inside both (Moller-Trumbore).
bool crosses(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const Eigen::Vector3d& c) {
    const Eigen::Vector3d d = q - p, e1 = b - a, e2 = c - a;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) return false;  // parallel: a touching face, not a crossing
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    if (!(u > 0 && u < 1)) return false;
    const Eigen::Vector3d k = s.cross(e1);
    const double w = d.dot(k) / det;
    if (!(w > 0 && u + w < 1)) return false;
    const double t = e2.dot(k) / det;
    return t > 0 && t < 1;
}

// Whether the points and edges of `probe` (shrunk by 2e) enter `solid` (shrunk by e).
bool enters(const MeshSpec& mesh, const Placement& probe, const Placement& solid) {
    const Points pv = place(mesh, probe, 2 * kShrink), sv = place(mesh, solid, kShrink);
    const std::vector<int>& tri = mesh.triangles;
    if (inside(probe.centre, sv, tri) && inside(probe.centre, pv, tri)) return true;
    for (const auto& p : pv)
        if (inside(p, sv, tri)) return true;
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d &p = pv[tri[t + k]], &q = pv[tri[t + (k + 1) % 3]];
            for (std::size_t u = 0; u + 2 < tri.size(); u += 3)
                if (crosses(p, q, sv[tri[u]], sv[tri[u + 1]], sv[tri[u + 2]])) return true;
        }
    return false;
}

}  // namespace

bool meshes_overlap(const MeshSpec& mesh, const Placement& a, const Placement& b) {
    return enters(mesh, a, b) || enters(mesh, b, a);
}

}  // namespace neubot
