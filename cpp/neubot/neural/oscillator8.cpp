#include "neubot/neural/oscillator8.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace neubot::oscillator8 {

namespace {
constexpr int kTypeTau = 0, kTypeBias = 1, kTypeSign = 2, kTypeSame = 3, kTypeCross = 7;
}

std::array<double, kGenes> lower_bounds() {
    std::array<double, kGenes> lo{};  // weights and drive weights: 0
    for (int t = 0; t < 3; ++t) {
        lo[type_offset(t) + kTypeTau] = 20.0;
        lo[type_offset(t) + kTypeBias] = -10.0;
        lo[type_offset(t) + kTypeSign] = -1.0;
    }
    lo[kMotorTau] = 20.0;
    lo[kMotorBias] = -10.0;
    return lo;
}

std::array<double, kGenes> upper_bounds() {
    std::array<double, kGenes> hi;
    hi.fill(10.0);  // weights, drive weights and biases
    for (int t = 0; t < 3; ++t) {
        hi[type_offset(t) + kTypeTau] = 500.0;
        hi[type_offset(t) + kTypeSign] = 1.0;
    }
    hi[kMotorTau] = 500.0;
    return hi;
}

std::array<bool, kGenes> weight_genes() {
    std::array<bool, kGenes> w{};
    for (int t = 0; t < 3; ++t)
        for (int k = 0; k < 8; ++k) w[type_offset(t) + kTypeSame + k] = true;
    return w;
}

LeakyNetwork decode(const std::array<double, kGenes>& g) {
    const auto lo = lower_bounds(), hi = upper_bounds();
    for (int i = 0; i < kGenes; ++i)
        if (!(g[i] >= lo[i] && g[i] <= hi[i]))  // also rejects NaN
            throw std::invalid_argument("oscillator gene " + std::to_string(i) + " = " + std::to_string(g[i]) +
                                        " is outside [" + std::to_string(lo[i]) + ", " + std::to_string(hi[i]) + "]");
    std::vector<double> tau(kNeurons), bias(kNeurons);
    // Neuron index on the left side: M = 0, A = 1, B = 2, C = 3; the right side adds 4.
    tau[0] = tau[4] = g[kMotorTau] * 1e-3;  // genes in ms, the network in s
    bias[0] = bias[4] = g[kMotorBias];
    std::vector<Synapse> syn;
    for (int t = 0; t < 3; ++t) {
        const int o = type_offset(t), src = t + 1;
        tau[src] = tau[src + 4] = g[o + kTypeTau] * 1e-3;
        bias[src] = bias[src + 4] = g[o + kTypeBias];
        const double sign = g[o + kTypeSign] >= 0.0 ? 1.0 : -1.0;
        for (int k = 0; k < 4; ++k) {
            const double same = sign * g[o + kTypeSame + k], cross = sign * g[o + kTypeCross + k];
            if (same != 0.0) {
                syn.push_back({k, src, same});
                syn.push_back({k + 4, src + 4, same});
            }
            if (cross != 0.0) {
                syn.push_back({k + 4, src, cross});
                syn.push_back({k, src + 4, cross});
            }
        }
    }
    std::vector<double> drive(kNeurons * 2, 0.0);  // row i: (BS_l, BS_r) -> neuron i
    for (int k = 0; k < 4; ++k) {
        drive[k * 2 + 0] = drive[(k + 4) * 2 + 1] = g[kDriveSame + k];
        drive[(k + 4) * 2 + 0] = drive[k * 2 + 1] = g[kDriveCross + k];
    }
    LeakyNetwork net(tau, bias, syn, drive, 2);
    net.set_motoneurons(kMotorLeft, kMotorRight);
    return net;
}

std::array<double, kGenes> thesis_best_genes() {
    std::array<double, kGenes> g{};
    // Rows tau, beta, sign of Table 9.3 (columns M_l, A_l, B_l, C_l).
    const int A = type_offset(0), B = type_offset(1), C = type_offset(2);
    g[kMotorTau] = 234.0;
    g[kMotorBias] = 8.64;
    g[A + kTypeTau] = 37.0;
    g[A + kTypeBias] = 1.4;
    g[A + kTypeSign] = -1.0;
    g[B + kTypeTau] = 280.0;
    g[B + kTypeBias] = -10.0;
    g[B + kTypeSign] = 1.0;
    g[C + kTypeTau] = 346.0;
    g[C + kTypeBias] = -3.07;
    g[C + kTypeSign] = -1.0;
    // Column A_l: rows M_l 4.4, A_l 1.4, C_l 10 (same side) and A_r 5.4 (other side).
    g[A + kTypeSame + 0] = 4.4;
    g[A + kTypeSame + 1] = 1.4;
    g[A + kTypeSame + 3] = 10.0;
    g[A + kTypeCross + 1] = 5.4;
    // Column C_l: row M_l 10 (same side) and rows M_r 1.3, A_r 9.9, C_r 10 (other side). Column B_l is empty.
    g[C + kTypeSame + 0] = 10.0;
    g[C + kTypeCross + 0] = 1.3;
    g[C + kTypeCross + 1] = 9.9;
    g[C + kTypeCross + 3] = 10.0;
    // Column BS_l: rows A_l 2.8, C_l 1.4 (same side) and A_r 3, C_r 10 (other side).
    g[kDriveSame + 1] = 2.8;
    g[kDriveSame + 3] = 1.4;
    g[kDriveCross + 1] = 3.0;
    g[kDriveCross + 3] = 10.0;
    return g;
}

}  // namespace neubot::oscillator8
