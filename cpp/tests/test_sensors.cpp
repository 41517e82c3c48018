// Face sensors (sensors.hpp): the light formula, a light's path, and readings in whole episodes.
#include "neubot/episode.hpp"
#include "neubot/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace neubot;

TEST(Sensors, LightReadingIsIntensityTimesCosineOverDistanceSquared) {
    const Eigen::Vector3d centre(0, 0, 0), normal(1, 0, 0);
    EXPECT_DOUBLE_EQ(light_reading(centre, normal, {2, 0, 0}, 3.0), 3.0 / 4.0);
    const double a = 0.7;
    EXPECT_NEAR(light_reading(centre, normal, {2 * std::cos(a), 2 * std::sin(a), 0}, 1.0), std::cos(a) / 4, 1e-15);
    EXPECT_EQ(light_reading(centre, normal, {-1, 0.1, 0}, 1.0), 0.0);  // behind
    EXPECT_EQ(light_reading(centre, normal, {0, 1, 0}, 1.0), 0.0);     // in the face's plane
    // On the face itself the distance is held at kMinLightDistance: finite.
    EXPECT_DOUBLE_EQ(light_reading(centre, normal, {1e-9, 0, 0}, 1.0), 1.0 / (kMinLightDistance * kMinLightDistance));
}

TEST(Sensors, LightPathIsInterpolatedAndHeldAtItsEnds) {
    LightSpec l;
    l.times = {1.0, 3.0};
    l.points = {Vec3{0, 0, 0}, Vec3{2, 4, 0}};
    EXPECT_TRUE(light_position(l, 0.0).isApprox(Eigen::Vector3d(0, 0, 0)));
    EXPECT_TRUE(light_position(l, 2.0).isApprox(Eigen::Vector3d(1, 2, 0)));
    EXPECT_TRUE(light_position(l, 9.0).isApprox(Eigen::Vector3d(2, 4, 0)));
    LightSpec fixed;
    fixed.position = {1, 2, 3};
    EXPECT_TRUE(light_position(fixed, 5.0).isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(Sensors, EpisodeRecordsReadingsWithOcclusionAndProximity) {
    EpisodeSpec spec;
    spec.settings.seabed = false;
    ModuleSpec a, b;
    b.position = {0.5, 0, 0};  // free, between module 0's face 0 and the light
    spec.robot.modules = {a, b};
    SensorSpec seen{0, 0, "light", 1.0, false}, hidden{0, 0, "light", 1.0, true}, near{0, 0, "proximity", 2.0, false};
    spec.robot.sensors = {seen, hidden, near};
    LightSpec light;
    light.position = {2.05, 0, 0};
    spec.lights = {light};
    spec.duration = 0.0;
    const EpisodeResult r = run_episode(spec);
    ASSERT_EQ(r.n_sensors, 3);
    EXPECT_DOUBLE_EQ(r.sensor_values[0], 0.25);
    EXPECT_EQ(r.sensor_values[1], 0.0);
    EXPECT_NEAR(r.sensor_values[2], 0.5 - 0.05 - 0.05, 1e-12);  // face to face
}

TEST(Sensors, BadSensorsLightsAndObstaclesAreRefused) {
    EpisodeSpec spec;
    spec.robot.modules = {ModuleSpec{}};
    spec.robot.sensors = {SensorSpec{0, 6, "light", 1.0, false}};
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
    spec.robot.sensors = {SensorSpec{0, 0, "sonar", 1.0, false}};
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
    spec.robot.sensors = {};
    LightSpec l;
    l.intensity = NAN;
    spec.lights = {l};
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
    spec.lights = {};
    ObstacleSpec o;
    o.size = {1, 0, 1};
    spec.obstacles = {o};
    EXPECT_THROW(run_episode(spec), std::invalid_argument);
}
