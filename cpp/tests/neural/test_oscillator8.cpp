#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "neubot/neural/oscillator8.hpp"

namespace osc = neubot::oscillator8;

TEST(Oscillator8, ThesisBestHasEightInternalConnections) {
    auto net = osc::decode(osc::thesis_best_genes());
    EXPECT_EQ(net.size(), 8);
    EXPECT_EQ(net.drive_size(), 2);
    // Eight connections per side, from A and C only (Table 9.3 read with source columns).
    EXPECT_EQ(net.connection_count(), 16u);
    const auto w = net.dense_weights();
    EXPECT_DOUBLE_EQ(w[0 * 8 + 1], -4.4);                      // A_l -> M_l, inhibitory
    EXPECT_DOUBLE_EQ(w[5 * 8 + 1], -5.4);                      // A_l -> A_r crosses
    EXPECT_DOUBLE_EQ(w[1 * 8 + 5], -5.4);                      // mirrored: A_r -> A_l
    EXPECT_DOUBLE_EQ(w[4 * 8 + 3], -1.3);                      // C_l -> M_r
    for (int i = 0; i < 8; ++i) EXPECT_EQ(w[i * 8 + 2], 0.0);  // B sends nothing
    EXPECT_DOUBLE_EQ(net.tau()[1], 0.037);
}

TEST(Oscillator8, RejectsGenesOutOfBounds) {
    auto g = osc::thesis_best_genes();
    g[osc::kMotorTau] = 10.0;  // below 20 ms
    EXPECT_THROW(osc::decode(g), std::invalid_argument);
    g = osc::thesis_best_genes();
    g[osc::kDriveSame] = NAN;
    EXPECT_THROW(osc::decode(g), std::invalid_argument);
}

TEST(Oscillator8, ThesisBestQuietWithoutDriveAndOscillatesAtOne) {
    auto net = osc::decode(osc::thesis_best_genes());
    net.perturb(1);
    net.set_drive({0.0});
    auto quiet = net.record_difference(12.0, 0.0025, 1, osc::kMotorLeft, osc::kMotorRight);
    auto [qlo, qhi] = std::minmax_element(quiet.begin() + 2000, quiet.end());
    EXPECT_LT(*qhi - *qlo, 1e-6);
    net.perturb(1);
    net.set_drive({1.0});
    auto out = net.record_difference(12.0, 0.0025, 1, osc::kMotorLeft, osc::kMotorRight);
    auto [lo, hi] = std::minmax_element(out.begin() + 2000, out.end());
    EXPECT_GT(*hi - *lo, 0.1);
    EXPECT_NEAR(*hi, -*lo, 0.02);  // anti-phase: the difference swings symmetrically about zero
}
