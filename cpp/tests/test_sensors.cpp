// Face sensors (sensors.hpp): the light formula, a light's path, and readings in whole episodes.
#include "neubot/cube_module.hpp"
#include "neubot/episode.hpp"
#include "neubot/ode_runtime.hpp"
#include "neubot/ray_cast.hpp"
#include "neubot/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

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

// The ray scene culls by bounding spheres before ODE's exact test: it must give what testing the ray
// against every geom gives, bit for bit, whatever it culls.
TEST(Sensors, RaySceneFindsWhatTestingEveryGeomFinds) {
    OdeThreadScope ode;
    dWorldID world = dWorldCreate();
    dSpaceID space = dSimpleSpaceCreate(nullptr);
    dGeomID ray = dCreateRay(nullptr, 1.0);
    dGeomRaySetClosestHit(ray, 1);
    {
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        RayScene scene(ray);
        std::vector<dGeomID> every;
        every.push_back(dCreatePlane(space, 0, 0, 1, -0.6));
        scene.add_plane(every.back());
        for (int i = 0; i < 3; ++i) {
            const Eigen::Vector3d size(0.1 + 0.3 * std::abs(u(rng)), 0.2, 0.4), at(u(rng), u(rng), 0.2 * u(rng));
            every.push_back(dCreateBox(space, size.x(), size.y(), size.z()));
            dGeomSetPosition(every.back(), at.x(), at.y(), at.z());
            scene.add_obstacle(every.back(), at, 0.5 * size.norm());
        }
        std::vector<std::unique_ptr<Module>> modules;
        for (int i = 0; i < 12; ++i) {
            ModuleSpec m;
            m.position = {0.6 * u(rng), 0.6 * u(rng), 0.3 * u(rng)};
            const Eigen::Vector4d q = Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized();
            m.orientation = {q[0], q[1], q[2], q[3]};
            modules.push_back(std::make_unique<CubeModule>(world, space, m, 0.7, nullptr));
            scene.add_module(reinterpret_cast<dGeomID>(modules.back()->space()), modules.back()->bounding_radius());
            scene.move_module(i, modules.back()->centre());
        }
        int hits = 0;
        for (int r = 0; r < 2000; ++r) {
            const Eigen::Vector3d from(u(rng), u(rng), 0.4 * u(rng));
            const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
            const double length = 1.5 * std::abs(u(rng)) + 0.01;
            const int skip = r % 13 - 1;  // -1: none skipped
            double brute = length;
            dGeomRaySetLength(ray, length);
            dGeomRaySet(ray, from.x(), from.y(), from.z(), dir.x(), dir.y(), dir.z());
            auto consider = [&](dGeomID g) {
                dContactGeom c;
                if (dCollide(ray, g, 1, &c, sizeof(dContactGeom)) > 0) brute = std::min(brute, double(c.depth));
            };
            for (dGeomID g : every) consider(g);
            for (int i = 0; i < 12; ++i)
                if (i != skip)
                    for (dGeomID g : modules[i]->geoms()) consider(g);
            hits += brute < length;
            ASSERT_EQ(scene.cast(from, dir, length, skip), brute) << "ray " << r;
        }
        EXPECT_GT(hits, 300);   // many rays hit something: the comparison has teeth
        EXPECT_LT(hits, 1700);  // and many pass by everything
    }
    dSpaceDestroy(space);
    dGeomDestroy(ray);
    dWorldDestroy(world);
}

// A mesh shape with sensors: the first read, at build, casts rays under the trimesh lock that merging the
// rigid groups had taken (it waited for itself, and the episode never started).
TEST(Sensors, ProximityWithAMeshShapeReads) {
    EpisodeSpec spec;
    spec.robot.modules.resize(1);
    for (double x : {-.5, .5})
        for (double y : {-.5, .5})
            for (double z : {-.5, .5}) spec.robot.mesh.vertices.insert(spec.robot.mesh.vertices.end(), {x, y, z});
    const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& q : quads)
        spec.robot.mesh.triangles.insert(spec.robot.mesh.triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    SensorSpec s;
    s.face = 5;  // -z, towards the seabed 0.95 m below the face
    s.kind = "proximity";
    s.range = 2.0;
    spec.robot.sensors = {s};
    spec.duration = 0.1;
    const EpisodeResult r = run_episode(spec);
    ASSERT_EQ(r.status, "ok");
    EXPECT_NEAR(r.sensor_values[0], 0.95, 1e-3);
}
