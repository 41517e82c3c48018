// Sensory feedback into the CPG's tonic drive (sensory_drive.hpp): the formula and its clip, and that a
// drive following a sensor bends the rhythm without a jump.
#include "neubot/controllers/cpg_controller.hpp"
#include "neubot/controllers/sensory_drive.hpp"
#include "neubot/neural/oscillator8.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

using namespace neubot;

namespace {

constexpr double kDt = 0.0075;  // the physics step

// One Table 9.3 oscillator whose two drives both follow one light sensor: BS = base + gain * reading.
CpgSpec one_oscillator(double base, double gain) {
    const LeakyNetwork unit = oscillator8::decode(oscillator8::thesis_best_genes());
    CpgSpec s;
    s.tau = unit.tau();
    s.bias = unit.bias();
    s.weights = unit.dense_weights();
    s.drive_weights = unit.drive_weights();
    s.drive = {base, base};
    s.offsets = {0.0};
    s.gain = 1.0;
    s.feedback = {gain, gain};
    return s;
}

const std::vector<SensorSpec> kOneLight{SensorSpec{}};

// The output over `seconds`, the sensor reading given as a function of time.
std::vector<double> run(const CpgSpec& spec, double seconds, const std::function<double(double)>& reading) {
    CpgController c(spec, 1, kOneLight);
    std::vector<double> angles(1, 0.0), sensors(1), out(1);
    std::vector<double> outputs;
    for (long k = 0; k * kDt < seconds; ++k) {
        sensors[0] = reading(k * kDt);
        ControllerInput in;
        in.t = k * kDt;
        in.dt = kDt;
        in.angles = &angles;
        in.sensors = &sensors;
        c.setpoints(in, out);
        outputs.push_back(out[0]);
    }
    return outputs;
}

// Times of the upward crossings of the output through zero (linearly interpolated between steps).
std::vector<double> upward_crossings(const std::vector<double>& x) {
    std::vector<double> t;
    for (std::size_t k = 1; k < x.size(); ++k)
        if (x[k - 1] < 0 && x[k] >= 0) t.push_back((k - 1 + x[k - 1] / (x[k - 1] - x[k])) * kDt);
    return t;
}

double largest_step(const std::vector<double>& x, double from, double to) {
    double m = 0;
    for (std::size_t k = static_cast<std::size_t>(from / kDt) + 1; k < x.size() && k * kDt < to; ++k)
        m = std::max(m, std::abs(x[k] - x[k - 1]));
    return m;
}

}  // namespace

TEST(SensoryDrive, BaseplusGainsTimesReadingsClipped) {
    CpgSpec spec;
    spec.drive = {0.9, 1.0};
    spec.feedback = {0.1, -0.2, 0.0, 0.5};  // 2 drives x 2 sensors
    spec.drive_min = 0.8;
    spec.drive_max = 1.3;
    std::vector<SensorSpec> sensors(2);
    sensors[1].kind = "proximity";
    SensoryDrive d(spec, sensors);
    ASSERT_TRUE(d.active());
    auto levels = d.levels({1.0, 0.25});
    EXPECT_DOUBLE_EQ(levels[0], 0.9 + 0.1 * 1.0 - 0.2 * 0.25);
    EXPECT_DOUBLE_EQ(levels[1], 1.0 + 0.5 * 0.25);
    levels = d.levels({-10.0, 10.0});
    EXPECT_EQ(levels[0], 0.8);  // clipped to where the oscillator works
    EXPECT_EQ(levels[1], 1.3);
}

TEST(SensoryDrive, NormalisedLightReadingsAreShares) {
    CpgSpec spec;
    spec.drive = {1.0, 1.0};
    spec.feedback = {0.2, 0.0, 0.0, 0.2};  // left drive <- left light, right drive <- right light
    spec.feedback_normalise = true;
    SensoryDrive d(spec, std::vector<SensorSpec>(2));
    for (double scale : {1e-3, 1.0, 1e3}) {  // the same whatever the distance of the light
        const auto levels = d.levels({3.0 * scale, 1.0 * scale});
        EXPECT_NEAR(levels[0], 1.0 + 0.2 * 0.75, 1e-12);
        EXPECT_NEAR(levels[1], 1.0 + 0.2 * 0.25, 1e-12);
    }
    EXPECT_EQ(d.levels({0.0, 0.0})[0], 1.0);  // darkness: the base drive
}

TEST(SensoryDrive, GainsMustFitTheSensors) {
    CpgSpec spec;
    spec.drive = {1.0, 1.0};
    spec.feedback = {0.1, 0.2, 0.3};
    EXPECT_THROW(SensoryDrive(spec, std::vector<SensorSpec>(2)), std::invalid_argument);
    spec.feedback = {0.1, 0.2};
    spec.drive_min = 1.3;
    spec.drive_max = 0.8;
    EXPECT_THROW(SensoryDrive(spec, std::vector<SensorSpec>(1)), std::invalid_argument);
}

// A light coming nearer (the reading ramps from 0 to 1 between 10 s and 30 s) raises BS from 0.85 to
// 1.15: the frequency rises with it, period after period, with no jump.
TEST(SensoryDrive, AFollowingDriveChangesTheFrequencySmoothly) {
    const auto x = run(one_oscillator(0.85, 0.3), 40.0, [](double t) { return std::clamp((t - 10) / 20, 0.0, 1.0); });
    const auto up = upward_crossings(x);
    std::vector<double> periods, at;
    for (std::size_t k = 1; k < up.size(); ++k) {
        periods.push_back(up[k] - up[k - 1]);
        at.push_back(up[k]);
    }
    auto mean_period = [&](double from, double to) {
        double sum = 0;
        int n = 0;
        for (std::size_t k = 0; k < periods.size(); ++k)
            if (at[k] > from && at[k] < to) sum += periods[k], ++n;
        return sum / n;
    };
    const double before = mean_period(5, 10), after = mean_period(32, 40);
    EXPECT_GT(before / after, 1.05) << "f before " << 1 / before << " Hz, after " << 1 / after << " Hz";
    double worst = 0;  // the largest change from one period to the next during the ramp
    for (std::size_t k = 1; k < periods.size(); ++k)
        if (at[k] > 10 && at[k] < 32) worst = std::max(worst, std::abs(periods[k] - periods[k - 1]) / periods[k - 1]);
    EXPECT_LT(worst, 0.1 * (before / after - 1)) << "a period changed by " << 100 * worst << "%";
}

// Even a sudden change of the reading (a light switched on at 10 s) moves the output no faster than the
// oscillation itself does: BS is an input of the leaky integrators, not their state.
TEST(SensoryDrive, ASwitchedDriveMakesNoJump) {
    const auto x = run(one_oscillator(0.85, 0.3), 20.0, [](double t) { return t < 10 ? 0.0 : 1.0; });
    const double steady = std::max(largest_step(x, 5, 10), largest_step(x, 15, 20));
    EXPECT_LE(largest_step(x, 10, 10.5), 1.05 * steady);
}
