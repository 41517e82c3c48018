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

thread_local int lcp_errors = 0;

// ODE's messages are warnings it recovers from; the LCP's are counted (take_lcp_errors), none printed.
void count_message(int errnum, const char*, va_list) {
    if (errnum == d_ERR_LCP) ++lcp_errors;
}

void init_ode_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        // ODE's default handlers print and abort(), and ODE aborts anyway when a handler returns: the
        // exception is the only way out (see OdeError).
        dSetErrorHandler(throw_ode);
        dSetDebugHandler(throw_ode);
        dSetMessageHandler(count_message);
    });
}

}  // namespace

int take_lcp_errors() {
    const int n = lcp_errors;
    lcp_errors = 0;
    return n;
}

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
