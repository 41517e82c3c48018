// Which module a collision geom belongs to: each module's geoms and space carry its index + 1 as ODE
// geom data; 0 (no data) marks the environment (the seabed and obstacles).
#pragma once

#include <ode/ode.h>

#include <cstdint>

namespace neubot {

inline void* module_tag(int module) { return reinterpret_cast<void*>(static_cast<std::intptr_t>(module + 1)); }

// The module of g, or -1 for the environment.
inline int module_of(dGeomID g) { return static_cast<int>(reinterpret_cast<std::intptr_t>(dGeomGetData(g))) - 1; }

}  // namespace neubot
