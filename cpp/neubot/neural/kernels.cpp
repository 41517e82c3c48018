// Compiled with -ffast-math (see CMakeLists.txt): arithmetic only, no checks relying on NaN or inf.
// exp overflows to +inf for very negative m + b, giving x = 0 as it should. glibc's vector exp is within
// 4 ulp; results are bit-reproducible on one machine (the AVX2 and baseline clones may differ in the last bits).
#include "neubot/neural/kernels.hpp"

#include <cmath>

namespace neubot::detail {

__attribute__((target_clones("avx2", "default")))
void sigmoid_layer(const double* __restrict m, const double* __restrict bias, double* __restrict x, int n) {
    for (int i = 0; i < n; ++i) x[i] = 1.0 / (1.0 + std::exp(-(m[i] + bias[i])));
}

__attribute__((target_clones("avx2", "default")))
void dense_derivative(const double* __restrict m, const double* __restrict x, const double* __restrict w,
                      const double* __restrict input, const double* __restrict inv_tau, double* __restrict dm,
                      int n) {
    for (int i = 0; i < n; ++i) dm[i] = input[i] - m[i];
    for (int j = 0; j < n; ++j) {
        const double xj = x[j];
        const double* col = w + j * n;
        for (int i = 0; i < n; ++i) dm[i] += col[i] * xj;
    }
    for (int i = 0; i < n; ++i) dm[i] *= inv_tau[i];
}

}  // namespace neubot::detail
