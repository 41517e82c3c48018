#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "neubot/neural/nonlinear_oscillator.hpp"

using neubot::NonlinearOscillators;

TEST(NonlinearOscillators, ConvergesToItsLimitCycle) {
    // Uncoupled: amplitude sqrt(E), angular frequency 1 / tau.
    NonlinearOscillators osc(0.1, 1.0, {0.25}, {0.0}, {0.0});
    auto x = osc.simulate({0.01}, {0.0}, 20.0, 0.001);
    auto [lo, hi] = std::minmax_element(x.end() - 2000, x.end());
    EXPECT_NEAR(*hi, 0.5, 1e-4);
    EXPECT_NEAR(*lo, -0.5, 1e-4);
    // Period 2 pi tau: upward zero crossings 0.628 s apart.
    std::vector<double> up;
    for (std::size_t i = 10000; i + 1 < x.size(); ++i)
        if (x[i] < 0 && x[i + 1] >= 0) up.push_back((i + x[i] / (x[i] - x[i + 1])) * 0.001);
    ASSERT_GE(up.size(), 3u);
    EXPECT_NEAR((up.back() - up.front()) / (up.size() - 1), 2 * M_PI * 0.1, 1e-4);
}

TEST(NonlinearOscillators, RejectsBadInput) {
    EXPECT_THROW(NonlinearOscillators(0.0, 1.0, {1.0}, {0.0}, {0.0}), std::invalid_argument);
    EXPECT_THROW(NonlinearOscillators(0.1, 1.0, {-1.0}, {0.0}, {0.0}), std::invalid_argument);
    EXPECT_THROW(NonlinearOscillators(0.1, 1.0, {1.0, 1.0}, {0.0}, {0.0}), std::invalid_argument);
    NonlinearOscillators osc(0.1, 1.0, {1.0}, {0.0}, {0.0});
    EXPECT_THROW(osc.simulate({0.0, 1.0}, {0.0}, 1.0, 0.01), std::invalid_argument);
}
