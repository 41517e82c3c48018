#include "neubot/sensors.hpp"

#include <algorithm>
#include <iterator>

namespace neubot {

Eigen::Vector3d light_position(const LightSpec& light, double t) {
    const auto& ts = light.times;
    const auto at = [&](std::size_t k) {
        return Eigen::Vector3d(light.points[k][0], light.points[k][1], light.points[k][2]);
    };
    if (ts.empty()) return {light.position[0], light.position[1], light.position[2]};
    if (t <= ts.front()) return at(0);
    if (t >= ts.back()) return at(ts.size() - 1);
    const std::size_t k = std::distance(ts.begin(), std::upper_bound(ts.begin(), ts.end(), t));  // ts[k-1] <= t < ts[k]
    const double u = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
    return (1.0 - u) * at(k - 1) + u * at(k);
}

double light_reading(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, const Eigen::Vector3d& light,
                     double intensity) {
    const Eigen::Vector3d to_light = light - centre;
    const double r = to_light.norm();
    const double d = std::max(r, kMinLightDistance);
    if (r == 0.0) return intensity / (d * d);  // on the face centre: no direction, full light
    const double cosine = normal.dot(to_light) / r;
    return cosine > 0.0 ? intensity * cosine / (d * d) : 0.0;
}

Sensors::Sensors(const std::vector<SensorSpec>& sensors, const std::vector<LightSpec>& lights)
    : sensors_(sensors), lights_(lights), light_now_(lights.size()), values_(sensors.size(), 0.0) {
    for (const SensorSpec& s : sensors_) is_light_.push_back(s.kind == SensorKind::light);
}

void Sensors::read(double t, const std::vector<std::unique_ptr<Module>>& modules, RayScene& rays) {
    bool placed = false;  // the modules' centres, given to the scene once for all the rays, if any is cast
    const auto ray_distance = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double length, int skip) {
        if (!placed)
            for (std::size_t k = 0; k < modules.size(); ++k)
                rays.move_module(static_cast<int>(k), modules[k]->centre());
        placed = true;
        return rays.cast(from, dir, length, skip);
    };
    for (std::size_t l = 0; l < lights_.size(); ++l) light_now_[l] = light_position(lights_[l], t);
    for (std::size_t k = 0; k < sensors_.size(); ++k) {
        const SensorSpec& s = sensors_[k];
        const Module& m = *modules[s.module];
        const Eigen::Vector3d centre = m.face_centre_world(s.face);
        const Eigen::Vector3d normal = m.face_normal_world(s.face);
        if (!is_light_[k]) {
            values_[k] = ray_distance(centre, normal, s.range, s.module);
            continue;
        }
        double sum = 0.0;
        for (std::size_t l = 0; l < lights_.size(); ++l) {
            const double reading = light_reading(centre, normal, light_now_[l], lights_[l].intensity);
            if (reading > 0.0 && s.occlusion) {
                const Eigen::Vector3d to_light = light_now_[l] - centre;
                const double d = to_light.norm();
                if (d > 0.0 && ray_distance(centre, to_light / d, d, s.module) < d) continue;  // in shadow
            }
            sum += reading;
        }
        values_[k] = sum;
    }
}

}  // namespace neubot
