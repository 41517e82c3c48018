// Magnets (magnets.hpp): the law, the polarity rules, the broad phase; docking in whole episodes.
#include "neubot/episode.hpp"
#include "neubot/magnets.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace neubot;

TEST(Magnets, RingForceIsTheInverseSquareLawWithItsReference) {
    MagnetParams p;                                    // p_magnet 9 N, depth 5 mm (d_0 = 1 cm), range 5 cm
    EXPECT_DOUBLE_EQ(ring_force(0.01, p), 9.0);        // touching faces: p_magnet
    EXPECT_DOUBLE_EQ(ring_force(0.005, p), 9.0);       // closer: bounded at p_magnet
    EXPECT_NEAR(ring_force(0.02, p), 9.0 / 4, 1e-12);  // twice as far: a quarter
    EXPECT_NEAR(ring_force(0.07, p), 9.0 * (0.01 / 0.07) * (0.01 / 0.07), 1e-12);
    EXPECT_EQ(ring_force(0.1, p), 0.0);  // the spheres (radius 5 cm) no longer intersect
}

TEST(Magnets, PolarityRules) {
    EXPECT_EQ(ring_pair_sign(kAttract, kAttract), 1);
    EXPECT_EQ(ring_pair_sign(kAttract, kRepel), -1);
    EXPECT_EQ(ring_pair_sign(kRepel, kRepel), -1);
    EXPECT_EQ(ring_pair_sign(kNeutral, kAttract), 0);
    FacePolarity a = kAllAttract, b = kAllAttract;
    EXPECT_EQ(face_pair_sign(a, 0, b, 1), 2);
    a[0] = kRepel;  // face 0: inner repels, outer attracts: the design's neutral
    EXPECT_EQ(face_pair_sign(a, 0, b, 1), 0);
    a[1] = kRepel;
    EXPECT_EQ(face_pair_sign(a, 0, b, 1), -2);
}

namespace {

// Two lone modules on the x axis, face 0 of module 0 looking at face 1 of module 1, `gap` between faces.
EpisodeSpec facing(double gap) {
    EpisodeSpec spec;
    spec.settings.seabed = false;
    spec.settings.magnets = true;
    ModuleSpec a, b;
    b.position = {0.1 + gap, 0, 0};
    // Only the facing faces are magnetic, so that the force is one face pair's.
    a.polarity.fill(kNeutral);
    b.polarity.fill(kNeutral);
    a.polarity[0] = a.polarity[1] = kAttract;  // face 0, both rings
    b.polarity[2] = b.polarity[3] = kAttract;  // face 1
    spec.robot.modules = {a, b};
    return spec;
}

}  // namespace

TEST(Magnets, FaceForceInAWholeStepMatchesTheLaw) {
    // With no water, one step's change of velocity is the magnet force over the mass: both rings pull.
    for (double gap : {0.002, 0.01, 0.03, 0.06}) {
        EpisodeSpec spec = facing(gap);
        spec.settings.rho = 0;
        spec.settings.g = 0;
        spec.settings.dock_distance = 0;  // no docking: only the force
        spec.duration = spec.settings.dt;
        spec.sample_every = spec.settings.dt;
        const EpisodeResult r = run_episode(spec);
        ASSERT_EQ(r.status, "ok");
        const double v1 = (r.positions[9] - r.positions[3]) / spec.settings.dt;  // module 1's x velocity
        const double d = gap + 2 * spec.settings.magnet_depth;
        const double expected = 2 * 9.0 * std::pow(0.01 / d, 2);  // two ring pairs
        EXPECT_NEAR(-v1 / spec.settings.dt, expected, 0.01 * expected) << "gap " << gap;
    }
}
