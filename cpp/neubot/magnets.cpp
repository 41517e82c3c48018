#include "neubot/magnets.hpp"

#include "neubot/faces.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace neubot {

constexpr double kFadeStart = 0.8;  // see ring_force in magnets.hpp

double ring_force(double d, const MagnetParams& p) {
    if (!(d < 2.0 * p.range)) return 0.0;  // the spheres do not intersect
    const double d0 = 2.0 * p.depth;
    if (d < d0) return p.p_magnet * std::max(0.0, (d - kFadeStart * d0) / ((1.0 - kFadeStart) * d0));
    const double r = d0 / d;
    return p.p_magnet * r * r;
}

int ring_pair_sign(int a, int b) {
    if (a == kNeutral || b == kNeutral) return 0;
    return (a == kRepel || b == kRepel) ? -1 : 1;
}

int face_pair_sign(const FacePolarity& a, int fa, const FacePolarity& b, int fb) {
    int sign = 0;
    for (int ring = 0; ring < kRings; ++ring) sign += ring_pair_sign(a[fa * kRings + ring], b[fb * kRings + ring]);
    return sign;
}

Eigen::Vector3d ring_centre(const Module& m, int face, const MagnetParams& p) {
    return m.face_centre_world(face) - p.depth * m.face_normal_world(face);
}

std::vector<std::pair<int, int>> near_pairs(const std::vector<std::unique_ptr<Module>>& modules, double reach) {
    const int n = static_cast<int>(modules.size());
    std::vector<Eigen::Vector3d> x(n);
    double max_side = 0.0;
    for (int i = 0; i < n; ++i) {
        x[i] = modules[i]->state().x;
        max_side = std::max(max_side, modules[i]->side());
    }
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return x[a].x() < x[b].x() || (x[a].x() == x[b].x() && a < b); });
    std::vector<std::pair<int, int>> out;
    const double window = max_side + reach;  // no pair further apart along x can be near
    for (int k = 0; k < n; ++k) {
        const int i = order[k];
        for (int l = k + 1; l < n && x[order[l]].x() - x[i].x() < window; ++l) {
            const int j = order[l];
            const double limit = 0.5 * (modules[i]->side() + modules[j]->side()) + reach;
            if ((x[i] - x[j]).squaredNorm() < limit * limit) out.emplace_back(std::min(i, j), std::max(i, j));
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<DockCandidate> find_docks(const std::vector<std::unique_ptr<Module>>& modules,
                                      const std::vector<FacePolarity>& polarity,
                                      const std::vector<std::pair<int, int>>& pairs, double dock_distance,
                                      double dock_angle) {
    std::vector<DockCandidate> out;
    const double min_opposition = std::cos(dock_angle);
    std::vector<char> taken(modules.size() * kFaces, 0);
    for (const auto& [a, b] : pairs) {
        const Module& ma = *modules[a];
        const Module& mb = *modules[b];
        for (int fa = 0; fa < kFaces; ++fa) {
            if (ma.covered()[fa] || taken[a * kFaces + fa]) continue;
            const Eigen::Vector3d ca = ma.face_centre_world(fa), na = ma.face_normal_world(fa);
            for (int fb = 0; fb < kFaces; ++fb) {
                if (mb.covered()[fb] || taken[b * kFaces + fb]) continue;
                if (face_pair_sign(polarity[a], fa, polarity[b], fb) <= 0) continue;
                if (-na.dot(mb.face_normal_world(fb)) < min_opposition) continue;
                // Faces pressed together interpenetrate (contacts are soft): the gap along the normal
                // may be negative, down to a quarter side; across, the centres must be within the tolerance.
                const Eigen::Vector3d ab = mb.face_centre_world(fb) - ca;
                const double gap = ab.dot(na);
                if (!(gap < dock_distance && gap > -0.25 * std::min(ma.side(), mb.side()))) continue;
                if ((ab - gap * na).norm() >= dock_distance) continue;
                out.push_back(DockCandidate{a, fa, b, fb});
                taken[a * kFaces + fa] = taken[b * kFaces + fb] = 1;
                break;
            }
        }
    }
    return out;
}

double dock_offset(const Module& parent, int parent_face, const Module& child, int child_face) {
    const Eigen::Matrix3d relative = parent.state().R.transpose() * child.state().R;
    const Eigen::Vector3d u = face_normal(child_face), v = -face_normal(parent_face);
    Eigen::Matrix3d turn;
    if (u.dot(v) < -0.5) {  // as robot.py's _turn_face_onto: a half turn about the next frame axis
        const Eigen::Vector3d a = u.cwiseAbs();
        const Eigen::Vector3d axis(a.z(), a.x(), a.y());
        turn = 2.0 * axis * axis.transpose() - Eigen::Matrix3d::Identity();
    } else {
        turn = Eigen::Quaterniond::FromTwoVectors(u, v).toRotationMatrix();
    }
    const Eigen::Matrix3d spin = relative * turn.transpose();  // a turn about the parent face's normal
    const Eigen::Vector3d n = face_normal(parent_face);
    const Eigen::Vector3d t = face_normal((parent_face / 2 + 1) % 3 * 2);  // a tangent of the face
    const Eigen::Vector3d st = spin * t;
    return std::atan2(n.dot(t.cross(st)), t.dot(st));
}

bool apply_magnets(const std::vector<std::unique_ptr<Module>>& modules, const std::vector<FacePolarity>& polarity,
                   const std::vector<std::pair<int, int>>& pairs, const MagnetParams& p) {
    struct Push {
        int module;
        Eigen::Vector3d at, force;
    };
    std::vector<Push> pushes;
    for (const auto& [a, b] : pairs) {
        const Module& ma = *modules[a];
        const Module& mb = *modules[b];
        for (int fa = 0; fa < kFaces; ++fa) {
            if (ma.covered()[fa]) continue;
            const Eigen::Vector3d ca = ring_centre(ma, fa, p);
            for (int fb = 0; fb < kFaces; ++fb) {
                if (mb.covered()[fb]) continue;
                const int sign = face_pair_sign(polarity[a], fa, polarity[b], fb);
                if (sign == 0) continue;
                const Eigen::Vector3d cb = ring_centre(mb, fb, p);
                const Eigen::Vector3d ab = cb - ca;
                const double d = ab.norm();
                const double f = ring_force(d, p);
                if (f == 0.0 || d == 0.0) continue;  // coincident centres: no direction (contacts part them)
                const Eigen::Vector3d on_a = (sign * f / d) * ab;  // towards b when attracting
                if (!on_a.allFinite()) return false;
                pushes.push_back(Push{a, ca, on_a});
                pushes.push_back(Push{b, cb, -on_a});
            }
        }
    }
    for (const Push& q : pushes)
        dBodyAddForceAtPos(modules[q.module]->body(), q.force.x(), q.force.y(), q.force.z(), q.at.x(), q.at.y(),
                           q.at.z());
    return true;
}

}  // namespace neubot
