// The docking life cycle of ch. 6.4 and 3.1, apart from the ODE work the World does for it: which pairs
// of modules are docked, the joints whose faces repel (released), the step a dock latches, and the place
// a docked joint's motor takes among the motors the controller drives.
#pragma once

#include "neubot/controllers/controller.hpp"
#include "neubot/joint_frames.hpp"
#include "neubot/magnets.hpp"
#include "neubot/spec.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

namespace neubot {

// A joint of the World: the spec's, then one per dock.
struct WorldJoint {
    JointSpec spec;
    dJointID id = nullptr;  // none for a rigid joint inside a merged group (rigid_group.hpp)
    dJointFeedback feedback{};
    int motor = -1;       // index into the World's motors, or -1 for a rigid joint
    bool broken = false;  // broken or undocked: the ODE joint is gone
    JointFrames frames;   // where it holds its bodies, for the tree step
};
// A deque: ODE keeps pointers to each joint's feedback as joints are added.
using WorldJoints = std::deque<WorldJoint>;

constexpr double kLatchTime = 0.0075;  // [s]: Table A.4's dt
// The steps a latch lasts at time step dt: at least one, kLatchTime's worth.
inline long latch_steps_for(double dt) { return std::max(1L, std::lround(kLatchTime / dt)); }

class Docking {
public:
    Docking() = default;
    // latch_steps: how many steps after a dock the latch's impulse lasts (latch_steps_for).
    Docking(int n_modules, long latch_steps)
        : n_modules_(n_modules), docked_(static_cast<std::size_t>(n_modules) * n_modules), latch_steps_(latch_steps) {}
    // The controller drives motors 0 .. n_motors - 1 (the spec's joints'), in that order.
    void drive_motors(int n_motors);

    bool docked(int a, int b) const { return docked_[a * n_modules_ + b] != 0; }
    void set_docked(int a, int b, bool on) { docked_[a * n_modules_ + b] = docked_[b * n_modules_ + a] = on ? 1 : 0; }

    // Ch. 6.4: "when two modules are close enough to each other, and the alignment is correct, we create
    // an ODE joint between them and we remove the magnetic spheres of the concerning faces": the face
    // pairs among the near `pairs` to dock now (magnets.hpp's find_docks), one per pair of modules not docked.
    std::vector<DockCandidate> new_docks(const std::vector<std::unique_ptr<Module>>& modules,
                                         const std::vector<FacePolarity>& polarity,
                                         const std::vector<std::pair<int, int>>& pairs,
                                         const PhysicsSettings& settings) const;

    // Ch. 6.4: "the decoupling is done by changing the polarity of the rings of one module so that the
    // magnet forces become repulsive, and we destroy the ODE joint": the joints to release, in order.
    // Whether magnets push the modules apart afterwards depends on Settings.magnets; the joint goes either way.
    std::vector<int> repelling(const WorldJoints& joints, const std::vector<FacePolarity>& polarity) const;

    // The step of a dock latches the pair: it stops their approach (and any misalignment within the
    // docking tolerance) at once, an impulse through every joint of the structure that is not a load. The
    // impulse is spread over the steps of kLatchTime (one step at Table A.4's dt), so that it does not
    // break joints at a small dt: at dt 1e-5 a latch over one step broke its joint, which docked again
    // and broke again, 20,000 times in 0.1 s.
    void docked_at(long step) { last_dock_step_ = step; }
    bool latching(long step) const { return step > last_dock_step_ && step <= last_dock_step_ + latch_steps_; }

    // The motors the controller drives, in its order; slot(motor) is a motor's place there, or -1.
    const std::vector<int>& slot_motors() const { return slot_motor_; }
    int slot(int motor) const { return slot_[motor]; }
    // Gives the motor of joint `index`, just docked, its place (or none): true if that is a new slot at
    // the end, which the controller's setpoints grow by.
    bool link_docked_motor(const WorldJoints& joints, int index, Controller& controller);

private:
    int n_modules_ = 0;
    std::vector<char> docked_;  // n_modules x n_modules
    long last_dock_step_ = -2;
    long latch_steps_ = 1;
    std::vector<int> slot_motor_, slot_;
};

}  // namespace neubot
