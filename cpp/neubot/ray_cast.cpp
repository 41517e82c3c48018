#include "neubot/ray_cast.hpp"

#include "neubot/geom_tag.hpp"

#include <algorithm>

namespace neubot {
namespace {

struct Hit {
    dGeomID ray;
    int skip;
    double nearest;
    Eigen::Vector3d from, dir;
};

// Whether the segment from + s dir, 0 <= s <= length, meets the box (slab test). ODE pairs the ray with a
// module's space by their bounding boxes, and a long ray's box is large; this skips the spaces the ray
// passes by before their three boxes are each tested (bench_sensors: six proximity sensors went from
// +12.9% to +11.9% of a 6-module snake's step).
bool segment_meets_box(const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double length, const dReal* aabb) {
    double lo = 0.0, hi = length;
    for (int k = 0; k < 3; ++k) {
        const double min = aabb[2 * k], max = aabb[2 * k + 1];
        if (dir[k] == 0.0) {
            if (from[k] < min || from[k] > max) return false;
            continue;
        }
        double t0 = (min - from[k]) / dir[k], t1 = (max - from[k]) / dir[k];
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
        if (lo > hi) return false;
    }
    return true;
}

void near_ray(void* data, dGeomID a, dGeomID b) {
    Hit& hit = *static_cast<Hit*>(data);
    const dGeomID other = a == hit.ray ? b : a;
    if (module_of(other) == hit.skip && hit.skip >= 0) return;
    if (dGeomIsSpace(other)) {  // a module's own space: look at its geoms
        dReal aabb[6];
        dGeomGetAABB(other, aabb);
        if (segment_meets_box(hit.from, hit.dir, hit.nearest, aabb)) dSpaceCollide2(hit.ray, other, data, &near_ray);
        return;
    }
    dContactGeom contact;
    // For a ray, ODE's contact depth is the distance from the ray's start to the hit point.
    if (dCollide(hit.ray, other, 1, &contact, sizeof(dContactGeom)) > 0)
        hit.nearest = std::min(hit.nearest, static_cast<double>(contact.depth));
}

}  // namespace

double ray_cast(dSpaceID space, dGeomID ray, const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double length,
                int skip) {
    dGeomRaySetLength(ray, length);
    dGeomRaySet(ray, from.x(), from.y(), from.z(), dir.x(), dir.y(), dir.z());
    Hit hit{ray, skip, length, from, dir};
    dSpaceCollide2(ray, reinterpret_cast<dGeomID>(space), &hit, &near_ray);
    return hit.nearest;
}

}  // namespace neubot
