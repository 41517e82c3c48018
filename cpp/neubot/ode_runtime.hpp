// ODE's global initialisation and per-thread data, ODE's error reports, and the lock that Debian's ODE
// needs around trimesh collision.
#pragma once

#include <mutex>
#include <stdexcept>
#include <string>

namespace neubot {

// ODE reported an error or a failed assertion. Debian's libode is built with assertions on, and its
// dError/dDebug call exit()/abort() as soon as the handler returns, so the handler cannot return: it
// throws. That is a last resort (check_spec and the World's guards keep ODE from asserting); a World
// whose ODE call threw is not used again and its ODE objects are not destroyed (see World::release).
struct OdeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Holds ODE's per-thread data for the lifetime of the object (one per worker thread).
// The first construction initialises ODE itself, once per process.
class OdeThreadScope {
public:
    OdeThreadScope();
    ~OdeThreadScope();
    OdeThreadScope(const OdeThreadScope&) = delete;
    OdeThreadScope& operator=(const OdeThreadScope&) = delete;
};

// ODE's dense LCP solver (dWorldStep's Dantzig pivoting) reports a pivot it cannot make ("LCP internal
// error, s <= 0") through ODE's message handler and goes on with a solution that is not the LCP's. The
// reports of this thread since the last call (a World steps on one thread, ODE's threading self-threaded).
int take_lcp_errors();

// Debian's ODE is built without thread-local storage: the trimesh colliders (OPCODE) and their caches are
// process globals. Every creation, collision and destruction of a trimesh holds this lock.
std::mutex& trimesh_mutex();

}  // namespace neubot
