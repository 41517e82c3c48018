// ODE's global initialisation and per-thread data, and ODE's error reports turned into exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace neubot {

// Thrown where ODE would otherwise call abort(): Debian's libode is built with assertions on.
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

}  // namespace neubot
