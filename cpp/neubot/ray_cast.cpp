#include "neubot/ray_cast.hpp"

#include "neubot/ode_runtime.hpp"

#include <algorithm>
#include <mutex>

namespace neubot {
namespace {

// A sphere's radius is widened by this share before the cull, so that rounding cannot cull a true hit.
constexpr double kCullMargin = 1e-9;

struct Hit {
    dGeomID ray;
    Eigen::Vector3d from, dir;
    double nearest;
    bool placed = false;  // the ray geom is placed only for a ray that may hit something

    // Whether the segment from + s dir, 0 <= s <= nearest, passes through the sphere. The segment shrinks
    // with every hit, and a thing it misses lies farther than the nearest hit, so the order the things
    // come in cannot change the result.
    bool may_hit(const Eigen::Vector3d& centre, double radius) const {
        const Eigen::Vector3d rel = centre - from;
        const double s = std::clamp(rel.dot(dir), 0.0, nearest);
        const double r = radius * (1.0 + kCullMargin);
        return (rel - s * dir).squaredNorm() <= r * r;
    }

    void place() {
        if (placed) return;
        dGeomRaySetLength(ray, nearest);
        dGeomRaySet(ray, from.x(), from.y(), from.z(), dir.x(), dir.y(), dir.z());
        placed = true;
    }

    void test(dGeomID geom) {
        place();
        dContactGeom contact;
        // For a ray, ODE's contact depth is the distance from the ray's start to the hit point.
        if (dCollide(ray, geom, 1, &contact, sizeof(dContactGeom)) > 0)
            nearest = std::min(nearest, static_cast<double>(contact.depth));
    }
};

void near_ray(void* data, dGeomID a, dGeomID b) {  // a module's geoms, paired with the ray by ODE
    Hit& hit = *static_cast<Hit*>(data);
    hit.test(a == hit.ray ? b : a);
}

}  // namespace

void RayScene::add_plane(dGeomID plane) {
    dVector4 p;
    dGeomPlaneGetParams(plane, p);
    planes_.push_back({plane, Eigen::Vector3d(p[0], p[1], p[2]), p[3]});
}

void RayScene::add_obstacle(dGeomID box, const Eigen::Vector3d& centre, double radius) {
    obstacles_.push_back({box, centre, radius});
}

void RayScene::add_module(dGeomID space, double radius) {
    modules_.push_back({space, Eigen::Vector3d::Zero(), radius});
}

double RayScene::cast(const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double length, int skip) {
    const auto lock = meshes_ ? std::unique_lock<std::mutex>(trimesh_mutex()) : std::unique_lock<std::mutex>();
    Hit hit{ray_, from, dir, length};
    for (const Plane& p : planes_) {  // met if either end of the segment is at or below the plane
        const double start = p.normal.dot(from) - p.offset;
        if (start <= 0.0 || start + length * p.normal.dot(dir) <= 0.0) hit.test(p.geom);
    }
    for (const Target& o : obstacles_)
        if (hit.may_hit(o.centre, o.radius)) hit.test(o.geom);
    for (int k = 0; k < static_cast<int>(modules_.size()); ++k)
        if (k != skip && hit.may_hit(modules_[k].centre, modules_[k].radius)) {
            hit.place();
            dSpaceCollide2(ray_, modules_[k].geom, &hit, &near_ray);
        }
    return hit.nearest;
}

}  // namespace neubot
