// Magnets (magnets.hpp): the law, the polarity rules, the broad phase; docking in whole episodes.
#include "neubot/cube_module.hpp"
#include "neubot/episode.hpp"
#include "neubot/magnets.hpp"
#include "neubot/ode_runtime.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace neubot;

TEST(Magnets, RingForceIsTheInverseSquareLawWithItsReference) {
    MagnetParams p;                                    // p_magnet 9 N, depth 5 mm (d_0 = 1 cm), range 5 cm
    EXPECT_DOUBLE_EQ(ring_force(0.01, p), 9.0);        // touching faces: p_magnet
    EXPECT_NEAR(ring_force(0.009, p), 4.5, 1e-12);     // pressed in 1 mm: half (the fade over 2 mm)
    EXPECT_EQ(ring_force(0.005, p), 0.0);              // pressed in further: the contact holds them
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

TEST(Magnets, BroadPhaseFindsExactlyThePairsWithinReach) {
    OdeThreadScope ode;
    dWorldID world = dWorldCreate();
    dSpaceID space = dSimpleSpaceCreate(nullptr);
    {
        std::vector<std::unique_ptr<Module>> modules;
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> coordinate(0.0, 1.5);
        for (int i = 0; i < 80; ++i) {
            ModuleSpec m;
            m.position = {coordinate(rng), coordinate(rng), 0.2 * coordinate(rng)};
            modules.push_back(std::make_unique<CubeModule>(world, space, m, 0.7, nullptr));
        }
        const double reach = 0.1;
        std::vector<std::pair<int, int>> brute;
        for (int i = 0; i < 80; ++i)
            for (int j = i + 1; j < 80; ++j)
                if ((modules[i]->state().x - modules[j]->state().x).norm() < 0.1 + reach) brute.emplace_back(i, j);
        EXPECT_FALSE(brute.empty());
        EXPECT_EQ(near_pairs(modules, reach), brute);
    }
    dSpaceDestroy(space);
    dWorldDestroy(world);
}

TEST(Magnets, ScheduleCommandsAreCheckedAgainstTheRobot) {
    EpisodeSpec spec = facing(0.1);
    spec.robot.controller.kind = "schedule";
    Command c;
    c.kind = "release";
    c.module = 2;  // there are two modules: 0 and 1
    spec.robot.controller.commands = {c};
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
    spec.robot.controller.commands[0].module = 1;
    spec.robot.controller.commands[0].face = 6;
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
    spec.robot.controller.commands.clear();
    spec.robot.modules[0].polarity[3] = 2;  // not attract, neutral or repel
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
}
