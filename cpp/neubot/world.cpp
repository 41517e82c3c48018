#include "neubot/world.hpp"

#include "neubot/check_spec.hpp"
#include "neubot/contact_patch.hpp"
#include "neubot/cube_module.hpp"
#include "neubot/geom_tag.hpp"
#include "neubot/mesh_overlap.hpp"
#include "neubot/ode_eigen.hpp"
#include "neubot/ode_runtime.hpp"
#include "neubot/propulsion.hpp"
#include "neubot/rigid_group.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <unordered_set>

namespace neubot {
namespace {

constexpr int kMaxContacts = 4;
// Per-step emergency bound: far past any motion of a swimming robot, reached only on the way to a
// numerical blow-up, which it stops before ODE's assertions can abort the process.
constexpr double kRunawaySpeed = 1e3;

bool finite(const dReal* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Where a World whose ODE call threw leaves its objects (see release()): kept, so never freed twice or
// reported as leaks, and never touched again.
void abandon(void* p) {
    static std::mutex mutex;
    static auto* kept = new std::vector<void*>;  // never destroyed: reachable to the end of the process
    std::lock_guard<std::mutex> lock(mutex);
    kept->push_back(p);
}

// Whether two bounding spheres (centres ca, cb; radii ra, rb) are apart: no contact is looked for then.
bool spheres_apart(const Eigen::Vector3d& ca, double ra, const Eigen::Vector3d& cb, double rb) {
    const double r = ra + rb;
    return (ca - cb).squaredNorm() > r * r;
}

}  // namespace

World::World(const EpisodeSpec& spec) : spec_(spec) {
    check_spec(spec_);
    try {
        build();
    } catch (const OdeError&) {
        ode_failed_ = true;  // see release()
        release();
        throw;
    } catch (...) {  // a spec that fails half-way (e.g. a bad controller) must not leak the ODE objects
        release();
        throw;
    }
}

void World::build() {
    const PhysicsSettings& s = spec_.settings;
    water_ = WaterParams{s.rho, s.g, s.c_d, s.c_t};

    world_ = dWorldCreate();
    // ODE's default stepping implementation is one object shared by every world in the process; worlds
    // stepped on different threads would race on it. Each world gets its own (single-threaded) one.
    threading_ = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
    dWorldSetGravity(world_, 0, 0, -s.g);
    dWorldSetCFM(world_, s.world_cfm);
    dWorldSetERP(world_, s.world_erp);
    dWorldSetQuickStepNumIterations(world_, s.quick_iterations);
    // With magnets on, scenes of many lone modules are expected: a hash space keeps collision ~linear in
    // the number of modules. Without, the simple space of Part II (its pair order fixes the reference runs).
    space_ = s.magnets ? dHashSpaceCreate(nullptr) : dSimpleSpaceCreate(nullptr);
    contacts_ = dJointGroupCreate(0);
    if (s.seabed) {
        seabed_ = dCreatePlane(space_, 0, 0, 1, s.seabed_z);
        dGeomSetData(seabed_, nullptr);
    }

    const int m = static_cast<int>(spec_.robot.modules.size());
    const MeshSpec& mesh = spec_.robot.mesh;
    auto lock = trimesh_lock();
    for (int i = 0; i < m; ++i) {
        const ModuleSpec& ms = spec_.robot.modules[i];
        dTriMeshDataID data = nullptr;
        if (!mesh.empty()) {  // the mesh is in units of the side: scale it per module
            mesh_vertices_.emplace_back(mesh.vertices);
            for (double& x : mesh_vertices_.back()) x *= ms.side;
            data = dGeomTriMeshDataCreate();
            dGeomTriMeshDataBuildDouble(data, mesh_vertices_.back().data(), 3 * sizeof(double),
                                        static_cast<int>(mesh.vertices.size() / 3), mesh.triangles.data(),
                                        static_cast<int>(mesh.triangles.size()), 3 * sizeof(int));
            meshes_.push_back(data);
        }
        modules_.push_back(std::make_unique<CubeModule>(world_, space_, ms, s.box_ratio, data));
        void* tag = module_tag(i);
        dGeomSetData(reinterpret_cast<dGeomID>(modules_.back()->space()), tag);
        for (dGeomID g : modules_.back()->geoms()) dGeomSetData(g, tag);
    }

    for (const ObstacleSpec& o : spec_.obstacles) {  // no body: fixed in the world; data 0: the environment
        obstacles_.push_back(dCreateBox(space_, o.size[0], o.size[1], o.size[2]));
        dGeomSetPosition(obstacles_.back(), o.position[0], o.position[1], o.position[2]);
        const dQuaternion q{o.orientation[0], o.orientation[1], o.orientation[2], o.orientation[3]};
        dGeomSetQuaternion(obstacles_.back(), q);
        dGeomSetData(obstacles_.back(), nullptr);
    }

    docking_ = Docking(m, latch_steps_for(s.dt));
    for (const JointSpec& js : spec_.robot.joints) docking_.set_docked(js.parent, js.child, true);
    if (lock) lock.unlock();                 // the probe takes it again
    overlaps_ = find_overlapping_modules();  // before merging: ODE never pairs the geoms of one body
    if (s.merge_rigid) {
        if (lock.mutex()) lock.lock();  // the geoms move onto the group's body
        merge_rigid_groups(world_, rigid_groups(m, spec_.robot.joints), modules_);
        if (lock) lock.unlock();  // the sensors' first read below takes it for each ray
    }
    joints_.resize(spec_.robot.joints.size());
    for (std::size_t j = 0; j < spec_.robot.joints.size(); ++j) build_joint(static_cast<int>(j), spec_.robot.joints[j]);
    if (s.solver == Solver::tree) {
        std::vector<dBodyID> bodies;  // each body once, in module order: a rigid group's modules share theirs
        std::unordered_set<dBodyID> seen;
        for (const auto& m : modules_)
            if (seen.insert(m->body()).second) bodies.push_back(m->body());
        tree_ = std::make_unique<TreeStep>(std::move(bodies));
    }
    out_of_reach_.assign(static_cast<std::size_t>(m) * m, 0);
    for (std::size_t j = 0; j < joints_.size(); ++j) mark_out_of_reach(static_cast<int>(j));
    docking_.drive_motors(static_cast<int>(motors_.size()));
    sense_joints();

    controller_ = make_controller(spec_.robot.controller, static_cast<int>(motors_.size()), spec_.robot.sensors);
    actuates_ = controller_->actuates();
    angles_.assign(motors_.size(), 0.0);
    setpoints_.assign(motors_.size(), 0.0);
    magnets_ = MagnetParams(s);
    actuators_.thrust.assign(m, JetThrust{});
    actuators_.polarity.clear();
    for (const ModuleSpec& ms : spec_.robot.modules) actuators_.polarity.push_back(ms.polarity);
    guard_every_steps_ = std::max(1L, std::lround(s.guard_interval / s.dt));
    sensors_ = Sensors(spec_.robot.sensors, spec_.lights);
    if (!sensors_.empty()) {
        ray_ = dCreateRay(nullptr, 1.0);
        dGeomRaySetClosestHit(ray_, 1);  // a mesh may be hit several times: keep the nearest
        rays_ = RayScene(ray_, !spec_.robot.mesh.empty());
        if (seabed_) rays_.add_plane(seabed_);
        for (std::size_t k = 0; k < obstacles_.size(); ++k) {
            const ObstacleSpec& o = spec_.obstacles[k];
            const Eigen::Vector3d size(o.size[0], o.size[1], o.size[2]);
            rays_.add_obstacle(obstacles_[k], Eigen::Vector3d(o.position[0], o.position[1], o.position[2]),
                               0.5 * size.norm());
        }
        for (const auto& module : modules_)
            rays_.add_module(reinterpret_cast<dGeomID>(module->space()), module->bounding_radius());
        sensors_.read(t_, modules_, rays_);
    }
}

World::~World() { release(); }

void World::release() {
    if (ode_failed_) {
        // ODE threw out of the middle of a call: its internal state (job lists, locked spaces) is not
        // consistent, and destroying it would assert again, in a destructor. Keep it instead, reachable
        // and never used again (a last resort that the bounds and guards keep out of reach).
        for (auto& m : modules_) abandon(m.release());
        for (dTriMeshDataID d : meshes_) abandon(d);
        for (void* p : {static_cast<void*>(world_), static_cast<void*>(space_), static_cast<void*>(contacts_),
                        static_cast<void*>(seabed_), static_cast<void*>(threading_), static_cast<void*>(ray_)})
            abandon(p);
        for (dGeomID g : obstacles_) abandon(g);
        return;
    }
    const auto lock = trimesh_lock();
    modules_.clear();  // geoms and bodies first, then what they point into
    for (dTriMeshDataID d : meshes_) dGeomTriMeshDataDestroy(d);
    meshes_.clear();
    if (seabed_) dGeomDestroy(seabed_);
    for (dGeomID g : obstacles_) dGeomDestroy(g);
    obstacles_.clear();
    if (ray_) dGeomDestroy(ray_);
    ray_ = nullptr;
    if (contacts_) dJointGroupDestroy(contacts_);
    if (space_) dSpaceDestroy(space_);
    if (world_) dWorldDestroy(world_);  // also destroys the joints
    if (threading_) dThreadingFreeImplementation(threading_);
    seabed_ = nullptr;
    contacts_ = nullptr;
    space_ = nullptr;
    world_ = nullptr;
    threading_ = nullptr;
}

void World::build_joint(int index, const JointSpec& js) {
    Module& parent = *modules_[js.parent];
    Module& child = *modules_[js.child];
    if (parent.covered()[js.parent_face] || child.covered()[js.child_face])
        throw std::invalid_argument("joint " + std::to_string(index) + ": a face already holds another module");
    WorldJoint& joint = joints_[index];
    joint.spec = js;
    if (js.actuated && parent.body() == child.body())
        throw std::invalid_argument("joint " + std::to_string(index) +
                                    ": a hinge between two modules that rigid joints already hold together");
    if (js.actuated) {
        // A hinge about the parent face's outward normal, through the centre of the docked faces (ch. 3.1.2).
        joint.id = dJointCreateHinge(world_, nullptr);
        dJointAttach(joint.id, parent.body(), child.body());
        const Eigen::Vector3d anchor = parent.face_centre_world(js.parent_face);
        const Eigen::Vector3d axis = parent.face_normal_world(js.parent_face);
        dJointSetHingeAnchor(joint.id, anchor.x(), anchor.y(), anchor.z());
        dJointSetHingeAxis(joint.id, axis.x(), axis.y(), axis.z());
        joint.frames = hinge_frames(parent.body(), child.body(), anchor, axis);
        joint.motor = static_cast<int>(motors_.size());
        motors_.emplace_back(joint.id, spec_.settings);
        motor_joint_.push_back(index);
    } else if (!spec_.settings.merge_rigid) {
        joint.id = dJointCreateFixed(world_, nullptr);
        dJointAttach(joint.id, parent.body(), child.body());
        dJointSetFixed(joint.id);
        joint.frames = fixed_frames(parent.body(), child.body());
    }
    if (joint.id) dJointSetFeedback(joint.id, &joint.feedback);
    parent.set_covered(js.parent_face, true);
    child.set_covered(js.child_face, true);
    docking_.set_docked(js.parent, js.child, true);
}

// Across one hinge, each module of the child's rigid group turns about the hinge's axis relative to each
// module of the parent's group, nothing else: its centre keeps its height h along the axis and its
// distance r from it. The centres therefore never come closer than hypot(h_a - h_b, r_a - r_b), and a
// pair whose bounding spheres stay further apart than that cannot touch while the hinge holds. (Modules
// further apart in the tree move with several joints and are always tested: a robot folds onto itself.)
void World::mark_out_of_reach(int j) {
    const WorldJoint& joint = joints_[j];
    if (!joint.spec.actuated) return;
    const Module& parent = *modules_[joint.spec.parent];
    const Module& child = *modules_[joint.spec.child];
    const Eigen::Vector3d anchor = parent.face_centre_world(joint.spec.parent_face);
    const Eigen::Vector3d axis = parent.face_normal_world(joint.spec.parent_face);
    auto cylindrical = [&](const Module& m) {
        const Eigen::Vector3d d = m.centre() - anchor;
        const double h = d.dot(axis);
        return Eigen::Vector2d(h, (d - h * axis).norm());
    };
    const int m = n_modules();
    for (int a = 0; a < m; ++a) {
        if (modules_[a]->body() != parent.body()) continue;
        for (int b = 0; b < m; ++b) {
            if (modules_[b]->body() != child.body() || docked(a, b)) continue;
            const double reach = modules_[a]->bounding_radius() + modules_[b]->bounding_radius();
            if ((cylindrical(*modules_[a]) - cylindrical(*modules_[b])).norm() > reach)
                out_of_reach_[a * m + b] = out_of_reach_[b * m + a] = j + 1;
        }
    }
}

void World::unmark_out_of_reach(int j) {
    for (int& held : out_of_reach_)
        if (held == j + 1) held = 0;
}

bool World::may_touch(int a, int b) const {
    return a != b && !docked(a, b) && out_of_reach_[a * n_modules() + b] == 0 &&
           modules_[a]->body() != modules_[b]->body();
}

bool World::contacts_possible() {
    if (!obstacles_.empty()) return true;
    const int m = n_modules();
    centres_.resize(m);
    for (int a = 0; a < m; ++a) centres_[a] = modules_[a]->centre();
    if (seabed_) {
        // A box or mesh vertex lies within its module's bounding sphere; the margin (a millionth of a side)
        // covers the rounding of ODE's own vertex positions.
        const double z = spec_.settings.seabed_z;
        for (int a = 0; a < m; ++a)
            if (centres_[a].z() - modules_[a]->bounding_radius() <= z + 1e-6 * modules_[a]->side()) return true;
    }
    for (int a = 0; a < m; ++a)  // collide()'s own tests of each pair of modules
        for (int b = a + 1; b < m; ++b)
            if (!spheres_apart(centres_[a], modules_[a]->bounding_radius(), centres_[b],
                               modules_[b]->bounding_radius()) &&
                may_touch(a, b))
                return true;
    return false;
}

double World::joint_angle(int j) const {
    const WorldJoint& joint = joints_[j];
    if (joint.broken) return std::nan("");
    return joint.motor >= 0 ? motors_[joint.motor].angle() : 0.0;
}

double World::joint_setpoint(int j) const {
    const WorldJoint& joint = joints_[j];
    const int slot = joint.motor >= 0 ? docking_.slot(joint.motor) : -1;
    return slot >= 0 ? setpoints_[slot] : 0.0;
}

void World::near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->collide(a, b); }

void World::collide(dGeomID a, dGeomID b) {
    const int ia = module_of(a), ib = module_of(b);
    if (ia == ib) return;                              // parts of one module (or two planes)
    if (ia >= 0 && ib >= 0 && docked(ia, ib)) return;  // docked faces touch by construction
    // Modules of one rigid group cannot push each other (ODE's own test would skip their geoms later);
    // nor can pairs that one hinge keeps apart. Both are known only once the joints are built: the
    // probe for modules stacked at placement runs before, with docked pairs alone left out.
    if (ia >= 0 && ib >= 0 && !probing_ && !may_touch(ia, ib)) return;
    if (dGeomIsSpace(a) || dGeomIsSpace(b)) {  // a module's space: look at its geoms
        if (ia >= 0 && ib >= 0) {              // unless their bounding spheres are apart
            if (spheres_apart(modules_[ia]->centre(), modules_[ia]->bounding_radius(), modules_[ib]->centre(),
                              modules_[ib]->bounding_radius()))
                return;
            if (probing_ && !spec_.robot.mesh.empty()) {  // OPCODE cannot tell (mesh_overlap.hpp)
                if (meshes_overlap(spec_.robot.mesh, placement(ia), placement(ib)))
                    probe_pairs_.emplace_back(std::min(ia, ib), std::max(ia, ib));
                return;
            }
        }
        const int keep = spec_.settings.module_contacts;
        if (ia < 0 || ib < 0 || probing_ || keep == 0) {
            dSpaceCollide2(a, b, this, &World::near_callback);
            return;
        }
        pair_contacts_.clear();  // gathered by the calls below, then thinned to `keep` (contact_patch.hpp)
        gathering_ = true;
        dSpaceCollide2(a, b, this, &World::near_callback);
        gathering_ = false;
        const int found = static_cast<int>(pair_contacts_.size());
        const int kept = spread_contacts(pair_contacts_, keep);
        for (int k = 0; k < kept; ++k) {
            dContact& c = pair_contacts_[k];
            c.surface.soft_cfm *= static_cast<double>(kept) / found;
            make_contact(c);
        }
        return;
    }
    dContact contact[kMaxContacts];
    const int n = dCollide(a, b, kMaxContacts, &contact[0].geom, sizeof(dContact));
    if (n == 0) return;
    if (probing_) {
        // Neighbours that merely touch are not stacked: require a real interpenetration.
        const double side = ia < 0   ? modules_[ib]->side()
                            : ib < 0 ? modules_[ia]->side()
                                     : std::min(modules_[ia]->side(), modules_[ib]->side());
        for (int k = 0; k < n; ++k)
            if (contact[k].geom.depth > 1e-3 * side) {
                if (ia >= 0 && ib >= 0)
                    probe_pairs_.emplace_back(std::min(ia, ib), std::max(ia, ib));
                else  // a module in an obstacle or the seabed
                    in_environment_.push_back(std::max(ia, ib));
                return;
            }
        return;
    }
    const PhysicsSettings& s = spec_.settings;
    for (int k = 0; k < n; ++k) {
        dSurfaceParameters& sp = contact[k].surface;
        sp.mode = dContactSoftCFM | dContactSoftERP | dContactApprox1;
        sp.mu = s.module_mu;
        sp.soft_cfm = s.module_cfm;
        sp.soft_erp = s.module_erp;
        if (s.module_bounce > 0) {
            sp.mode |= dContactBounce;
            sp.bounce = s.module_bounce;
            sp.bounce_vel = 0.01;
        }
        if (gathering_)
            pair_contacts_.push_back(contact[k]);
        else
            make_contact(contact[k]);
    }
}

void World::make_contact(const dContact& c) {
    if (tree_)
        tree_contacts_.push_back(c);  // an ODE joint only if the tree step declines (step_with_tree)
    else
        attach_contact(c);
    ++step_contacts_;
}

void World::attach_contact(const dContact& c) {
    dJointAttach(dJointCreateContact(world_, contacts_, &c), dGeomGetBody(c.geom.g1), dGeomGetBody(c.geom.g2));
}

bool World::step_with_tree(bool few_contacts) {
    tree_joints_.clear();
    for (WorldJoint& j : joints_)
        if (j.id) tree_joints_.push_back(TreeJoint{j.id, &j.frames, &j.feedback});
    // A heap past dense_contacts goes to QuickStep, as it would without the tree.
    const bool stepped = few_contacts && tree_->step(world_, tree_joints_, tree_contacts_, spec_.settings.dt);
    if (stepped)
        ++tree_steps_;
    else
        for (const dContact& c : tree_contacts_) attach_contact(c);
    tree_contacts_.clear();
    return stepped;
}

std::vector<std::pair<int, int>> World::find_overlapping_modules() {
    probing_ = true;
    probe_pairs_.clear();
    in_environment_.clear();
    ode_call([&] {
        const auto lock = trimesh_lock();
        dSpaceCollide(space_, this, &World::near_callback);
    });
    probing_ = false;
    std::sort(in_environment_.begin(), in_environment_.end());
    in_environment_.erase(std::unique(in_environment_.begin(), in_environment_.end()), in_environment_.end());
    std::sort(probe_pairs_.begin(), probe_pairs_.end());
    probe_pairs_.erase(std::unique(probe_pairs_.begin(), probe_pairs_.end()), probe_pairs_.end());
    return probe_pairs_;
}

Placement World::placement(int i) const {
    const BodyState s = modules_[i]->state();
    return Placement{s.x, s.R, modules_[i]->side()};
}

std::unique_lock<std::mutex> World::trimesh_lock() const {
    return spec_.robot.mesh.empty() ? std::unique_lock<std::mutex>() : std::unique_lock<std::mutex>(trimesh_mutex());
}

template <class F>
bool World::ode_call(F&& f) {
    try {
        f();
        return true;
    } catch (const OdeError& e) {
        ode_failed_ = true;
        end(Status::ode_error, e.what());
        return false;
    }
}

void World::end(Status status, const std::string& detail) {
    status_ = status;
    events_.push_back(Event{t_, event_kind(status), -1, detail});
}

void World::step() {
    if (status_ != Status::ok) return;
    const double dt = spec_.settings.dt;

    const PhysicsSettings& s = spec_.settings;
    const std::vector<int>& slot_motors = docking_.slot_motors();
    for (std::size_t k = 0; k < slot_motors.size(); ++k) {
        const int motor = slot_motors[k];
        angles_[k] = joints_[motor_joint_[motor]].broken ? 0.0 : motors_[motor].angle();
    }
    ControllerInput in;  // by name: other inputs (sensors) may join the struct
    in.t = t_;
    in.dt = dt;
    in.angles = &angles_;
    in.modules = &modules_;
    in.polarity = &actuators_.polarity;
    in.sensors = &sensors_.values();
    controller_->setpoints(in, setpoints_);
    controller_->actuate(in, actuators_);
    if (steps_ == 0 || actuates_)
        for (int j : docking_.repelling(joints_, actuators_.polarity))
            detach(j, EventKind::undock, "repelling polarity");
    for (std::size_t k = 0; k < motors_.size(); ++k) {
        if (joints_[motor_joint_[k]].broken) continue;
        const int slot = docking_.slot(static_cast<int>(k));
        if (slot < 0) {  // made by a dock the controller did not adopt: holds the docking angle
            motors_[k].drive(0.0);
            continue;
        }
        const double torque = controller_->torque(static_cast<std::size_t>(slot));
        if (!std::isnan(torque)) {
            motors_[k].push(torque);
            continue;
        }
        const double setpoint = setpoints_[slot];
        if (!std::isfinite(setpoint)) return end(Status::nan, "controller gave a non-finite setpoint");
        // A setpoint this far out would make the motor's target rate overflow inside ODE.
        if (std::abs(setpoint) > bounds::kMaxSetpoint) return end(Status::unstable, "controller setpoint runs away");
        motors_[k].drive(setpoint);
    }

    for (int i = 0; i < n_modules(); ++i) {
        const Module& m = *modules_[i];
        Wrench w = m.environment_wrench(water_);
        const JetThrust& thrust = actuators_.thrust[i];
        // Thrust starts at 0 and only a controller that actuates sets it.
        const bool jets = actuates_ && std::any_of(thrust.begin(), thrust.end(), [](double t) { return t != 0.0; });
        if (jets || s.ballast > 0) {  // nothing is added otherwise: Part II runs stay bit for bit
            const BodyState state = m.state();
            if (s.ballast > 0) w.torque += ballast_torque(state, m.mass(), s.g, s.ballast);
            if (jets) {
                const Wrench j = jet_wrench(state, m.side(), thrust, s.jet_max_thrust);
                w.force += j.force;
                w.torque += j.torque;
            }
        }
        // Debian's ODE aborts on NaN input: check before anything reaches it.
        if (!finite(w.force) || !finite(w.torque)) return end(Status::nan, "non-finite water or jet force");
        m.add_wrench(w);  // at the module's centre, which is not its body's in a rigid group
    }
    if (s.magnets) {
        dock_and_apply_magnets();
        if (status_ != Status::ok) return;
    }

    const bool stepped = ode_call([&] {
        {
            const auto lock = trimesh_lock();
            // After a step without contacts, ask first whether any can be made: when collide() would
            // refuse every pair, ODE's pair loop and its calls are skipped (net, 1.4 % of a swimming
            // 6-module snake's step) and only its bookkeeping is done (dSpaceClean: the geoms' boxes and
            // their order in the space, as a collide leaves them), so that nothing else changes.
            const bool touched = step_contacts_ > 0;
            step_contacts_ = 0;
            if (touched || contacts_possible())
                dSpaceCollide(space_, this, &World::near_callback);
            else
                dSpaceClean(space_);
        }
        const bool few_contacts = s.dense_contacts == 0 || step_contacts_ <= s.dense_contacts;
        if (tree_ && step_with_tree(few_contacts)) {
            // stepped along the joint tree (tree_step.hpp), in time linear in the joints
        } else if (live_joints() <= s.dense_joints && few_contacts) {
            take_lcp_errors();
            dWorldStep(world_, dt);
            if (take_lcp_errors() > 0) ++lcp_errors_;
        } else {
            // A big docked cluster or a heap: the dense solve's cost grows with the cube of its constraint
            // rows (6 a joint, 3 a contact; a 64-module lattice took 61 ms a step, a heap of 64 lone
            // modules 270-560), QuickStep's with the rows. The joints choose for a robot, whose solver should
            // not change with its pose; contacts only when a scene asks (dense_contacts, for heaps).
            // QuickStep shuffles the constraints with ODE's one global random generator: reset per step
            // and held by one world at a time, its order is the same in every run, whatever the threads
            // (docs/physics.md).
            static std::mutex quick_step;
            const std::lock_guard<std::mutex> lock(quick_step);
            dRandSetSeed(0);
            dWorldQuickStep(world_, dt);
        }
        dJointGroupEmpty(contacts_);
    });
    if (!stepped) return;
    t_ = static_cast<double>(++steps_) * dt;
    contacts_made_ += step_contacts_;

    break_overloaded_joints();
    if (status_ != Status::ok) return;
    sense_joints();
    apply_guards();
    // Read for the next step's controller and for recording; only a finite state may reach a ray test.
    if (status_ == Status::ok && !sensors_.empty()) sensors_.read(t_, modules_, rays_);
}

int World::live_joints() const {
    int n = 0;
    for (const WorldJoint& j : joints_) n += j.id != nullptr;
    return n;
}

void World::sense_joints() {
    for (std::size_t k = 0; k < motors_.size(); ++k)
        if (!joints_[motor_joint_[k]].broken) motors_[k].sense();
}

void World::break_overloaded_joints() {
    // Joints hold until joint_break_after: a task may let a gait start up unchecked (issue 17 measures
    // the start-up's loads apart from the swimming's).
    const double limit = spec_.settings.joint_force_limit;
    if (t_ < spec_.settings.joint_break_after || std::isinf(limit)) return;  // inf: joints that do not break
    if (docking_.latching(steps_)) return;  // the impulse of a dock is not a load (docking.hpp)
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        WorldJoint& joint = joints_[j];
        if (joint.broken || !joint.id) continue;  // no ODE joint: a rigid group's, which cannot break
        // f1: the force the joint applies on its body 1, the parent; pulling it towards the child (along
        // the parent face's outward normal) is what holds the two modules together.
        const dReal* f = joint.feedback.f1;
        const double force = spec_.settings.joint_break == JointBreak::total
                                 ? std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])
                                 : vec(f).dot(modules_[joint.spec.parent]->face_normal_world(joint.spec.parent_face));
        if (!(force > limit)) continue;  // NaN is left to the guards
        // Thesis 6.4: "in case of a too strong force which separates the modules, we break the joint".
        detach(static_cast<int>(j), EventKind::joint_broken, "force " + std::to_string(force) + " N");
        // Its outcome is fixed (a task that fails a robot with a broken joint): the rest would be wasted.
        if (spec_.end_when_broken) return end(Status::broken, "joint " + std::to_string(j) + " broke");
    }
}

void World::detach(int j, EventKind kind, const std::string& detail) {
    WorldJoint& joint = joints_[j];
    dJointDestroy(joint.id);
    joint.id = nullptr;
    joint.broken = true;
    const JointSpec& js = joint.spec;
    modules_[js.parent]->set_covered(js.parent_face, false);
    modules_[js.child]->set_covered(js.child_face, false);
    docking_.set_docked(js.parent, js.child, false);
    unmark_out_of_reach(j);
    Event e{t_, kind, j, detail};
    e.modules = {js.parent, js.child};
    e.faces = {js.parent_face, js.child_face};
    events_.push_back(e);
}

void World::dock_and_apply_magnets() {
    const PhysicsSettings& s = spec_.settings;
    const std::vector<std::pair<int, int>> pairs =
        near_pairs(modules_, std::max(2.0 * s.magnet_range, s.dock_distance));
    for (const DockCandidate& c : docking_.new_docks(modules_, actuators_.polarity, pairs, s)) {
        const int index = n_joints();
        joints_.emplace_back();
        const JointSpec js{c.a, c.face_a, c.b, c.face_b, true};
        Event e{t_, EventKind::dock, index, ""};
        e.offset = dock_offset(*modules_[c.a], c.face_a, *modules_[c.b], c.face_b);
        build_joint(index, js);
        docking_.docked_at(steps_);
        if (docking_.link_docked_motor(joints_, index, *controller_)) {  // the controller drives it as its last
            angles_.push_back(0.0);
            setpoints_.push_back(0.0);
        }
        e.modules = {c.a, c.b};
        e.faces = {c.face_a, c.face_b};
        events_.push_back(e);
    }
    if (!apply_magnets(modules_, actuators_.polarity, pairs, magnets_)) end(Status::nan, "non-finite magnet force");
}

void World::apply_guards() {
    const bool periodic = steps_ % guard_every_steps_ == 0;
    const double max_w = spec_.settings.max_angular_speed;
    for (int i = 0; i < n_modules(); ++i) {
        const dBodyID b = modules_[i]->body();
        const dReal* w = dBodyGetAngularVel(b);
        const dReal* v = dBodyGetLinearVel(b);
        if (!finite(dBodyGetPosition(b), 3) || !finite(dBodyGetQuaternion(b), 4) || !finite(v, 3) || !finite(w, 3))
            return end(Status::nan, "module " + std::to_string(i) + " has a non-finite state");
        const double speed_w = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        const double speed_v = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (speed_w > kRunawaySpeed || speed_v > kRunawaySpeed)
            return end(Status::unstable, "module " + std::to_string(i) + " runs away");
        // A module this far below the seabed went through it (heavier than its contacts can hold).
        if (periodic && spec_.settings.seabed && dBodyGetPosition(b)[2] < spec_.settings.seabed_z - modules_[i]->side())
            return end(Status::sunk, "module " + std::to_string(i) + " fell through the seabed");
        // Thesis 11.3: every simulated second, excessive angular velocity ends the episode.
        if (periodic && speed_w > max_w)
            return end(Status::unstable,
                       "module " + std::to_string(i) + " spins at " + std::to_string(speed_w) + " rad/s");
    }
}

}  // namespace neubot
