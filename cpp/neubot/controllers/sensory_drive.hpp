// Sensory feedback into the CPG's tonic drive (the thesis's future work, ch. 12: "robots which can
// control their direction"): each step, drive level d (BS_l, BS_r of every oscillator) becomes
//   BS_d = clip(base_d + sum_s gain[d][s] * x_s, drive_min, drive_max),
// x_s the reading of sensor s, or, with normalise, a light sensor's share of all the light readings.
// The clip keeps the drive where the oscillator oscillates. The drive is an input of the leaky
// integrators (ch. 9.2), never their state, so a change of BS moves the membrane potentials only at
// their own rate 1/tau: the rhythm bends, it does not jump (tests: test_sensory_drive.cpp).
#pragma once

#include "neubot/spec.hpp"

#include <vector>

namespace neubot {

class SensoryDrive {
public:
    // Throws std::invalid_argument when the gains do not fit n_drive x sensors.size() or the clip range is empty.
    SensoryDrive(const CpgSpec& spec, const std::vector<SensorSpec>& sensors);
    bool active() const { return !gains_.empty(); }
    // The drive levels for these readings (one per drive input of the unit).
    const std::vector<double>& levels(const std::vector<double>& readings);

private:
    std::vector<double> base_, gains_, levels_;
    std::vector<bool> is_light_;
    int n_sensors_;
    bool normalise_;
    double lo_, hi_;
};

}  // namespace neubot
