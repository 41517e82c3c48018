// The inner loops of the leaky-integrator network (ch. 9.2.1), evaluated four times per RK4 step.
// They live in their own translation unit compiled with -ffast-math (which lets GCC call glibc's
// vectorised exp) and are cloned for AVX2; see kernels.cpp. The sums are written as vector operations,
// which -ffast-math leaves in their order: each row adds its synapses as the compressed rows list them.
#pragma once

#include <vector>

namespace neubot::detail {

// x_i = 1 / (1 + exp(-(m_i + b_i))), i < n.
void sigmoid_layer(const double* m, const double* bias, double* x, int n);

// dm_i = (input_i - m_i + sum_j w[j * n + i] x_j) * inv_tau_i with the weights stored column by column
// (w[j * n + i] = w_ij), so that the inner loop runs over targets i and vectorises. Only the columns
// `sources` (ascending; those with a non-zero weight) are read: in a CPG of the ch. 9.2.3 oscillator half
// the neurons feed none (the motoneurons and the unconnected type-B neurons), and their columns of zeros
// were half the product. Each row adds its sources in order, multiply then add, as the network's
// compressed rows do (bit for bit, zeros adding nothing; test_kernels.cpp), except n == 8, whose own
// kernel reads every column and splits the sums in two.
void dense_derivative(const double* m, const double* x, const double* w_by_column, const int* sources, int n_sources,
                      const double* input, const double* inv_tau, double* dm, int n);

// The compressed rows of a sparse network in slices of 4 rows (SELL-4): slice s holds rows 4s..4s+3, its
// k-th entry the k-th synapse of each (col, val at [4 (start[s] + k) + lane]), shorter rows padded at their
// end with zero weights. Each row still adds its synapses in order, and the padding adds exact zeros, so
// sliced_derivative gives the compressed rows' bits; it runs four rows' chains side by side, where the
// rows one by one paid ~6 ns a synapse an RK4 step in short loops that end in a mispredicted branch.
struct SlicedRows {
    std::vector<int> start, length;  // per slice: its first entry, its entries (its longest row)
    std::vector<int> col;            // 4 per entry
    std::vector<double> val;
    static SlicedRows from_rows(const std::vector<int>& row_start, const std::vector<int>& col,
                                const std::vector<double>& val, int n);
};

// dm_i = (input_i - m_i + sum over row i's synapses of val x_col) * inv_tau_i, from the sliced rows.
void sliced_derivative(const double* m, const double* x, const SlicedRows& rows, const double* input,
                       const double* inv_tau, double* dm, int n);

// The same for `lanes` runs side by side (index i * lanes + l), with the weights as compressed rows
// (row_start, col, val) and inv_tau per neuron: the inner loops run over lanes.
void lanes_derivative(const double* m, const double* x, const int* row_start, const int* col, const double* val,
                      const double* input, const double* inv_tau, double* dm, int n, int lanes);

}  // namespace neubot::detail
