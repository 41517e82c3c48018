// Central pattern generator for the physics controller (thesis ch. 10, 11.3): several copies of one
// oscillator network (by default the 8-neuron oscillator of ch. 9.2.3) in one flat LeakyNetwork, plus
// inter-oscillator synapses (the "synaptic spreading" of ch. 10: an internal connection of the unit
// projected onto the corresponding neurons of a neighbouring oscillator, with the same weight).
// Oscillator k owns neurons [k*unit_size, (k+1)*unit_size) and drive inputs [k*unit_drives, ...), so for the
// 8-neuron unit drives 2k and 2k+1 are its BS_l and BS_r. step(dt) advances by one physics step,
// sub-stepping RK4 with the CPG's own step; output(k) = x(M_l) - x(M_r) of oscillator k.
#pragma once

#include <cstdint>
#include <vector>

#include "neubot/neural/leaky_network.hpp"
#include "neubot/neural/oscillator8.hpp"

namespace neubot {

struct CpgCoupling {
    int from_osc;  // oscillator holding the source neuron
    int source;    // neuron index inside the unit (0..unit_size-1)
    int to_osc;    // oscillator holding the target neuron
    int target;    // neuron index inside the unit
    double weight;
};

class Cpg {
public:
    // Throws std::invalid_argument for count < 1, bad indices or a non-positive step.
    Cpg(const LeakyNetwork& unit, int count, const std::vector<CpgCoupling>& couplings = {},
        int motor_left = oscillator8::kMotorLeft, int motor_right = oscillator8::kMotorRight,
        double dt = LeakyNetwork::kDefaultDt);

    // The coupling that projects the unit's internal connection source -> target from oscillator `from`
    // onto oscillator `to` (weight = the unit's own weight; 0 when the unit has no such connection).
    static CpgCoupling projection(const LeakyNetwork& unit, int from, int to, int source, int target);

    int count() const { return count_; }
    int unit_size() const { return unit_size_; }
    double dt() const { return dt_; }
    const LeakyNetwork& network() const { return net_; }

    // Tonic drive of one oscillator (its unit_drives levels, or one level for all of them), or of all.
    void set_drive(int osc, const std::vector<double>& levels);
    void set_drive_all(const std::vector<double>& levels);
    // Membrane potentials to a small seeded asymmetry (see LeakyNetwork::perturb); call before an episode.
    void reset(std::uint64_t seed);

    void step(double physics_dt);     // advance by physics_dt in sub-steps of at most dt()
    double output(int osc) const;     // x(M_l) - x(M_r) of oscillator osc
    void outputs(double* out) const;  // all count() outputs

private:
    LeakyNetwork net_;
    int count_, unit_size_, unit_drives_, left_, right_;
    double dt_;
    std::vector<double> drive_;
};

}  // namespace neubot
