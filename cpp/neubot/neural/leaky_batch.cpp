#include "neubot/neural/leaky_batch.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "neubot/neural/flush_subnormals.hpp"
#include "neubot/neural/kernels.hpp"
#include "neubot/neural/rk4.hpp"

namespace neubot {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("LeakyBatch: " + what);
}

}  // namespace

LeakyBatch::LeakyBatch(const LeakyNetwork& network, int lanes) : net_(network), n_(network.size()), lanes_(lanes) {
    require(lanes_ >= 1, "a batch needs at least one lane");
    const std::size_t total = std::size_t(n_) * lanes_;
    bias_.resize(total);
    input_.resize(total);
    m_.resize(total);
    for (int i = 0; i < n_; ++i)
        for (int l = 0; l < lanes_; ++l) {
            const std::size_t k = std::size_t(i) * lanes_ + l;
            bias_[k] = net_.bias_[i];
            input_[k] = net_.input_[i];
            m_[k] = net_.m_[i];
        }
    x_.assign(total, 0.0);
    k1_.assign(total, 0.0);
    k2_.assign(total, 0.0);
    k3_.assign(total, 0.0);
    k4_.assign(total, 0.0);
    tmp_.assign(total, 0.0);
}

void LeakyBatch::set_drive(int lane, const std::vector<double>& drive) {
    require(lane >= 0 && lane < lanes_, "lane index out of range");
    LeakyNetwork one = net_;  // the single network's own checks and tonic input
    one.set_drive(drive);
    for (int i = 0; i < n_; ++i) input_[std::size_t(i) * lanes_ + lane] = one.input_[i];
}

void LeakyBatch::perturb(std::uint64_t seed) {
    const auto start = LeakyNetwork::perturbation(n_, seed);
    for (int i = 0; i < n_; ++i)
        for (int l = 0; l < lanes_; ++l) m_[std::size_t(i) * lanes_ + l] = start[i];
}

double LeakyBatch::rate(int neuron, int lane) const {
    if (neuron < 0 || neuron >= n_ || lane < 0 || lane >= lanes_)
        throw std::out_of_range("LeakyBatch: neuron or lane index out of range");
    const std::size_t k = std::size_t(neuron) * lanes_ + lane;
    double x;
    detail::sigmoid_layer(&m_[k], &bias_[k], &x, 1);
    return x;
}

void LeakyBatch::derivative(const double* m, double* dm) const {
    detail::sigmoid_layer(m, bias_.data(), x_.data(), n_ * lanes_);
    detail::lanes_derivative(m, x_.data(), net_.row_start_.data(), net_.col_.data(), net_.val_.data(), input_.data(),
                             net_.inv_tau_.data(), dm, n_, lanes_);
}

std::vector<double> LeakyBatch::record_output(double duration, double dt, int every) {
    const int left = net_.motor_left(), right = net_.motor_right();
    if (left < 0) throw std::logic_error("LeakyBatch: no motoneurons set, the network has no output");
    const int steps = net_.steps_for(duration, dt);
    require(every >= 1, "the sampling stride must be >= 1 step");
    detail::FlushSubnormals flush;
    std::vector<double> out;
    out.reserve((std::size_t(steps / every) + 1) * lanes_);
    std::vector<double> xl(lanes_), xr(lanes_);
    auto sample = [&] {
        detail::sigmoid_layer(&m_[std::size_t(left) * lanes_], &bias_[std::size_t(left) * lanes_], xl.data(), lanes_);
        detail::sigmoid_layer(&m_[std::size_t(right) * lanes_], &bias_[std::size_t(right) * lanes_], xr.data(), lanes_);
        for (int l = 0; l < lanes_; ++l) out.push_back(xl[l] - xr[l]);
    };
    sample();
    for (int s = 1; s <= steps; ++s) {
        detail::rk4_step(m_.data(), n_ * lanes_, dt, k1_.data(), k2_.data(), k3_.data(), k4_.data(), tmp_.data(),
                         [this](const double* m, double* dm) { derivative(m, dm); });
        if (s % every == 0) sample();
    }
    return out;
}

std::vector<double> batch_outputs(const LeakyNetwork& network, const std::vector<double>& drives, int width,
                                  double duration, double dt, int every, std::uint64_t seed) {
    require(width >= 1 && !drives.empty() && drives.size() % std::size_t(width) == 0,
            "drives must hold whole rows of `width` >= 1 levels, at least one row");
    const int lanes = int(drives.size() / std::size_t(width));
    LeakyBatch batch(network, lanes);
    batch.perturb(seed);
    for (int l = 0; l < lanes; ++l)
        batch.set_drive(l, std::vector<double>(drives.begin() + std::ptrdiff_t(l) * width,
                                               drives.begin() + std::ptrdiff_t(l + 1) * width));
    return batch.record_output(duration, dt, every);
}

}  // namespace neubot
