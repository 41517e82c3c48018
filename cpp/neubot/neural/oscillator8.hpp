// The symmetric 8-neuron oscillator of thesis ch. 9.2.3 (Fig. 9.1) and its 43-gene encoding.
//
// Neurons, in this order: M_l A_l B_l C_l M_r A_r B_r C_r (M = motoneuron); drive inputs BS_l, BS_r.
// Genes (43), for each type T in A, B, C (11 genes each):
//   tau_T [ms, 20..500], bias_T [-10..10], sign_T [-1..1: >= 0 excitatory, < 0 inhibitory],
//   w(T -> same-side M, A, B, C) [0..10], w(T -> other-side M, A, B, C) [0..10]
// then tau_M [ms], bias_M, then the drive weights BS -> same-side M, A, B, C and BS -> other-side M, A, B, C.
// Left-right symmetry: the right side mirrors the left, so each gene gives two synapses. The sign of a type
// multiplies all its outgoing weights (Dale's principle); M has no outgoing connections.
#pragma once

#include <array>

#include "neubot/neural/leaky_network.hpp"

namespace neubot::oscillator8 {

constexpr int kNeurons = 8;
constexpr int kGenes = 43;
constexpr int kMotorLeft = 0;  // x(M_l) - x(M_r) is the oscillator's output
constexpr int kMotorRight = 4;

// Gene positions.
constexpr int type_offset(int type) { return 11 * type; }  // type 0 = A, 1 = B, 2 = C
constexpr int kMotorTau = 33;
constexpr int kMotorBias = 34;
constexpr int kDriveSame = 35;   // 4 genes: BS -> same-side M, A, B, C
constexpr int kDriveCross = 39;  // 4 genes: BS -> other-side M, A, B, C

// Lower and upper bound of every gene (ch. 9.2.3).
std::array<double, kGenes> lower_bounds();
std::array<double, kGenes> upper_bounds();
// True for the 24 genes that are internal weights (the ones the pruning operator may zero).
std::array<bool, kGenes> weight_genes();

// Builds the network; throws std::invalid_argument when a gene is outside its bounds or not finite.
LeakyNetwork decode(const std::array<double, kGenes>& genes);

// Table 9.3, read with its columns as SOURCE neurons and its rows as TARGETS: the upper block (rows
// M_l..C_l) is same-side, the lower block (M_r..C_r) crosses sides, the BS column holds the drive weights.
// This reading gives the 8 internal connections the text counts (4 from A, 4 from C, none from B).
std::array<double, kGenes> thesis_best_genes();

}  // namespace neubot::oscillator8
