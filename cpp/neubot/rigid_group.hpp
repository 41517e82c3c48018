// Rigid groups: modules joined by rigid (not actuated) joints move as one ODE body.
//
// The thesis's solid modules (ch. 11.4, the fourth set of runs) hold modules fixed to each other. An ODE
// fixed joint does that with six constraint rows each, and dWorldStep's dense solve costs about the cube
// of the rows: a 15-module robot with half its joints rigid paid for 84 rows instead of 42. One body with
// the combined mass and inertia and all the modules' collision geoms costs no rows at all. Water still acts
// per module face (each module adds its own wrench at its own centre: Module::add_wrench). Such a body
// has no internal force to measure, so its joints cannot break (Settings.merge_rigid = False keeps the
// breakable fixed joints of ch. 6.4).
#pragma once

#include "neubot/module.hpp"
#include "neubot/spec.hpp"

#include <ode/ode.h>

#include <memory>
#include <vector>

namespace neubot {

// For each module, the lowest-numbered module of its rigid group (itself when it has no rigid joint).
std::vector<int> rigid_groups(int n_modules, const std::vector<JointSpec>& joints);

// One body for the modules of each group of two or more, placed at the group's centre of mass, turned as
// its first module, with the sum of the modules' masses and inertias and their mass-weighted initial
// velocities; each module then joins it (Module::join). The bodies belong to the world.
void merge_rigid_groups(dWorldID world, const std::vector<int>& group,
                        const std::vector<std::unique_ptr<Module>>& modules);

}  // namespace neubot
