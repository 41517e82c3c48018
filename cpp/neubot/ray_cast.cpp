#include "neubot/ray_cast.hpp"

#include "neubot/geom_tag.hpp"

#include <algorithm>

namespace neubot {
namespace {

struct Hit {
    dGeomID ray;
    int skip;
    double nearest;
};

void near_ray(void* data, dGeomID a, dGeomID b) {
    Hit& hit = *static_cast<Hit*>(data);
    const dGeomID other = a == hit.ray ? b : a;
    if (module_of(other) == hit.skip && hit.skip >= 0) return;
    if (dGeomIsSpace(other)) {  // a module's own space: look at its geoms
        dSpaceCollide2(hit.ray, other, data, &near_ray);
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
    Hit hit{ray, skip, length};
    dSpaceCollide2(ray, reinterpret_cast<dGeomID>(space), &hit, &near_ray);
    return hit.nearest;
}

}  // namespace neubot
