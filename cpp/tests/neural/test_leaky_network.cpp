#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "neubot/neural/leaky_network.hpp"
#include "neubot/neural/oscillator8.hpp"

using neubot::LeakyNetwork;

TEST(LeakyNetwork, RejectsBadInput) {
    EXPECT_THROW(LeakyNetwork({0.1, -0.1}, {0, 0}, std::vector<double>(4, 0.0), {}, 0), std::invalid_argument);
    EXPECT_THROW(LeakyNetwork({0.1}, {0, 0}, std::vector<double>(4, 0.0), {}, 0), std::invalid_argument);
    EXPECT_THROW(LeakyNetwork({0.1, 0.1}, {0, 0}, std::vector<double>(3, 0.0), {}, 0), std::invalid_argument);
    EXPECT_THROW(LeakyNetwork({0.1, 0.1}, {0, NAN}, std::vector<double>(4, 0.0), {}, 0), std::invalid_argument);
    EXPECT_THROW(LeakyNetwork({0.1, 0.1}, {0, 0}, std::vector<double>(4, 0.0), {1.0}, 1), std::invalid_argument);
    LeakyNetwork net({0.1}, {0.0}, std::vector<double>{0.0}, {1.0}, 1);
    EXPECT_THROW(net.set_drive({1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(net.record(1.0, 0.0, 1), std::invalid_argument);
    EXPECT_THROW(net.record(1.0, 0.01, 0), std::invalid_argument);
}

TEST(LeakyNetwork, UncoupledNeuronRelaxesExponentially) {
    // No synapses: tau m' = -m + d s, so m(t) = d s + (m0 - d s) exp(-t / tau).
    LeakyNetwork net({0.05}, {0.0}, std::vector<double>{0.0}, {2.0}, 1);
    net.set_potential({1.0});
    net.set_drive({0.7});
    net.advance(0.2, 0.0025);
    const double exact = 1.4 + (1.0 - 1.4) * std::exp(-0.2 / 0.05);
    EXPECT_NEAR(net.potential()[0], exact, 1e-8);
}

TEST(LeakyNetwork, SparseAndDenseFormsAgree) {
    std::vector<double> w = {0.0, -2.0, 3.0, 0.5};
    LeakyNetwork dense({0.1, 0.2}, {0.3, -0.4}, w, {1.0, 0.0}, 1);
    LeakyNetwork sparse({0.1, 0.2}, {0.3, -0.4}, std::vector<neubot::Synapse>{{0, 1, -2.0}, {1, 0, 3.0}, {1, 1, 0.5}},
                        {1.0, 0.0}, 1);
    EXPECT_EQ(dense.connection_count(), 3u);
    EXPECT_EQ(dense.dense_weights(), sparse.dense_weights());
    dense.set_drive({0.5});
    sparse.set_drive({0.5});
    EXPECT_EQ(dense.record(1.0, 0.001, 10), sparse.record(1.0, 0.001, 10));
}

TEST(LeakyNetwork, AdvanceSubStepsEqually) {
    LeakyNetwork a({0.05, 0.08}, {0.1, -0.2}, std::vector<double>{0, 5, -5, 0}, {1, 1}, 1);
    LeakyNetwork b = a;
    a.perturb(3);
    b.perturb(3);
    a.set_drive({1.0});
    b.set_drive({1.0});
    a.advance(0.0075, 0.0025);  // three steps of 2.5 ms
    for (int i = 0; i < 3; ++i) b.step(0.0025);
    EXPECT_EQ(a.potential(), b.potential());
}

TEST(LeakyNetwork, PerturbationIsSmallAndSeeded) {
    LeakyNetwork a({0.1, 0.1, 0.1}, {0, 0, 0}, std::vector<double>(9, 0.0), {}, 0);
    LeakyNetwork b = a;
    a.perturb(42);
    b.perturb(42);
    EXPECT_EQ(a.potential(), b.potential());
    for (double m : a.potential()) EXPECT_LT(std::abs(m), 0.01);
    b.perturb(43);
    EXPECT_NE(a.potential(), b.potential());
}

TEST(LeakyNetwork, StartedSetsThePotentialsOrTheSeededAsymmetryAndTheDrive) {
    auto net = neubot::oscillator8::decode(neubot::oscillator8::thesis_best_genes());
    auto perturbed = net;
    perturbed.perturb(5);
    EXPECT_EQ(net.started({1.0}, {}, 5).potential(), perturbed.potential());
    const std::vector<double> m(net.size(), 0.25);
    auto given = net.started({0.5, 1.5}, m, 5);
    EXPECT_EQ(given.potential(), m);
    auto by_hand = net;
    by_hand.set_potential(m);
    by_hand.set_drive({0.5, 1.5});
    EXPECT_EQ(given.record_output(1.0, 0.0025, 1), by_hand.record_output(1.0, 0.0025, 1));
    EXPECT_THROW(net.started({1.0}, {0.0}, 5), std::invalid_argument);
}
