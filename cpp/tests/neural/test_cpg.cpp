#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "neubot/neural/cpg.hpp"

namespace osc = neubot::oscillator8;
using neubot::Cpg;

TEST(Cpg, OneOscillatorMatchesItsNetwork) {
    auto unit = osc::decode(osc::thesis_best_genes());
    Cpg cpg(unit, 1);
    cpg.reset(7);
    cpg.set_drive_all({1.0});
    unit.perturb(7);
    unit.set_drive({1.0});
    for (int s = 0; s < 400; ++s) {
        cpg.step(0.0075);
        for (int k = 0; k < 3; ++k) unit.step(0.0025);
    }
    EXPECT_DOUBLE_EQ(cpg.output(0), unit.rate(osc::kMotorLeft) - unit.rate(osc::kMotorRight));
}

TEST(Cpg, ChainProjectionsBuildOneFlatNetwork) {
    auto unit = osc::decode(osc::thesis_best_genes());
    // Project every internal connection of each oscillator onto its chain neighbours (ch. 10, range 1).
    std::vector<neubot::CpgCoupling> links;
    const int count = 3;
    for (int k = 0; k + 1 < count; ++k)
        for (const auto& s : unit.synapses()) {
            links.push_back(Cpg::projection(unit, k, k + 1, s.source, s.target));
            links.push_back(Cpg::projection(unit, k + 1, k, s.source, s.target));
        }
    Cpg cpg(unit, count, links);
    EXPECT_EQ(cpg.network().size(), 24);
    EXPECT_EQ(cpg.network().connection_count(), 16u * 3 + 16u * 4);
    cpg.reset(1);
    cpg.set_drive_all({0.5});
    double swing = 0.0;
    for (int s = 0; s < 2000; ++s) {
        cpg.step(0.0075);
        if (s > 1000) swing = std::max(swing, std::abs(cpg.output(1)));
    }
    EXPECT_TRUE(std::isfinite(swing));
    double out[count];
    cpg.outputs(out);
    EXPECT_DOUBLE_EQ(out[1], cpg.output(1));
}

TEST(Cpg, RejectsBadIndices) {
    auto unit = osc::decode(osc::thesis_best_genes());
    EXPECT_THROW(Cpg(unit, 0), std::invalid_argument);
    EXPECT_THROW(Cpg(unit, 2, {{0, 1, 2, 1, 1.0}}), std::invalid_argument);
    Cpg cpg(unit, 2);
    EXPECT_THROW(cpg.set_drive(2, {1.0}), std::invalid_argument);
    EXPECT_THROW(cpg.output(5), std::out_of_range);
}
