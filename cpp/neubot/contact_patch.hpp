// Fewer contact points between two modules, the same patch (PhysicsSettings::module_contacts).
//
// A module collides as three crossed boxes (ch. 6.2), and ODE gives up to 4 points for each pair of boxes:
// two modules pressed together make up to 36 contact joints, each three rows of the dense solve, whose cost
// grows with the cube of the rows (docs/coevolution.md: evolved robots folded on themselves spend
// 76-81 % of their episodes in ODE, nearly all of it in that solve). Most of those points are redundant:
// they lie on one or two patches. This keeps the deepest point and then, greedily, the point farthest from
// those already kept (farthest-point sampling), so the kept points span the patch as the full set does.
// Soft contacts (ODE's CFM) act as springs in parallel, so the patch's stiffness would fall with the
// count: each kept point's CFM is scaled by kept / found, which keeps the patch's compliance (n springs of
// compliance c, or k of c k / n).
#pragma once

#include <ode/ode.h>

#include <vector>

namespace neubot {

// Reorders `contacts` so that its first `keep` entries are the ones to make joints of, and returns how
// many to keep (min(keep, size)). Deterministic: ties go to the earlier contact. keep >= 1.
int spread_contacts(std::vector<dContact>& contacts, int keep);

}  // namespace neubot
