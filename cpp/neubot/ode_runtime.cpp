#include "neubot/ode_runtime.hpp"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace neubot {
namespace {

[[noreturn]] void throw_ode(int errnum, const char* msg, va_list ap) {
    char text[512];
    std::vsnprintf(text, sizeof text, msg, ap);
    throw OdeError("ODE error " + std::to_string(errnum) + ": " + text);
}

void silent_message(int, const char*, va_list) {}

void init_ode_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        // ODE's default handlers print and abort(), and ODE aborts anyway when a handler returns: the
        // exception is the only way out (see OdeError).
        dSetErrorHandler(throw_ode);
        dSetDebugHandler(throw_ode);
        dSetMessageHandler(silent_message);
    });
}

}  // namespace

OdeThreadScope::OdeThreadScope() {
    init_ode_once();
    dAllocateODEDataForThread(dAllocateMaskAll);
}

OdeThreadScope::~OdeThreadScope() { dCleanupODEAllDataForThread(); }

std::mutex& trimesh_mutex() {
    static std::mutex m;
    return m;
}

}  // namespace neubot
