#include "neubot/water.hpp"

#include "neubot/faces.hpp"

#include <cmath>

namespace neubot {

Wrench water_wrench(const BodyState& s, double side, const std::array<bool, 6>& covered, const WaterParams& p) {
    Wrench out;
    const double half = 0.5 * side;
    const double area = side * side;

    out.force.z() += p.rho * p.g * side * side * side;  // buoyancy

    const double drag_k = 0.5 * p.rho * area * p.c_d;
    for (int f = 0; f < kFaces; ++f) {
        if (covered[f]) continue;
        // R * face_normal(f), read off R's column: this runs for every face of every module each step.
        const Eigen::Vector3d n = f % 2 == 0 ? Eigen::Vector3d(s.R.col(f / 2)) : Eigen::Vector3d(-s.R.col(f / 2));
        const Eigen::Vector3d r = half * n;  // centre -> face centre
        const double u = (s.v + s.w.cross(r)).dot(n);
        if (u <= 0.0) continue;  // the face moves away from the water in front of it
        const Eigen::Vector3d F = -drag_k * u * u * n;
        out.force += F;
        out.torque += r.cross(F);
    }

    // Rotational drag about the module's principal axes, counted per uncovered parallel face.
    const Eigen::Vector3d w_local = s.R.transpose() * s.w;
    const double rot_k = 0.5 * p.rho * area * p.c_t * half * half * half;
    Eigen::Vector3d t_local;
    for (int k = 0; k < 3; ++k) {
        int parallel_faces = 0;
        for (int f = 0; f < kFaces; ++f)
            if (f / 2 != k && !covered[f]) ++parallel_faces;
        t_local[k] = -parallel_faces * rot_k * w_local[k] * std::abs(w_local[k]);
    }
    out.torque += s.R * t_local;
    return out;
}

}  // namespace neubot
