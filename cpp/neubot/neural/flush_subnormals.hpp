// A neuron without input decays towards m = 0 and reaches subnormal numbers after a few hundred seconds;
// x86 computes with those ~100x slower. Integration flushes them to zero and restores the caller's mode.
#pragma once

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace neubot::detail {

class FlushSubnormals {
public:
#if defined(__SSE2__)
    FlushSubnormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040); }  // FTZ | DAZ
    ~FlushSubnormals() { _mm_setcsr(saved_); }
    FlushSubnormals(const FlushSubnormals&) = delete;
    FlushSubnormals& operator=(const FlushSubnormals&) = delete;

private:
    unsigned saved_;
#endif
};

}  // namespace neubot::detail
