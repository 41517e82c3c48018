// Magnetic faces and docking (thesis ch. 6.4, the ring design of Fig. 6.2 right).
//
// Each face carries an inner and an outer ring of magnets. Each ring is modelled, as in the thesis, by a
// sphere "representing the limit beyond which the effect of a magnet pair is neglected": its centre lies
// on the face's axis, `magnet_depth` behind the face (where the rings sit inside the shell), its radius
// is `magnet_range`. When the spheres of two rings of different modules intersect (centres closer than
// 2 magnet_range), the rings pull or push along the line between their centres, on both modules, at the
// sphere centres (so a pull also turns the faces towards each other). A ring meets the ring of the same
// kind on the facing face (inner with inner, outer with outer: the articulated rings of Fig. 3.2 face
// each other when two modules dock).
//
// The law. The thesis writes F = C1 C2 / (mu d^2) with C = p_magnet = 9 N and mu = mu_0 = 4 pi 1e-7 N/A^2,
// which is 6.4e7 / d^2 N: 6.4e11 N at 1 cm, not physical (the units do not close either). We keep its
// shape, the inverse square, and its 9 N per magnet, with a reference distance: d_0 = 2 magnet_depth is
// the distance between the centres of two rings whose faces touch, and a ring pair there feels p_magnet:
//
//     F(d) = p_magnet (d_0 / d)^2                         for d_0 <= d < 2 magnet_range (0 beyond),
//     F(d) = p_magnet max(0, (d - 0.8 d_0) / (0.2 d_0))   for d < d_0.
//
// The bound: p_magnet, Table A.4's "maximum force of the magnet", is the most a pair feels. Closer than
// touching is interpenetration: the pull is then taken by the contact, and the force fades to zero
// over the first 2 mm (at the defaults), because the thesis's soft contacts (CFM 0.15, ERP 0.2: a spring
// of ERP / (CFM dt) = 180 N/m) would otherwise let two pulling ring pairs (18 N) press one module a
// centimetre into the other, and docking would freeze that overlap. Stability at dt = 0.0075 s: the
// stiffest part is the fade, dF/dd = p_magnet / (0.2 d_0) = 4500 N/m per ring pair (above d_0 it is at
// most 2 p_magnet / d_0 = 1800 N/m); two pairs on two 1 kg modules (reduced mass 0.5 kg) oscillate at
// sqrt(9000 / 0.5) = 134 rad/s, and 134 dt = 1.0 is under 2, the limit of ODE's semi-implicit Euler for
// an explicit spring.
// At the cut-off (d = 0.1 m at the defaults) a pair feels 1% of p_magnet: the thesis's neglected tail.
//
// Polarity (ch. 3.1.2): each ring attracts, is neutral or repels. A pair of rings attracts when both
// attract, feels nothing when either is neutral, and repels when either repels (one module switching to
// repel is how the thesis undocks). So a face whose inner ring attracts and outer ring repels is neutral
// overall: the design's neutral setting. Faces held in a joint are out of the magnet field (ch. 6.4:
// "we remove the magnetic spheres of the concerning faces").
#pragma once

#include "neubot/module.hpp"
#include "neubot/spec.hpp"

#include <Eigen/Core>

#include <memory>
#include <utility>
#include <vector>

namespace neubot {

struct MagnetParams {
    double p_magnet = 9.0;  // [N] per ring pair at touching distance
    double depth = 0.005;   // ring centres behind their face [m]; d_0 = 2 depth
    double range = 0.05;    // sphere radius [m]
    explicit MagnetParams(const PhysicsSettings& s)
        : p_magnet(s.p_magnet), depth(s.magnet_depth), range(s.magnet_range) {}
    MagnetParams() = default;
};

// The law above: magnitude of the force between two rings whose sphere centres are d apart [N].
double ring_force(double d, const MagnetParams& p);

// +1 (attract), 0 or -1 (repel) for a pair of rings of these polarities.
int ring_pair_sign(int a, int b);
// Sum over the two rings of face fa of `a` facing face fb of `b`: -2 .. 2 (positive pulls).
int face_pair_sign(const FacePolarity& a, int fa, const FacePolarity& b, int fb);

// World position of the centre of face f's ring spheres.
Eigen::Vector3d ring_centre(const Module& m, int face, const MagnetParams& p);

// The broad phase: pairs (i < j) of modules whose centres are closer than (side_i + side_j) / 2 + reach,
// found by sorting the centres along x and sweeping (cost ~ N log N plus the pairs found, not N^2).
// Deterministic: ties are broken by index, and the pairs come sorted.
std::vector<std::pair<int, int>> near_pairs(const std::vector<std::unique_ptr<Module>>& modules, double reach);

// A face pair close and aligned enough to dock.
struct DockCandidate {
    int a, face_a, b, face_b;
};

// The uncovered face pairs of `pairs` whose centres are within `dock_distance` (across the normal, and
// along it unless the faces interpenetrate, as magnets pressing on soft contacts make them), normals opposite within
// `dock_angle` (any turn about the normal), and magnets attracting; each face in at most one candidate.
std::vector<DockCandidate> find_docks(const std::vector<std::unique_ptr<Module>>& modules,
                                      const std::vector<FacePolarity>& polarity,
                                      const std::vector<std::pair<int, int>>& pairs, double dock_distance,
                                      double dock_angle);

// The turn of `child` about the normal of the parent's face, in the convention of Robot.attach(offset=):
// the child's orientation is the parent's, turned so that child_face looks back at parent_face (the
// shortest rotation, or a half turn about a fixed frame axis), then by the offset about the normal.
// In (-pi, pi]; for faces that are not exactly opposite, the nearest such turn.
double dock_offset(const Module& parent, int parent_face, const Module& child, int child_face);

// Adds the magnet forces between the uncovered faces of each pair to the modules' bodies (at the ring
// centres). Returns false, adding nothing, if a force is not finite.
bool apply_magnets(const std::vector<std::unique_ptr<Module>>& modules, const std::vector<FacePolarity>& polarity,
                   const std::vector<std::pair<int, int>>& pairs, const MagnetParams& p);

}  // namespace neubot
