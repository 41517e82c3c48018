// Face sensors, the thesis's future work (ch. 12: "a phototaxis technic", "sensory feedback to try to
// avoid obstacles"), read by the World every step from the modules' poses:
//   light      sum over the lights of I cos(angle) / d^2, d the distance from the face centre to the
//              light and angle that between the face's outward normal and the direction of the light;
//              0 from behind (cos <= 0) and, with occlusion, when a ray from the face centre to the light
//              hits anything first (another module, an obstacle, the seabed).
//   proximity  distance from the face centre along its outward normal to the nearest module, obstacle
//              or seabed, or the sensor's range when nothing is nearer.
// They read the modules' poses and the ray scene, nothing else of the World.
#pragma once

#include "neubot/module.hpp"
#include "neubot/ray_cast.hpp"
#include "neubot/spec.hpp"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace neubot {

// Closer than this the light reading stops growing (the sensor is not a point): it keeps I / d^2
// finite for a light on the face itself.
constexpr double kMinLightDistance = 0.01;  // [m]

// Where the light is at time t (its path interpolated linearly, clamped at the ends).
Eigen::Vector3d light_position(const LightSpec& light, double t);

// I cos(angle) / max(d, kMinLightDistance)^2 for a face at `centre` with outward unit `normal`; 0 from behind.
double light_reading(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, const Eigen::Vector3d& light,
                     double intensity);

class Sensors {
public:
    Sensors(const std::vector<SensorSpec>& sensors, const std::vector<LightSpec>& lights);
    int size() const { return static_cast<int>(sensors_.size()); }
    bool empty() const { return sensors_.empty(); }
    // Reads every sensor in the modules' current poses, the lights where they are at time t; the rays
    // see what `rays` holds (its modules those of `modules`, in order).
    void read(double t, const std::vector<std::unique_ptr<Module>>& modules, RayScene& rays);
    const std::vector<double>& values() const { return values_; }

private:
    std::vector<SensorSpec> sensors_;
    std::vector<bool> is_light_;
    std::vector<LightSpec> lights_;
    std::vector<Eigen::Vector3d> light_now_;  // the lights' positions at the last read
    std::vector<double> values_;
};

}  // namespace neubot
