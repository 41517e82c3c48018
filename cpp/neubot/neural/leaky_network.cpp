#include "neubot/neural/leaky_network.hpp"

#include "neubot/neural/flush_subnormals.hpp"
#include "neubot/neural/kernels.hpp"
#include "neubot/neural/rk4.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace neubot {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("LeakyNetwork: " + what);
}

bool all_finite(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

std::vector<Synapse> from_dense(const std::vector<double>& w, std::size_t n) {
    require(w.size() == n * n, "weights must be n x n (" + std::to_string(n) + " x " + std::to_string(n) + "), got " +
                                   std::to_string(w.size()) + " values");
    std::vector<Synapse> s;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (w[i * n + j] != 0.0) s.push_back({int(i), int(j), w[i * n + j]});
    return s;
}

}  // namespace

LeakyNetwork::LeakyNetwork(const std::vector<double>& tau, const std::vector<double>& bias,
                           const std::vector<double>& weights, const std::vector<double>& drive_weights, int n_drive)
    : LeakyNetwork(tau, bias, from_dense(weights, bias.size()), drive_weights, n_drive) {}

LeakyNetwork::LeakyNetwork(const std::vector<double>& tau, const std::vector<double>& bias,
                           const std::vector<Synapse>& synapses, const std::vector<double>& drive_weights, int n_drive)
    : n_(int(tau.size())), n_drive_(n_drive), tau_(tau), bias_(bias), drive_weights_(drive_weights) {
    require(n_ > 0, "the network needs at least one neuron");
    require(bias_.size() == tau_.size(), "tau and bias must have the same length");
    require(n_drive_ >= 0, "the number of drive inputs must be >= 0");
    require(drive_weights_.size() == std::size_t(n_) * std::size_t(n_drive_),
            "drive_weights must be n x n_drive (" + std::to_string(n_) + " x " + std::to_string(n_drive_) + ")");
    for (double t : tau_) require(std::isfinite(t) && t > 0.0, "every tau must be finite and > 0");
    require(all_finite(bias_), "biases must be finite");
    require(all_finite(drive_weights_), "drive weights must be finite");
    inv_tau_.resize(n_);
    for (int i = 0; i < n_; ++i) inv_tau_[i] = 1.0 / tau_[i];
    build(synapses);
    m_.assign(n_, 0.0);
    input_.assign(n_, 0.0);
    x_.assign(n_, 0.0);
    k1_.assign(n_, 0.0);
    k2_.assign(n_, 0.0);
    k3_.assign(n_, 0.0);
    k4_.assign(n_, 0.0);
    tmp_.assign(n_, 0.0);
    // Built last: made before build(), these arrays moved the synapses' on the heap, and that placement
    // made derivative() 22% slower and a 6-module snake's step 5.4 -> 6.1 us (bench_sensors.py and a
    // profile, 2026-12-14; not alignment: cache-aligned arrays did not help). Placement-sensitive: measure.
    drive_row_start_.assign(1, 0);
    for (int i = 0; i < n_; ++i) {
        for (int k = 0; k < n_drive_; ++k) {
            const double w = drive_weights_[std::size_t(i) * n_drive_ + k];
            if (w != 0.0) drive_col_.push_back(k), drive_val_.push_back(w);
        }
        drive_row_start_.push_back(int(drive_col_.size()));
    }
}

void LeakyNetwork::build(const std::vector<Synapse>& synapses) {
    std::vector<double> dense(std::size_t(n_) * n_, 0.0);
    for (const Synapse& s : synapses) {
        require(s.target >= 0 && s.target < n_ && s.source >= 0 && s.source < n_, "synapse index out of range");
        require(std::isfinite(s.weight), "weights must be finite");
        dense[std::size_t(s.target) * n_ + s.source] += s.weight;
    }
    row_start_.assign(n_ + 1, 0);
    col_.clear();
    val_.clear();
    for (int i = 0; i < n_; ++i) {
        for (int j = 0; j < n_; ++j) {
            double w = dense[std::size_t(i) * n_ + j];
            if (w != 0.0) {
                col_.push_back(j);
                val_.push_back(w);
            }
        }
        row_start_[i + 1] = int(col_.size());
    }
    // The dense product or the sliced rows, whichever costs less by what they cost an RK4 step (2026-12-21,
    // AVX2): ~0.5 ns an entry of the n x n matrix against ~20 ns a neuron plus ~1.9 ns a synapse. So every
    // network of up to 40 neurons is dense (the 8-neuron oscillator; a co-evolved robot's coupled CPG of 4
    // oscillators, ~200 synapses, whose step took 1.25 us by the compressed rows, 0.53 us dense, 1.04 us
    // sliced), and a bigger one when about a sixth full (at 112 neurons: 3.4 us sliced at 5 %, 6.2 dense).
    // The product reads only the columns of neurons that feed another (dense_derivative): ~0.33 ns an
    // entry of those columns against ~2.7 ns a synapse sliced (2026-12-24, fitted to two networks), which
    // makes a 15-module robot's CPG (14 oscillators, 112 neurons, 1,226 synapses) dense and 1.3x faster;
    // 12 uncoupled Table 9.3 oscillators (96 neurons, 36 that feed, 96 synapses) stay sliced, 1.45x faster
    // than dense (bench_neural.py).
    sources_.clear();
    for (int j = 0; j < n_; ++j)
        for (int i = 0; i < n_; ++i)
            if (dense[std::size_t(i) * n_ + j] != 0.0) {
                sources_.push_back(j);
                break;
            }
    const std::size_t n = n_, count = col_.size();
    if (n * n <= 40 * n + 4 * count || n * sources_.size() <= 8 * count) {
        w_by_column_.assign(dense.size(), 0.0);
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j < n_; ++j) w_by_column_[std::size_t(j) * n_ + i] = dense[std::size_t(i) * n_ + j];
        sliced_ = {};
    } else {
        w_by_column_.clear();
        sliced_ = detail::SlicedRows::from_rows(row_start_, col_, val_, n_);
    }
}

std::vector<double> LeakyNetwork::dense_weights() const {
    std::vector<double> w(std::size_t(n_) * n_, 0.0);
    for (int i = 0; i < n_; ++i)
        for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) w[std::size_t(i) * n_ + col_[k]] = val_[k];
    return w;
}

std::vector<Synapse> LeakyNetwork::synapses() const {
    std::vector<Synapse> s;
    for (int i = 0; i < n_; ++i)
        for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) s.push_back({i, col_[k], val_[k]});
    return s;
}

void LeakyNetwork::set_motoneurons(int left, int right) {
    require(left >= 0 && left < n_ && right >= 0 && right < n_, "motoneuron index out of range");
    motor_left_ = left;
    motor_right_ = right;
}

void LeakyNetwork::set_potential(const std::vector<double>& m) {
    require(int(m.size()) == n_, "the state must have one potential per neuron (" + std::to_string(n_) + ")");
    require(all_finite(m), "potentials must be finite");
    m_ = m;
}

std::vector<double> LeakyNetwork::perturbation(int n, std::uint64_t seed, double scale) {
    // Bits to doubles by hand: std::uniform_real_distribution differs between standard libraries.
    std::mt19937_64 gen(seed);
    std::vector<double> m(n);
    for (double& v : m) v = scale * (2.0 * double(gen() >> 11) * 0x1.0p-53 - 1.0);
    return m;
}

void LeakyNetwork::perturb(std::uint64_t seed, double scale) { m_ = perturbation(n_, seed, scale); }

LeakyNetwork LeakyNetwork::started(const std::vector<double>& drive, const std::vector<double>& initial,
                                   std::uint64_t seed) const {
    LeakyNetwork run = *this;
    if (initial.empty())
        run.perturb(seed);
    else
        run.set_potential(initial);
    run.set_drive(drive);
    return run;
}

void LeakyNetwork::set_drive(const std::vector<double>& drive) {
    if (int(drive.size()) != n_drive_ && drive.size() != 1)  // the message is built only when it is needed
        require(false, "drive must have " + std::to_string(n_drive_) + " levels (or one for all)");
    require(all_finite(drive), "drive levels must be finite");
    const bool one = drive.size() == 1;
    for (int i = 0; i < n_; ++i) {
        double sum = 0.0;  // the zero weights left out add exact zeros: the sum is the dense one, bit for bit
        for (int j = drive_row_start_[i]; j < drive_row_start_[i + 1]; ++j)
            sum += drive_val_[j] * drive[one ? 0 : drive_col_[j]];
        input_[i] = sum;
    }
}

double LeakyNetwork::rate(int i) const {
    if (i < 0 || i >= n_) throw std::out_of_range("LeakyNetwork: neuron index out of range");
    double x;
    detail::sigmoid_layer(&m_[i], &bias_[i], &x, 1);
    return x;
}

void LeakyNetwork::rates(double* x) const { detail::sigmoid_layer(m_.data(), bias_.data(), x, n_); }

void LeakyNetwork::derivative(const double* m, double* dm) const {
    double* x = x_.data();
    detail::sigmoid_layer(m, bias_.data(), x, n_);
    if (!w_by_column_.empty()) {
        detail::dense_derivative(m, x, w_by_column_.data(), sources_.data(), int(sources_.size()), input_.data(),
                                 inv_tau_.data(), dm, n_);
        return;
    }
    detail::sliced_derivative(m, x, sliced_, input_.data(), inv_tau_.data(), dm, n_);
}

void LeakyNetwork::step(double h) {
    detail::FlushSubnormals flush;
    rk4(h);
}

void LeakyNetwork::rk4(double h) {
    detail::rk4_step(m_.data(), n_, h, k1_.data(), k2_.data(), k3_.data(), k4_.data(), tmp_.data(),
                     [this](const double* m, double* dm) { derivative(m, dm); });
}

void LeakyNetwork::advance(double duration, double max_dt) {
    require(std::isfinite(duration) && duration >= 0.0, "duration must be finite and >= 0");
    require(std::isfinite(max_dt) && max_dt > 0.0, "the time step must be finite and > 0");
    if (duration == 0.0) return;
    detail::FlushSubnormals flush;
    // Equal sub-steps: ceil with a tolerance so that 7.5 ms / 2.5 ms gives 3, not 4.
    int n = std::max(1, int(std::ceil(duration / max_dt - 1e-9)));
    double h = duration / n;
    for (int s = 0; s < n; ++s) rk4(h);
}

int LeakyNetwork::steps_for(double duration, double dt) const {
    require(std::isfinite(dt) && dt > 0.0, "the time step dt must be finite and > 0");
    require(std::isfinite(duration) && duration >= 0.0, "duration must be finite and >= 0");
    double n = std::round(duration / dt);
    require(n < 2e9, "duration / dt is too large");
    return int(n);
}

std::vector<double> LeakyNetwork::record(double duration, double dt, int every) {
    int steps = steps_for(duration, dt);
    require(every >= 1, "the sampling stride must be >= 1 step");
    detail::FlushSubnormals flush;
    std::vector<double> out;
    out.reserve((std::size_t(steps / every) + 1) * n_);
    std::vector<double> x(n_);
    rates(x.data());
    out.insert(out.end(), x.begin(), x.end());
    for (int s = 1; s <= steps; ++s) {
        rk4(dt);
        if (s % every == 0) {
            rates(x.data());
            out.insert(out.end(), x.begin(), x.end());
        }
    }
    return out;
}

std::vector<double> LeakyNetwork::record_difference(double duration, double dt, int every, int left, int right) {
    int steps = steps_for(duration, dt);
    require(every >= 1, "the sampling stride must be >= 1 step");
    require(left >= 0 && left < n_ && right >= 0 && right < n_, "motoneuron index out of range");
    detail::FlushSubnormals flush;
    std::vector<double> out;
    out.reserve(std::size_t(steps / every) + 1);
    out.push_back(rate(left) - rate(right));
    for (int s = 1; s <= steps; ++s) {
        rk4(dt);
        if (s % every == 0) out.push_back(rate(left) - rate(right));
    }
    return out;
}

std::vector<double> LeakyNetwork::record_output(double duration, double dt, int every) {
    if (motor_left_ < 0) throw std::logic_error("LeakyNetwork: no motoneurons set, the network has no output");
    return record_difference(duration, dt, every, motor_left_, motor_right_);
}

}  // namespace neubot
