// Compiled with -ffast-math (see CMakeLists.txt): arithmetic only, no checks relying on NaN or inf.
// exp overflows to +inf for very negative m + b, giving x = 0 as it should. glibc's vector exp is within
// 4 ulp; results are bit-reproducible on one machine (the AVX2 and baseline clones may differ in the last bits).
// The 8-neuron oscillator is the common case: a copy of each loop with a constant trip count lets GCC
// unroll it completely.
#include "neubot/neural/kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace neubot::detail {

namespace {

// Every helper is inlined into the functions cloned for AVX2 below: one left out of line is compiled once,
// for the baseline, and the AVX2 clone calls it. The dense product of a co-evolved robot's 40-neuron CPG
// ran so, in SSE2 with its sums spilled to the stack: 9.5 us a physics step, half an evaluation.
#define NEUBOT_KERNEL inline __attribute__((always_inline))

NEUBOT_KERNEL void sigmoids(const double* __restrict m, const double* __restrict bias, double* __restrict x, int n) {
    for (int i = 0; i < n; ++i) x[i] = 1.0 / (1.0 + std::exp(-(m[i] + bias[i])));
}

typedef double v4 __attribute__((vector_size(32)));

NEUBOT_KERNEL v4 load4(const double* p) {
    v4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// Rows [i0, i0 + 4R) of the dense product, their sums held in R registers across all sources: the plain
// loop below loads and stores every sum once a source, which bounds it by the stores (a 32-neuron CPG
// ran 1.5x slower so). Each row still adds its sources in order, so the sums are the plain loop's, bit
// for bit.
template <int R>
NEUBOT_KERNEL void derivative_rows(const double* __restrict x, const double* __restrict w,
                                   const int* __restrict sources, int n_sources, const double* __restrict input,
                                   const double* __restrict m, const double* __restrict inv_tau, double* __restrict dm,
                                   int n, int i0) {
    v4 acc[R];
    for (int r = 0; r < R; ++r) acc[r] = load4(input + i0 + 4 * r) - load4(m + i0 + 4 * r);
    for (int k = 0; k < n_sources; ++k) {
        const int j = sources[k];
        const double xj = x[j];
        const double* col = w + std::size_t(j) * n + i0;
        for (int r = 0; r < R; ++r) acc[r] += load4(col + 4 * r) * xj;
    }
    for (int r = 0; r < R; ++r) {
        const v4 out = acc[r] * load4(inv_tau + i0 + 4 * r);
        std::memcpy(dm + i0 + 4 * r, &out, sizeof out);
    }
}

NEUBOT_KERNEL void derivatives(const double* __restrict m, const double* __restrict x, const double* __restrict w,
                               const int* __restrict sources, int n_sources, const double* __restrict input,
                               const double* __restrict inv_tau, double* __restrict dm, int n) {
    int i0 = 0;
    for (; i0 + 32 <= n; i0 += 32) derivative_rows<8>(x, w, sources, n_sources, input, m, inv_tau, dm, n, i0);
    for (; i0 + 16 <= n; i0 += 16) derivative_rows<4>(x, w, sources, n_sources, input, m, inv_tau, dm, n, i0);
    for (; i0 + 8 <= n; i0 += 8) derivative_rows<2>(x, w, sources, n_sources, input, m, inv_tau, dm, n, i0);
    for (; i0 + 4 <= n; i0 += 4) derivative_rows<1>(x, w, sources, n_sources, input, m, inv_tau, dm, n, i0);
    if (i0 == n) return;
    // The last n % 4 rows, as a vector sum too: -ffast-math may reorder a scalar loop's sum.
    const int rest = n - i0;
    double start[4] = {0.0, 0.0, 0.0, 0.0}, scale[4] = {0.0, 0.0, 0.0, 0.0};
    for (int l = 0; l < rest; ++l) start[l] = input[i0 + l] - m[i0 + l], scale[l] = inv_tau[i0 + l];
    v4 acc = load4(start);
    for (int k = 0; k < n_sources; ++k) {
        const int j = sources[k];
        double column[4] = {0.0, 0.0, 0.0, 0.0};
        for (int l = 0; l < rest; ++l) column[l] = w[std::size_t(j) * n + i0 + l];
        acc += load4(column) * x[j];
    }
    const v4 out = acc * load4(scale);
    std::memcpy(dm + i0, &out, sizeof(double) * rest);
}

// The 8 x 8 product written with GCC vector types (two 4-wide accumulators): left to itself GCC
// vectorises the unrolled loop with transposes and is several times slower.

NEUBOT_KERNEL void derivatives8(const double* __restrict m, const double* __restrict x, const double* __restrict w,
                                const double* __restrict input, const double* __restrict inv_tau,
                                double* __restrict dm) {
    // Even and odd sources in separate sums: the RK4 stages are one long dependency chain, so halving the
    // chain of additions matters more than the count of operations.
    v4 lo = load4(input) - load4(m), hi = load4(input + 4) - load4(m + 4), lo2 = {}, hi2 = {};
    for (int j = 0; j < 8; j += 2) {
        lo += load4(w + 8 * j) * x[j];
        hi += load4(w + 8 * j + 4) * x[j];
        lo2 += load4(w + 8 * j + 8) * x[j + 1];
        hi2 += load4(w + 8 * j + 12) * x[j + 1];
    }
    lo = (lo + lo2) * load4(inv_tau);
    hi = (hi + hi2) * load4(inv_tau + 4);
    std::memcpy(dm, &lo, sizeof lo);
    std::memcpy(dm + 4, &hi, sizeof hi);
}

}  // namespace

__attribute__((target_clones("avx2", "default"))) void sigmoid_layer(const double* m, const double* bias, double* x,
                                                                     int n) {
    if (n == 8)
        sigmoids(m, bias, x, 8);
    else
        sigmoids(m, bias, x, n);
}

__attribute__((target_clones("avx2", "default"))) void dense_derivative(const double* m, const double* x,
                                                                        const double* w, const int* sources,
                                                                        int n_sources, const double* input,
                                                                        const double* inv_tau, double* dm, int n) {
    if (n == 8)
        derivatives8(m, x, w, input, inv_tau, dm);
    else
        derivatives(m, x, w, sources, n_sources, input, inv_tau, dm, n);
}

SlicedRows SlicedRows::from_rows(const std::vector<int>& row_start, const std::vector<int>& col,
                                 const std::vector<double>& val, int n) {
    SlicedRows out;
    for (int r0 = 0; r0 < n; r0 += 4) {
        int longest = 0;
        for (int r = r0; r < r0 + 4 && r < n; ++r) longest = std::max(longest, row_start[r + 1] - row_start[r]);
        out.start.push_back(static_cast<int>(out.col.size() / 4));
        out.length.push_back(longest);
        for (int k = 0; k < longest; ++k)
            for (int r = r0; r < r0 + 4; ++r) {
                const bool real = r < n && row_start[r] + k < row_start[r + 1];
                out.col.push_back(real ? col[row_start[r] + k] : 0);  // padding: 0 x a rate adds nothing
                out.val.push_back(real ? val[row_start[r] + k] : 0.0);
            }
    }
    return out;
}

__attribute__((target_clones("avx2", "default"))) void sliced_derivative(
    const double* __restrict m, const double* __restrict x, const SlicedRows& rows, const double* __restrict input,
    const double* __restrict inv_tau, double* __restrict dm, int n) {
    const int* col = rows.col.data();
    const double* val = rows.val.data();
    for (std::size_t s = 0; s < rows.start.size(); ++s) {
        const int r0 = static_cast<int>(s) * 4;
        const int rows_here = std::min(4, n - r0);  // the last slice may hold fewer: its padding rows add zeros
        double start[4] = {0.0, 0.0, 0.0, 0.0}, scale[4] = {0.0, 0.0, 0.0, 0.0};
        for (int l = 0; l < rows_here; ++l) start[l] = input[r0 + l] - m[r0 + l], scale[l] = inv_tau[r0 + l];
        // A vector sum for every slice, the last too: -ffast-math may reorder a scalar loop's sum.
        v4 acc = load4(start);
        for (int k = 0; k < rows.length[s]; ++k) {
            const std::size_t e = 4 * std::size_t(rows.start[s] + k);
            const v4 xs = {x[col[e]], x[col[e + 1]], x[col[e + 2]], x[col[e + 3]]};
            acc += load4(val + e) * xs;
        }
        const v4 out = acc * load4(scale);
        std::memcpy(dm + r0, &out, sizeof(double) * rows_here);
    }
}

__attribute__((target_clones("avx2", "default"))) void lanes_derivative(
    const double* __restrict m, const double* __restrict x, const int* __restrict row_start, const int* __restrict col,
    const double* __restrict val, const double* __restrict input, const double* __restrict inv_tau,
    double* __restrict dm, int n, int lanes) {
    // Blocks of 8 lanes keep their sums in registers across the synapses of a row; a tail takes the rest.
    constexpr int B = 8;
    for (int i = 0; i < n; ++i) {
        const std::size_t row = std::size_t(i) * lanes;
        const double it = inv_tau[i];
        int l0 = 0;
        for (; l0 + B <= lanes; l0 += B) {
            double acc[B];
            for (int l = 0; l < B; ++l) acc[l] = input[row + l0 + l] - m[row + l0 + l];
            for (int k = row_start[i]; k < row_start[i + 1]; ++k) {
                const double w = val[k];
                const double* xs = x + std::size_t(col[k]) * lanes + l0;
                for (int l = 0; l < B; ++l) acc[l] += w * xs[l];
            }
            for (int l = 0; l < B; ++l) dm[row + l0 + l] = acc[l] * it;
        }
        for (int l = l0; l < lanes; ++l) {
            double acc = input[row + l] - m[row + l];
            for (int k = row_start[i]; k < row_start[i + 1]; ++k) acc += val[k] * x[std::size_t(col[k]) * lanes + l];
            dm[row + l] = acc * it;
        }
    }
}

}  // namespace neubot::detail
