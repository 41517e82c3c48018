// A lone module steering itself on its eight jets (ch. 3.1.2), with no Python in the loop.
//
// "pose": to a position and heading. "face": its sensor (the electro-sensor of ch. 3.1.2 reduced to
// geometry) gives the pose of the nearest free face of another module within `range` that is
// horizontal, in `target_faces`, and whose magnets would attract its own face 0; the module aims its
// face 0 (its front: jets 0 and 1 push it forward) at that face. Outside a sector of 0.5 rad in front of
// the face it goes round the face's module on a circle of three sides; in front it holds a stand-off
// that shrinks as its lateral and heading errors do, so that it arrives straight; the magnets pull it in
// over the last centimetres and the World docks the faces. Once its face 0 is docked it stops its jets:
// it is part of the structure. (No other obstacle is avoided.)
//
// Control: a PD law on the position, F = kp (p* - x) - kd v, and on the heading, M = kp_yaw e - kd_yaw w_z,
// turned into the module frame (it is ballasted upright: only yaw matters) and given to the jets of
// propulsion.hpp: surge and yaw to the pairs 0-3 (each jet contributes +-1 to both, so the two
// diagonal pairs split (F_x, 2 M / s) exactly), sway to 4/5, heave to 6/7; the World clamps each thrust.
// Polarity is how a structure chooses its recruits ("selective self-assembly", ch. 3.1.1), with the two
// rings: while homing, its face 0's inner ring attracts and its outer ring repels (against another
// homing module the two cancel); once docked, its face `offer` gets an attracting inner ring and a
// neutral outer one, and becomes a target for the next module; every other face, and every face before
// `start`, is neutral, so idle modules are no one's target. ("pose" leaves polarities as they are.)
// Every module of its part is steered alike and on its own.
#pragma once

#include "neubot/controllers/controller.hpp"

namespace neubot {

class HomingController final : public Controller {
public:
    // The spec within the bounds of check_spec (faces 0-5, finite gains).
    explicit HomingController(const HomingSpec& spec);
    void setpoints(const ControllerInput&, std::vector<double>& out) override;
    void actuate(const ControllerInput& in, Actuators& out) override;
    bool actuates() const override { return true; }

private:
    HomingSpec spec_;
    std::array<bool, 6> allowed_{};
};

}  // namespace neubot
