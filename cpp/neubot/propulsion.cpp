#include "neubot/propulsion.hpp"

#include <algorithm>

namespace neubot {
namespace {

struct Jet {
    double x, y, z, dx, dy, dz;
};
// The table of propulsion.hpp.
constexpr Jet kLayout[kJets] = {
    {-0.5, 0.5, 0, 1, 0, 0}, {-0.5, -0.5, 0, 1, 0, 0}, {0.5, 0.5, 0, -1, 0, 0}, {0.5, -0.5, 0, -1, 0, 0},
    {0, -0.5, 0, 0, 1, 0},   {0, 0.5, 0, 0, -1, 0},    {0, 0, -0.5, 0, 0, 1},   {0, 0, 0.5, 0, 0, -1},
};

}  // namespace

Eigen::Vector3d jet_position(int jet) { return {kLayout[jet].x, kLayout[jet].y, kLayout[jet].z}; }
Eigen::Vector3d jet_direction(int jet) { return {kLayout[jet].dx, kLayout[jet].dy, kLayout[jet].dz}; }

Wrench jet_wrench(const BodyState& s, double side, const JetThrust& thrust, double max_thrust) {
    Wrench out;
    for (int j = 0; j < kJets; ++j) {
        const double t = std::clamp(thrust[j], 0.0, max_thrust);
        if (t == 0.0) continue;
        const Eigen::Vector3d f = t * (s.R * jet_direction(j));
        out.force += f;
        out.torque += (side * (s.R * jet_position(j))).cross(f);
    }
    return out;
}

Eigen::Vector3d ballast_torque(const BodyState& s, double mass, double g, double h) {
    return h * mass * g * s.R.col(2).cross(Eigen::Vector3d::UnitZ());
}

}  // namespace neubot
