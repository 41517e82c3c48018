// Several runs of one LeakyNetwork side by side (each lane with its own drive levels and start), advanced
// in lockstep by the same RK4 step. A single 8-neuron network is bound by the latency of its chain of RK4
// stages; with the lanes interleaved (m[i * lanes + l]) the sigmoid and the synaptic sums run over long
// contiguous arrays and vectorise. Used for the drive sweeps of the oscillator fitness (ch. 9.2.3).
#pragma once

#include <cstdint>
#include <vector>

#include "neubot/neural/leaky_network.hpp"

namespace neubot {

class LeakyBatch {
public:
    LeakyBatch(const LeakyNetwork& network, int lanes);  // every lane starts at the network's state and drive

    int lanes() const { return lanes_; }
    int size() const { return n_; }
    // Drive levels of one lane (n_drive of them, or one for all inputs).
    void set_drive(int lane, const std::vector<double>& drive);
    // Every lane from LeakyNetwork::perturbation(size, seed): the start a single run with that seed has.
    void perturb(std::uint64_t seed);
    double rate(int neuron, int lane) const;

    // Run round(duration / dt) steps and record x(left) - x(right) of every lane every `every` steps, the
    // initial state included: samples x lanes row-major. Throws std::logic_error without motoneurons.
    std::vector<double> record_output(double duration, double dt, int every);

private:
    void derivative(const double* m, double* dm) const;

    const LeakyNetwork net_;  // parameters (and its compressed rows)
    int n_, lanes_;
    std::vector<double> bias_, input_, m_;  // per neuron and lane, lane-minor
    mutable std::vector<double> x_;
    std::vector<double> k1_, k2_, k3_, k4_, tmp_;
};

// The motoneuron outputs of one run per row of `drives` (rows of `width` levels; width 1: one level for
// all inputs), each started as LeakyNetwork::started(row, {}, seed) would be: samples x runs row-major.
std::vector<double> batch_outputs(const LeakyNetwork& network, const std::vector<double>& drives, int width,
                                  double duration, double dt, int every, std::uint64_t seed);

}  // namespace neubot
