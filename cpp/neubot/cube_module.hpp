// The Neubot cube module (ch. 6.2): a solid cube of uniform density with six docking faces.
// Its collision shape is three intersecting boxes, each as long as the side along one axis and
// box_ratio * side across, so that edges are notched and docked neighbours can turn; or, when a mesh
// is given, an ODE trimesh of that shape (scaled by the side).
#pragma once

#include "neubot/module.hpp"

namespace neubot {

class CubeModule final : public Module {
public:
    CubeModule(dWorldID world, dSpaceID space, const ModuleSpec& spec, double box_ratio,
               dTriMeshDataID mesh);
    Wrench environment_wrench(const WaterParams& water) const override;
};

}  // namespace neubot
