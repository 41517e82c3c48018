// Whether two modules with the same trimesh shape interpenetrate at placement (thesis 11.3, "stacked").
//
// ODE's trimesh-trimesh collider (OPCODE) is no judge of this: it finds no contact between coincident
// meshes (coplanar triangles do not cross) and reports deep contacts between faces that only touch. So
// the probe is exact geometry instead. With e = 1e-3 (the boxes' depth tolerance, in units of the side),
// A's copy shrunk by 2e about its centre is tested against B's copy shrunk by e (and the other way round):
// they overlap if an edge of one properly crosses a triangle of the other, or a vertex or the centre of
// one lies inside the other (winding number). Faces that only touch are then apart by about e, and two
// modules at one point overlap. The mesh must be closed (check_spec.hpp's mesh_problem).
#pragma once

#include "neubot/spec.hpp"

#include <Eigen/Core>

namespace neubot {

struct Placement {
    Eigen::Vector3d centre;
    Eigen::Matrix3d rotation;  // module frame -> world
    double side;               // the mesh is in units of the side
};

bool meshes_overlap(const MeshSpec& mesh, const Placement& a, const Placement& b);

}  // namespace neubot
