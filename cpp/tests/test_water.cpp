// The water model of ch. 6.3 against hand-computed values.
#include "neubot/water.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace neubot;

namespace {

BodyState at_rest() {
    BodyState s;
    s.x.setZero();
    s.R.setIdentity();
    s.v.setZero();
    s.w.setZero();
    return s;
}

const std::array<bool, 6> kOpen{};

}  // namespace

TEST(Water, BuoyancyOnlyAtRest) {
    const WaterParams p;
    const Wrench w = water_wrench(at_rest(), 0.1, kOpen, p);
    EXPECT_NEAR(w.force.z(), 1000.0 * 9.81 * 1e-3, 1e-12);
    EXPECT_NEAR(w.force.x(), 0.0, 1e-15);
    EXPECT_NEAR(w.torque.norm(), 0.0, 1e-15);
}

TEST(Water, FrontFaceDragIsQuadratic) {
    WaterParams p;
    p.g = 0;  // isolate the drag
    BodyState s = at_rest();
    s.v << 0.3, 0, 0;
    const Wrench w = water_wrench(s, 0.1, kOpen, p);
    // Only face +x moves into the water: F = -1/2 rho A C_D u^2.
    EXPECT_NEAR(w.force.x(), -0.5 * 1000 * 0.01 * 1.0 * 0.09, 1e-12);
    EXPECT_NEAR(w.force.y(), 0.0, 1e-15);
    EXPECT_NEAR(w.torque.norm(), 0.0, 1e-15);
}

TEST(Water, CoveredFaceFeelsNoDrag) {
    WaterParams p;
    p.g = 0;
    BodyState s = at_rest();
    s.v << 0.3, 0, 0;
    std::array<bool, 6> covered{};
    covered[0] = true;
    EXPECT_NEAR(water_wrench(s, 0.1, covered, p).force.norm(), 0.0, 1e-15);
}

TEST(Water, DiagonalMotionLoadsTwoFaces) {
    WaterParams p;
    p.g = 0;
    BodyState s = at_rest();
    s.v << 0.2, -0.1, 0;
    const Wrench w = water_wrench(s, 0.1, kOpen, p);
    EXPECT_NEAR(w.force.x(), -0.5 * 1000 * 0.01 * 0.04, 1e-12);
    EXPECT_NEAR(w.force.y(), +0.5 * 1000 * 0.01 * 0.01, 1e-12);
}

TEST(Water, RotatedModuleUsesWorldNormals) {
    WaterParams p;
    p.g = 0;
    BodyState s = at_rest();
    s.R = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    s.v << 0.2, 0, 0;
    // Faces +x and -y of the module now both face 45 degrees into the flow: u = 0.2 cos 45 on each.
    const double u = 0.2 * std::sqrt(0.5);
    const Wrench w = water_wrench(s, 0.1, kOpen, p);
    EXPECT_NEAR(w.force.x(), -2 * 0.5 * 1000 * 0.01 * u * u * std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(w.force.y(), 0.0, 1e-12);
}

TEST(Water, RotationalDragQuadraticPerParallelFace) {
    WaterParams p;
    p.g = 0;
    BodyState s = at_rest();
    s.w << 0, 0, 2.0;
    const double k = 0.5 * 1000 * 0.01 * 1.0 * std::pow(0.05, 3);
    EXPECT_NEAR(water_wrench(s, 0.1, kOpen, p).torque.z(), -4 * k * 4.0, 1e-12);
    std::array<bool, 6> covered{};
    covered[0] = true;  // +x is parallel to z: one face fewer resists
    EXPECT_NEAR(water_wrench(s, 0.1, covered, p).torque.z(), -3 * k * 4.0, 1e-12);
    covered = {};
    covered[4] = true;  // +z is perpendicular to z: no change
    EXPECT_NEAR(water_wrench(s, 0.1, covered, p).torque.z(), -4 * k * 4.0, 1e-12);
}
