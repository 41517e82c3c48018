// The mutable physics of one episode: ODE world, collision space, modules, joints, motors and guards.
// Built from an EpisodeSpec, stepped, read, and thrown away (the model/state split of docs/architecture.md).
//
// Each step (thesis ch. 5 and 6): controller (setpoints, jets, polarities) -> undocking of repelling
// joints -> PID motors -> water, ballast, jets and external forces -> docking and magnets (when
// Settings.magnets; which faces dock and undock is docking.hpp's, the ODE joints the World's) -> contacts -> dWorldStep
// -> joint-break check -> guards -> sensors. dWorldStep is ODE's exact dense solve; QuickStep takes big clusters and
// heaps (dense_joints, dense_contacts) with ODE's random generator reset each step, so that results stay the same in
// every run; Settings.solver = tree solves dWorldStep's equations along the joint tree instead (tree_step.hpp).
#pragma once

#include "neubot/controllers/controller.hpp"
#include "neubot/docking.hpp"
#include "neubot/magnets.hpp"
#include "neubot/mesh_overlap.hpp"
#include "neubot/module.hpp"
#include "neubot/motor.hpp"
#include "neubot/ray_cast.hpp"
#include "neubot/sensors.hpp"
#include "neubot/spec.hpp"
#include "neubot/tree_step.hpp"

#include <ode/ode.h>

#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace neubot {

class World {
public:
    // Throws std::invalid_argument for a spec that cannot be built (bad indices, bad values).
    explicit World(const EpisodeSpec& spec);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // Pairs (i < j) of modules whose collision shapes interpenetrate at placement, docked pairs excepted
    // (thesis 11.3: modules stacked at placement).
    const std::vector<std::pair<int, int>>& overlapping_modules() const { return overlaps_; }
    // Modules whose collision shapes interpenetrate an obstacle or the seabed at placement (sorted): a
    // robot placed in a pillar would be flung out of it, which is no swimming either.
    const std::vector<int>& modules_in_environment() const { return in_environment_; }

    // Advances one time step. Afterwards status() tells whether the episode can go on.
    void step();
    // Ends the episode from outside its physics (the wall-clock budget), with this status.
    void stop(Status status, const std::string& detail) { end(status, detail); }

    double time() const { return t_; }
    long steps() const { return steps_; }
    // Contact points made over all steps so far (each a contact joint: 3 rows of the solve with friction).
    long contacts_made() const { return contacts_made_; }
    // Steps the tree step took (Settings.solver = tree); ODE took the others.
    long tree_steps() const { return tree_steps_; }
    long lcp_errors() const { return lcp_errors_; }  // steps whose dense LCP ODE could not solve (ode_runtime.hpp)
    Named<Status> status() const { return status_; }
    const std::vector<Event>& events() const { return events_; }

    int n_modules() const { return static_cast<int>(modules_.size()); }
    // Joints so far: those of the spec first, then one per dock, in order (the events say which).
    // Whether contacts between modules a and b are looked for: not when docked, parts of one rigid group,
    // or kept out of each other's reach by the one hinge between their groups (mark_out_of_reach).
    bool may_touch(int a, int b) const;
    int n_joints() const { return static_cast<int>(joints_.size()); }
    const Module& module(int i) const { return *modules_[i]; }
    // Jet thrusts and ring polarities as the controller last set them (thrusts before clamping).
    const Actuators& actuators() const { return actuators_; }
    // Hinge angle of joint j since placement (or docking); 0 for a rigid joint, NaN once broken or undocked.
    double joint_angle(int j) const;
    // Setpoint given to joint j in the last step (0 for rigid joints).
    double joint_setpoint(int j) const;
    // The controller's recordable signals (e.g. each oscillator's output).
    int n_signals() const { return controller_->signal_count(); }
    void signals(double* out) const { controller_->signals(out); }
    // The face sensors' readings in the current pose (RobotSpec::sensors order; sensors.hpp).
    const std::vector<double>& sensor_values() const { return sensors_.values(); }
    int n_sensors() const { return sensors_.size(); }

private:
    void build();
    std::vector<std::pair<int, int>> find_overlapping_modules();
    void release();
    static void near_callback(void* data, dGeomID a, dGeomID b);
    void collide(dGeomID a, dGeomID b);
    // False when no contact can be made in the current pose: no obstacle, every module's bounding sphere
    // above the seabed, and every pair that may_touch with its spheres apart (centres_ is its scratch).
    bool contacts_possible();
    // A contact between the bodies of c's two geoms, counted in step_contacts_: an ODE contact joint, or
    // with the tree step one of tree_contacts_.
    void make_contact(const dContact& c);
    void attach_contact(const dContact& c);
    // Steps with the tree step when it applies (and few_contacts); false, with the contacts made ODE
    // joints, when ODE must step instead.
    bool step_with_tree(bool few_contacts);
    bool docked(int a, int b) const { return docking_.docked(a, b); }
    void mark_out_of_reach(int joint);
    void unmark_out_of_reach(int joint);
    void build_joint(int index, const JointSpec& js);
    void break_overloaded_joints();
    // Destroys joint j and puts its faces back in the water and the magnet field; records `kind`.
    void detach(int j, EventKind kind, const std::string& detail);
    void dock_and_apply_magnets();
    void sense_joints();  // each unbroken hinge read once per step, for the controller and the record
    void apply_guards();
    void end(Status status, const std::string& detail);
    // Held around trimesh creation, collision and destruction (a no-op lock without a mesh).
    std::unique_lock<std::mutex> trimesh_lock() const;
    Placement placement(int module) const;
    // Runs ODE calls; an OdeError (see ode_runtime.hpp) ends the episode with status "ode_error".
    template <class F>
    bool ode_call(F&& f);

    EpisodeSpec spec_;
    WaterParams water_;
    dWorldID world_ = nullptr;
    dThreadingImplementationID threading_ = nullptr;
    // Joints that are ODE joints now (not broken, undocked, or inside a rigid group): what chooses the
    // step's solver (PhysicsSettings::dense_joints).
    int live_joints() const;
    dSpaceID space_ = nullptr;
    dJointGroupID contacts_ = nullptr;
    dGeomID seabed_ = nullptr;
    std::vector<dGeomID> obstacles_;
    dGeomID ray_ = nullptr;  // the sensors' ray, in no space
    RayScene rays_;          // what ray_ can hit
    std::vector<dTriMeshDataID> meshes_;
    std::vector<std::vector<double>> mesh_vertices_;  // ODE keeps pointers into these
    std::vector<std::unique_ptr<Module>> modules_;
    WorldJoints joints_;
    std::vector<PidMotor> motors_;
    std::vector<int> motor_joint_;   // joint index of each motor
    Docking docking_;                // docked pairs, the controller's motors (docking.hpp)
    std::vector<int> out_of_reach_;  // M x M: 1 + the joint whose hinge keeps the pair apart, or 0
    std::unique_ptr<Controller> controller_;
    bool actuates_ = false;                   // controller_->actuates(), asked once
    std::vector<double> angles_, setpoints_;  // per motor the controller drives (docking_.slot_motors())
    Actuators actuators_;
    MagnetParams magnets_;
    Sensors sensors_{{}, {}};

    // Probe mode: collide() records overlapping pairs instead of making contacts.
    bool probing_ = false;
    std::vector<std::pair<int, int>> probe_pairs_;
    std::vector<std::pair<int, int>> overlaps_;  // found at build time
    std::vector<int> in_environment_;            // found at build time too
    // Gather mode (PhysicsSettings::module_contacts): collide() collects one module pair's contacts.
    bool gathering_ = false;
    std::vector<dContact> pair_contacts_;

    std::unique_ptr<TreeStep> tree_;  // with Settings.solver = tree
    std::vector<TreeJoint> tree_joints_;
    std::vector<dContact> tree_contacts_;
    long tree_steps_ = 0;
    long lcp_errors_ = 0;

    std::vector<Eigen::Vector3d> centres_;  // the modules' centres, for contacts_possible
    int step_contacts_ = 0;                 // contact joints made in this step (PhysicsSettings::dense_contacts)
    long contacts_made_ = 0;
    double t_ = 0.0;
    long steps_ = 0;
    long guard_every_steps_ = 1;
    Named<Status> status_ = Status::ok;
    bool ode_failed_ = false;  // an ODE call threw: see release()
    std::vector<Event> events_;
};

}  // namespace neubot
