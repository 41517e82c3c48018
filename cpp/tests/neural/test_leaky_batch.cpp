#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "neubot/neural/leaky_batch.hpp"
#include "neubot/neural/oscillator8.hpp"

namespace osc = neubot::oscillator8;
using neubot::LeakyBatch;

TEST(LeakyBatch, EveryLaneMatchesItsSingleRun) {
    auto net = osc::decode(osc::thesis_best_genes());
    const double drives[] = {0.0, 0.9, 1.13};
    LeakyBatch batch(net, 3);
    batch.perturb(4);
    for (int l = 0; l < 3; ++l) batch.set_drive(l, {drives[l]});
    const auto lanes = batch.record_output(6.0, 0.0025, 2);
    for (int l = 0; l < 3; ++l) {
        auto one = net;
        one.perturb(4);
        one.set_drive({drives[l]});
        const auto single = one.record_output(6.0, 0.0025, 2);
        ASSERT_EQ(lanes.size(), single.size() * 3);
        for (std::size_t k = 0; k < single.size(); ++k) EXPECT_NEAR(lanes[k * 3 + l], single[k], 1e-12);
    }
}

TEST(LeakyBatch, RejectsBadInput) {
    auto net = osc::decode(osc::thesis_best_genes());
    EXPECT_THROW(LeakyBatch(net, 0), std::invalid_argument);
    LeakyBatch batch(net, 2);
    EXPECT_THROW(batch.set_drive(2, {1.0}), std::invalid_argument);
    EXPECT_THROW(batch.set_drive(0, {1.0, 2.0, 3.0}), std::invalid_argument);
    EXPECT_THROW(batch.record_output(1.0, -0.1, 1), std::invalid_argument);
    EXPECT_THROW(batch.rate(8, 0), std::out_of_range);
}

TEST(LeakyBatch, BatchOutputsStartEveryRowAsAStartedSingleRun) {
    auto net = osc::decode(osc::thesis_best_genes());
    const std::vector<double> rows = {0.5, 1.0, 1.1, 0.9};  // two runs of two drive levels (BS_l, BS_r)
    const auto out = neubot::batch_outputs(net, rows, 2, 4.0, 0.0025, 3, 7);
    for (int r = 0; r < 2; ++r) {
        const auto single = net.started({rows[2 * r], rows[2 * r + 1]}, {}, 7).record_output(4.0, 0.0025, 3);
        ASSERT_EQ(out.size(), single.size() * 2);
        for (std::size_t k = 0; k < single.size(); ++k) EXPECT_NEAR(out[k * 2 + r], single[k], 1e-12);
    }
    EXPECT_THROW(neubot::batch_outputs(net, {1.0, 2.0, 3.0}, 2, 1.0, 0.0025, 1, 1), std::invalid_argument);
    EXPECT_THROW(neubot::batch_outputs(net, {}, 1, 1.0, 0.0025, 1, 1), std::invalid_argument);
}
