// The two inner loops of the leaky-integrator network (ch. 9.2.1), evaluated four times per RK4 step.
// They live in their own translation unit compiled with -ffast-math (which lets GCC call glibc's
// vectorised exp and reorder the sums) and are cloned for AVX2; see kernels.cpp.
#pragma once

namespace neubot::detail {

// x_i = 1 / (1 + exp(-(m_i + b_i))), i < n.
void sigmoid_layer(const double* m, const double* bias, double* x, int n);

// dm_i = (input_i - m_i + sum_j w[j * n + i] x_j) * inv_tau_i with the weights stored column by column
// (w[j * n + i] = w_ij), so that the inner loop runs over targets i and vectorises. Each row adds its
// sources in order, multiply then add, as the network's compressed rows do (bit for bit, zeros adding
// nothing; test_kernels.cpp), except n == 8, whose own kernel splits the sums in two.
void dense_derivative(const double* m, const double* x, const double* w_by_column, const double* input,
                      const double* inv_tau, double* dm, int n);

// The same for `lanes` runs side by side (index i * lanes + l), with the weights as compressed rows
// (row_start, col, val) and inv_tau per neuron: the inner loops run over lanes.
void lanes_derivative(const double* m, const double* x, const int* row_start, const int* col, const double* val,
                      const double* input, const double* inv_tau, double* dm, int n, int lanes);

}  // namespace neubot::detail
