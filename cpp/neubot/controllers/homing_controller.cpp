#include "neubot/controllers/homing_controller.hpp"

#include "neubot/magnets.hpp"
#include "neubot/module.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace neubot {
namespace {

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

constexpr double kFrontSector = 0.5;  // [rad] about a target face's normal: approach straight from there
constexpr double kRoundStep = 0.8;    // [rad] how far ahead on the circle round the target it aims

// Thrusts for a wanted force (module frame) and yaw moment, from the layout of propulsion.hpp.
std::array<double, kJets> allocate(const Eigen::Vector3d& f, double moment, double side) {
    std::array<double, kJets> t{};
    const double m = moment / (0.5 * side);  // the moment in units of thrust at the jets' lever
    const double p = 0.5 * (f.x() + m), q = 0.5 * (f.x() - m);
    (p > 0 ? t[1] : t[3]) = std::abs(p);  // jets 1 (+x, +yaw) and 3 (-x, -yaw)
    (q > 0 ? t[0] : t[2]) = std::abs(q);  // jets 0 (+x, -yaw) and 2 (-x, +yaw)
    (f.y() > 0 ? t[4] : t[5]) = std::abs(f.y());
    (f.z() > 0 ? t[6] : t[7]) = std::abs(f.z());
    return t;
}

}  // namespace

HomingController::HomingController(const HomingSpec& spec) : spec_(spec) {  // check_spec bounds its fields
    for (int f : spec_.target_faces) allowed_[f] = true;
    if (spec_.target_faces.empty()) allowed_.fill(true);
}

void HomingController::setpoints(const ControllerInput&, std::vector<double>& out) {
    for (double& x : out) x = 0.0;
}

void HomingController::actuate(const ControllerInput& in, Actuators& out) {
    const auto& modules = *in.modules;
    for (std::size_t k = 0; k < out.thrust.size(); ++k) {
        const int self = in.first_module + static_cast<int>(k);
        const Module& me = *modules[self];
        out.thrust[k].fill(0.0);
        const bool docking = spec_.target == HomingTarget::face;  // a module holding a pose keeps its polarities
        if (docking) out.polarity[k].fill(kNeutral);
        if (in.t < spec_.start) continue;
        FacePolarity& polarity = out.polarity[k];
        // Homing, face 0: inner attracts, outer repels; offered, a face: inner attracts, outer neutral.
        // Against an offered face the inner rings pull (+1) and the outer pair is silent: it docks; against
        // another homing face the pull and the push cancel: two newcomers never dock to each other.
        if (docking) {
            polarity[0] = kAttract;
            polarity[1] = kRepel;
        }
        if (docking && me.covered()[0]) {  // docked: part of the structure now, offering a face to the next
            if (spec_.offer >= 0) polarity[spec_.offer * kRings] = kAttract;
            continue;
        }

        const BodyState s = me.state();
        Eigen::Vector3d goal = Eigen::Vector3d(spec_.position[0], spec_.position[1], spec_.position[2]);
        double heading = spec_.yaw;
        if (spec_.target == HomingTarget::face) {
            // The sensor: the nearest suitable free face of another module within range.
            double best = spec_.range;
            int found = -1;
            Eigen::Vector3d centre, normal, body;
            for (int j = 0; j < static_cast<int>(modules.size()); ++j) {
                if (j == self) continue;
                const Module& other = *modules[j];
                for (int f = 0; f < 6; ++f) {
                    if (!allowed_[f] || other.covered()[f]) continue;
                    if (face_pair_sign(out.polarity[k], 0, (*in.polarity)[j], f) <= 0) continue;
                    const Eigen::Vector3d n = other.face_normal_world(f);
                    if (std::abs(n.z()) > 0.5) continue;  // an upright module cannot present face 0 to it
                    const Eigen::Vector3d c = other.face_centre_world(f);
                    const double d = (c - s.x).norm();
                    if (d < best) {
                        best = d;
                        found = j;
                        centre = c;
                        body = other.state().x;
                        normal = Eigen::Vector3d(n.x(), n.y(), 0).normalized();
                    }
                }
            }
            if (found < 0) continue;                                           // nothing in sight: wait
            const Eigen::Vector3d docked = centre + 0.5 * me.side() * normal;  // its centre once docked
            heading = std::atan2(-normal.y(), -normal.x());
            // Where it is, seen from the target's module: the angle from the face's normal.
            const Eigen::Vector3d u(s.x.x() - body.x(), s.x.y() - body.y(), 0);
            const double bearing = std::atan2(normal.cross(u).z(), normal.dot(u));
            if (std::abs(bearing) > kFrontSector) {
                // Not in front of the face: go round its module on a circle of three sides, towards the front.
                const double step = bearing - std::copysign(std::min(std::abs(bearing), kRoundStep), bearing);
                const Eigen::Vector3d dir = Eigen::AngleAxisd(step, Eigen::Vector3d::UnitZ()) * normal;
                goal = body + 3.0 * me.side() * dir;
                goal.z() = docked.z();
            } else {
                // In front: a stand-off that shrinks with the lateral and heading errors, so it arrives straight.
                const Eigen::Vector3d off = s.x - docked;
                const Eigen::Vector3d lateral = off - off.dot(normal) * normal;
                const double yaw_error = std::abs(wrap(heading - std::atan2(s.R(1, 0), s.R(0, 0))));
                const double standoff = std::min(3.0 * lateral.norm() + 2.0 * me.side() * yaw_error, 3.0 * me.side());
                goal = docked + standoff * normal;
            }
        }
        const Eigen::Vector3d force_world = spec_.kp * (goal - s.x) - spec_.kd * s.v;
        const double yaw = std::atan2(s.R(1, 0), s.R(0, 0));
        const double moment = spec_.kp_yaw * wrap(heading - yaw) - spec_.kd_yaw * s.w.z();
        const double c = std::cos(yaw), sn = std::sin(yaw);
        const Eigen::Vector3d force_body(c * force_world.x() + sn * force_world.y(),
                                         -sn * force_world.x() + c * force_world.y(), force_world.z());
        out.thrust[k] = allocate(force_body, moment, me.side());
    }
}

}  // namespace neubot
