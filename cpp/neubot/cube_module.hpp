// The Neubot cube module (ch. 6.2): a solid cube of uniform density with six docking faces.
// Its collision shape is three intersecting boxes, each as long as the side along one axis and
// box_ratio * side across, so that the edges are notched; or, when a mesh is given, an ODE trimesh of
// that shape (scaled by the side). The default ratio 0.7 (just under 1/sqrt 2) keeps each box's cross-
// section inside the circle of radius side/2: a module turning about a face normal then sweeps no
// further than its own side, and diagonal neighbours in a chain, which share an edge at placement, do
// not grind against each other (at 0.8 they touch at every step, which costs contacts and speed).
#pragma once

#include "neubot/module.hpp"

namespace neubot {

class CubeModule final : public Module {
public:
    CubeModule(dWorldID world, dSpaceID space, const ModuleSpec& spec, double box_ratio, dTriMeshDataID mesh);
    Wrench environment_wrench(const WaterParams& water) const override;
};

}  // namespace neubot
