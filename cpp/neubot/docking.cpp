#include "neubot/docking.hpp"

#include <algorithm>

namespace neubot {

std::vector<DockCandidate> Docking::new_docks(const std::vector<std::unique_ptr<Module>>& modules,
                                              const std::vector<FacePolarity>& polarity,
                                              const std::vector<std::pair<int, int>>& pairs,
                                              const PhysicsSettings& settings) const {
    std::vector<DockCandidate> out;
    for (const DockCandidate& c : find_docks(modules, polarity, pairs, settings.dock_distance, settings.dock_angle)) {
        const bool taken = docked(c.a, c.b) || std::any_of(out.begin(), out.end(), [&](const DockCandidate& d) {
                               return (d.a == c.a && d.b == c.b) || (d.a == c.b && d.b == c.a);
                           });
        if (!taken) out.push_back(c);  // one joint per pair of modules
    }
    return out;
}

void Docking::drive_motors(int n_motors) {
    for (int k = 0; k < n_motors; ++k) {
        slot_motor_.push_back(k);
        slot_.push_back(k);
    }
}

std::vector<int> Docking::repelling(const WorldJoints& joints, const std::vector<FacePolarity>& polarity) const {
    std::vector<int> out;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const WorldJoint& joint = joints[j];
        if (joint.broken || !joint.id) continue;  // a rigid group's joint has no ODE joint to release
        const JointSpec& js = joint.spec;
        if (face_pair_sign(polarity[js.parent], js.parent_face, polarity[js.child], js.child_face) < 0)
            out.push_back(static_cast<int>(j));
    }
    return out;
}

bool Docking::link_docked_motor(const WorldJoints& joints, int index, Controller& controller) {
    // After a dock the two are one robot (ch. 3.1). A newcomer on a face that a gone joint held takes
    // that joint's place in the controller (its oscillator: the repair of ch. 3.2); otherwise a
    // controller that can drives the new joint as its last one; otherwise it holds its docking angle.
    const JointSpec& js = joints[index].spec;
    const int motor = joints[index].motor;
    const auto held = [&](const JointSpec& o, int m, int f) {
        return (o.parent == m && o.parent_face == f) || (o.child == m && o.child_face == f);
    };
    for (int j = 0; j < index; ++j) {
        const WorldJoint& gone = joints[j];
        if (!gone.broken || gone.motor < 0 || slot_[gone.motor] < 0) continue;
        if (!held(gone.spec, js.parent, js.parent_face) && !held(gone.spec, js.child, js.child_face)) continue;
        slot_.push_back(slot_[gone.motor]);
        slot_motor_[slot_[gone.motor]] = motor;
        slot_[gone.motor] = -1;
        return false;
    }
    const bool adopted = controller.adopt_joint(js.parent, js.child);
    slot_.push_back(adopted ? static_cast<int>(slot_motor_.size()) : -1);
    if (adopted) slot_motor_.push_back(motor);
    return adopted;
}

}  // namespace neubot
