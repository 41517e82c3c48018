#include "neubot/neural/cpg.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace neubot {

namespace {

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("Cpg: " + what);
}

// The flat network: `count` copies of the unit on the block diagonal plus the couplings.
LeakyNetwork assemble(const LeakyNetwork& unit, int count, const std::vector<CpgCoupling>& couplings) {
    require(count >= 1, "a CPG needs at least one oscillator");
    const int n = unit.size(), nd = unit.drive_size();
    std::vector<double> tau, bias, drive(std::size_t(n) * count * nd * count, 0.0);
    std::vector<Synapse> syn;
    const auto unit_syn = unit.synapses();
    for (int k = 0; k < count; ++k) {
        tau.insert(tau.end(), unit.tau().begin(), unit.tau().end());
        bias.insert(bias.end(), unit.bias().begin(), unit.bias().end());
        for (const Synapse& s : unit_syn) syn.push_back({k * n + s.target, k * n + s.source, s.weight});
        for (int i = 0; i < n; ++i)
            for (int d = 0; d < nd; ++d)
                drive[std::size_t(k * n + i) * (nd * count) + k * nd + d] = unit.drive_weights()[i * nd + d];
    }
    for (const CpgCoupling& c : couplings) {
        require(c.from_osc >= 0 && c.from_osc < count && c.to_osc >= 0 && c.to_osc < count,
                "coupling oscillator index out of range");
        require(c.source >= 0 && c.source < n && c.target >= 0 && c.target < n, "coupling neuron index out of range");
        require(std::isfinite(c.weight), "coupling weights must be finite");
        syn.push_back({c.to_osc * n + c.target, c.from_osc * n + c.source, c.weight});
    }
    return LeakyNetwork(tau, bias, syn, drive, nd * count);
}

}  // namespace

Cpg::Cpg(const LeakyNetwork& unit, int count, const std::vector<CpgCoupling>& couplings, int motor_left,
         int motor_right, double dt)
    : net_(assemble(unit, count, couplings)),
      count_(count),
      unit_size_(unit.size()),
      unit_drives_(unit.drive_size()),
      left_(motor_left),
      right_(motor_right),
      dt_(dt),
      drive_(std::size_t(unit.drive_size()) * count, 0.0) {
    require(left_ >= 0 && left_ < unit_size_ && right_ >= 0 && right_ < unit_size_, "motoneuron index out of range");
    require(std::isfinite(dt_) && dt_ > 0.0, "the time step must be finite and > 0");
}

CpgCoupling Cpg::projection(const LeakyNetwork& unit, int from, int to, int source, int target) {
    require(source >= 0 && source < unit.size() && target >= 0 && target < unit.size(),
            "projection neuron index out of range");
    double w = 0.0;
    for (const Synapse& s : unit.synapses())
        if (s.source == source && s.target == target) w = s.weight;
    return {from, source, to, target, w};
}

void Cpg::set_drive(int osc, const std::vector<double>& levels) {
    require(osc >= 0 && osc < count_, "oscillator index out of range");
    require(int(levels.size()) == unit_drives_ || levels.size() == 1,
            "an oscillator takes " + std::to_string(unit_drives_) + " drive levels (or one for all)");
    for (int d = 0; d < unit_drives_; ++d) drive_[osc * unit_drives_ + d] = levels[levels.size() == 1 ? 0 : d];
    net_.set_drive(drive_);
}

void Cpg::set_drive_all(const std::vector<double>& levels) {
    // Called every step when the drive follows sensors: fill every oscillator's levels, then one update of
    // the network's inputs (set_drive per oscillator would redo them count() times).
    if (int(levels.size()) != unit_drives_ && levels.size() != 1)
        require(false, "an oscillator takes " + std::to_string(unit_drives_) + " drive levels (or one for all)");
    for (int k = 0; k < count_; ++k)
        for (int d = 0; d < unit_drives_; ++d) drive_[k * unit_drives_ + d] = levels[levels.size() == 1 ? 0 : d];
    net_.set_drive(drive_);
}

void Cpg::reset(std::uint64_t seed) { net_.perturb(seed); }

void Cpg::step(double physics_dt) { net_.advance(physics_dt, dt_); }

double Cpg::output(int osc) const {
    if (osc < 0 || osc >= count_) throw std::out_of_range("Cpg: oscillator index out of range");
    const int base = osc * unit_size_;
    return net_.rate(base + left_) - net_.rate(base + right_);
}

void Cpg::outputs(double* out) const {
    for (int k = 0; k < count_; ++k) out[k] = output(k);
}

}  // namespace neubot
