// Leaky-integrator neural network (thesis ch. 9.2.1):
//   tau_i dm_i/dt = -m_i + sum_j w_ij x_j + sum_k d_ik s_k,   x_i = 1 / (1 + exp(-(m_i + b_i)))
// m is the mean membrane potential, x the short-term firing rate, s the tonic drive inputs (the brainstem
// "BS" of ch. 9.2.3). Integrated with classical fixed-step RK4: at the default 2.5 ms step its error is far
// below 1e-4 of the oscillation frequency (the exponential Euler scheme is ~2% off at 1 ms, see docs).
// Weights are kept in compressed rows (only non-zero synapses) so that a pruned or coupled network costs
// what its connections cost; all buffers are allocated once, never in the integration loop.
#pragma once

#include <cstdint>
#include <vector>

#include "neubot/neural/kernels.hpp"

namespace neubot {

// One synapse: target neuron <- source neuron with a signed weight.
struct Synapse {
    int target;
    int source;
    double weight;
};

class LeakyNetwork {
public:
    static constexpr double kDefaultDt = 0.0025;  // s; RK4 sub-step, a third of the physics step (7.5 ms)

    // Dense form: weights is n x n row-major (weights[i*n + j] = w_ij, j -> i), drive_weights n x n_drive.
    // Throws std::invalid_argument on inconsistent sizes, non-positive or non-finite tau, non-finite values.
    LeakyNetwork(const std::vector<double>& tau, const std::vector<double>& bias, const std::vector<double>& weights,
                 const std::vector<double>& drive_weights, int n_drive);
    // Sparse form: the same network from a synapse list (duplicates add up).
    LeakyNetwork(const std::vector<double>& tau, const std::vector<double>& bias, const std::vector<Synapse>& synapses,
                 const std::vector<double>& drive_weights, int n_drive);

    int size() const { return n_; }
    int drive_size() const { return n_drive_; }
    const std::vector<double>& tau() const { return tau_; }
    const std::vector<double>& bias() const { return bias_; }
    const std::vector<double>& drive_weights() const { return drive_weights_; }
    std::vector<double> dense_weights() const;  // n x n row-major
    std::vector<Synapse> synapses() const;      // non-zero weights, row by row
    std::size_t connection_count() const { return col_.size(); }

    // Optional motoneuron pair (left, right) whose rate difference is the network's output; -1 when unset.
    void set_motoneurons(int left, int right);
    int motor_left() const { return motor_left_; }
    int motor_right() const { return motor_right_; }

    // State: membrane potentials m and the tonic input currently applied.
    const std::vector<double>& potential() const { return m_; }
    void set_potential(const std::vector<double>& m);
    // m_i = 0.01 * U(-1, 1) from a seeded generator: a symmetric network started exactly at its symmetric
    // fixed point stays there, so every run starts from a small, reproducible asymmetry.
    void perturb(std::uint64_t seed, double scale = 0.01);
    static std::vector<double> perturbation(int n, std::uint64_t seed, double scale = 0.01);
    void set_drive(const std::vector<double>& drive);  // length n_drive, or 1 (the same level everywhere)
    // A copy ready for a run: potentials `initial` (empty: perturb(seed)) and tonic input `drive`.
    LeakyNetwork started(const std::vector<double>& drive, const std::vector<double>& initial,
                         std::uint64_t seed) const;
    double rate(int i) const;     // x_i at the current state
    void rates(double* x) const;  // all x_i

    // One RK4 step of length h.
    void step(double h);
    // Advance by `duration` in equal sub-steps no longer than max_dt (for a physics step of any length).
    void advance(double duration, double max_dt = kDefaultDt);

    // Run from the current state for round(duration / dt) steps and record x every `every` steps,
    // the initial state included: returns samples x n_ row-major.
    std::vector<double> record(double duration, double dt, int every);
    // Same, recording only x_left - x_right (the motoneuron output of an oscillator).
    std::vector<double> record_difference(double duration, double dt, int every, int left, int right);
    // record_difference with the motoneuron pair; throws std::logic_error if none is set.
    std::vector<double> record_output(double duration, double dt, int every);

private:
    friend class LeakyBatch;
    void build(const std::vector<Synapse>& synapses);
    void rk4(double h);                                  // step() without the floating-point mode switch
    void derivative(const double* m, double* dm) const;  // uses scratch x_
    int steps_for(double duration, double dt) const;

    int n_, n_drive_;
    int motor_left_ = -1, motor_right_ = -1;
    std::vector<double> tau_, inv_tau_, bias_, drive_weights_;
    // The non-zero drive weights by row, as the synapses: a CPG's drive matrix is block diagonal (each
    // oscillator hears only its own BS_l, BS_r), and set_drive runs every step when sensors feed the drive.
    std::vector<int> drive_row_start_, drive_col_;
    std::vector<double> drive_val_;
    std::vector<int> row_start_, col_;  // compressed rows: synapses into i are [row_start_[i], row_start_[i+1])
    std::vector<double> val_;
    std::vector<double> w_by_column_;              // dense copy, column-major; empty for large sparse networks
    std::vector<int> sources_;                     // the neurons with a synapse out, ascending
    detail::SlicedRows sliced_;                    // the rows in slices of 4, for the others (kernels.hpp)
    std::vector<double> m_, input_;                // state and tonic input sum_k d_ik s_k
    mutable std::vector<double> x_;                // scratch: firing rates of the stage being evaluated
    std::vector<double> k1_, k2_, k3_, k4_, tmp_;  // RK4 scratch
};

}  // namespace neubot
