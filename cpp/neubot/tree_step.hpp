// The tree step (PhysicsSettings::solver = tree): one time step of ODE's model, solved along the joint tree.
//
// dWorldStep writes every constraint row of an island into one dense matrix A = J M^-1 J^T + CFM/h and
// factorises it: cubic in the rows (6 a hinge, 3 a contact point), 55 % of a 15-module chain's step. A
// robot of the thesis is a tree of bodies and joints, and the same system written with the bodies'
// velocities kept as unknowns,
//
//     [ M   J^T ] [ u  ]   [ f                ]
//     [ J  -S   ] [ -l ] = [ (c - J v) / h    ]     S = CFM / h,  v' = v + h u,  l the joint forces,
//
// has the tree's shape: eliminated leaves first, it factorises block by block with no fill-in, in time
// linear in the bodies (Baraff, "Linear-time dynamics using Lagrange multipliers", SIGGRAPH 1996). Each
// joint is one 6-row block (a hinge's five rows and its motor row; a sixth row of zeros when the motor
// is off), each body one 6x6 mass block.
//
// Contacts, whose rows are bounded, stay out of the tree. With the factorisation, one solve with six
// right-hand sides for each body that a contact touches gives the bodies' response to contact forces
// through the joints, P; the contact rows of each island (bodies that joints or contacts join, as ODE
// steps islands apart) make a small LCP, A_c = J_c P J_c^T + S_c, of rank at most 6 a touched body
// plus the diagonal S_c, which the solver reads through the rows' responses P J_c^T without writing A_c
// out (ContactLcpMatrix, tree_step.cpp), and solves exactly as ODE's Dantzig solver solves it
// (box_lcp.hpp): the normal rows first, without friction, whose forces bound the friction rows; then
// all rows. The two steps solve the same equations and agree to rounding (1e-14 m
// over a 35 s episode, tests/test_tree_step.py), not bit for bit.
//
// Everything else is ODE's dWorldStep as written in ODE 0.16 (step.cpp, joints/*.cpp): the rows, their
// ERP and CFM, the implicit gyroscopic torque, gravity, friction bounded by mu times the normal force
// (dContactApprox1), the bounce rule, the feedback and the integration of positions and quaternions.
#pragma once

#include "neubot/box_lcp.hpp"
#include "neubot/joint_frames.hpp"

#include <ode/ode.h>
#include <Eigen/Dense>

#include <algorithm>
#include <iterator>
#include <unordered_map>
#include <utility>
#include <vector>

namespace neubot {

// A joint as the tree step reads it.
struct TreeJoint {
    dJointID id;
    const JointFrames* frames;
    dJointFeedback* feedback;  // written after the step, as ODE would
};

class TreeStep {
public:
    // The bodies the step moves: every body of the world, in a fixed order.
    explicit TreeStep(std::vector<dBodyID> bodies);

    // One step of dt. False, with nothing changed, where the tree step does not apply and dWorldStep
    // must: the joints close a loop, a joint holds the world, a motor has a finite force bound, or
    // rounding leaves a block not definite or the solve not finite.
    bool step(dWorldID world, const std::vector<TreeJoint>& joints, const std::vector<dContact>& contacts, double dt);

    using Vec6 = Eigen::Matrix<double, 6, 1>;
    using Mat6 = Eigen::Matrix<double, 6, 6>;

    // Up to six constraint rows on bodies a and b (-1: the world), in ODE's form: row r asks
    // Ja.row(r) (v_a, w_a) + Jb.row(r) (v_b, w_b) = c[r] - cfm[r] l[r], l[r] in [lo[r], hi[r]]; a
    // friction row (findex[r] >= 0) scales its bounds by the force of row findex[r].
    struct Rows {
        int a, b, n;
        Mat6 Ja, Jb;
        Vec6 c, cfm, lo, hi;
        int findex[6];
        Rows() { clear(); }
        // Back to no rows, in place: `r = Rows{}` zeroed a temporary and copied its 800 bytes over, a
        // quarter of the step's own time on evolved robots (perf, 2026-12-24).
        void clear() {
            a = b = -1;
            n = 0;
            Ja.setZero();
            Jb.setZero();
            c.setZero();
            cfm.setZero();
            lo.setZero();
            hi.setZero();
            std::fill(std::begin(findex), std::end(findex), -1);
        }
    };

    // A body as the step reads it, once, at its start.
    struct Body {
        double mass;
        Eigen::Matrix3d I_body, I;   // the inertia in the body's frame, and in the world's
        Eigen::Matrix3d I_body_inv;  // the body frame's inverse, for a leaf's block
        Eigen::Vector3d x;           // position
        Eigen::Matrix3d R;           // rotation
        Eigen::Quaterniond q;        // the same rotation as ODE's quaternion holds it
        Vec6 v, f;                   // (linear, angular) velocity; force and torque with gravity and gyroscopic
    };

private:
    // A node of the tree: a body (index < bodies) or a joint. D is its block of the factorisation, E =
    // D^-1 times its block with its parent.
    struct Node {
        int parent = -1;
        bool on_a = false;  // a joint's parent is its body a; a body is its parent joint's a
        bool leaf = true;   // no node below: a body's block is its mass matrix
        Mat6 H_up;          // the system's block between this node (rows) and its parent (columns)
        Mat6 D, D_inv, E;
    };

    bool order_tree();  // the elimination order, kept while the joints stay; false: a loop
    bool build_tree();
    bool factor();                                          // false: a block is not definite
    void eliminate(Node& node, bool body, Mat6& D_parent);  // the node out of its parent's block
    void solve(std::vector<Vec6>& x) const;                 // x: per node, right-hand side in, solution out
    // Adds to x (the solve without contacts) the contact forces' effect, from their LCP.
    void solve_contacts(std::vector<Vec6>& x);
    // The LCP of one island's contact rows (row_block_, row_in_block_); adds their forces to y.
    void solve_island(const std::vector<Vec6>& x, std::vector<Vec6>& y);
    void unit_responses();  // P_: the response at each touched body to unit forces on each
    // The LCP of an island's contact rows `rows` (of b, lo, hi) alone, the others held at 0: their forces.
    // A_c is given to the solver through the rows' responses (ContactLcpMatrix, tree_step.cpp).
    void solve_rows(const std::vector<int>& rows, int nt, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                    const Eigen::VectorXd& hi, std::vector<double>& force);
    double row_times(const Rows& r, int row, const std::vector<Vec6>& x) const;  // J_row . x (bodies)
    double row_velocity(const Rows& r, int row) const;                           // J_row . v before the step

    std::vector<dBodyID> ids_;
    std::unordered_map<dBodyID, int> index_;
    double h_ = 0;
    std::vector<Body> bodies_;
    std::vector<Rows> joint_rows_, contact_rows_;
    std::vector<Node> nodes_;
    std::vector<std::pair<int, int>> links_;  // the bodies of each joint when the tree was built
    bool built_ = false, tree_ok_ = false;
    std::vector<Vec6> x_;
    std::vector<int> order_;           // every node after its children
    std::vector<int> touched_, slot_;  // the bodies contacts touch; each body's place among them, or -1
    std::vector<Mat6> P_;              // the response between touched bodies alpha, beta at alpha * nt + beta
    std::vector<Vec6> response_;       // each contact row's response at each touched body
    std::vector<char> responded_;      // whether a contact row's response is computed yet
    std::vector<int> row_a_, row_b_;   // each contact row's bodies, as slots among the touched (-1: none)
    std::vector<Vec6> Ja_, Jb_;        // and its J on each
    std::vector<double> lcp_store_;    // the b, lo, hi and S_c of the rows solve_rows solves, and its V
    BoxLcp lcp_;
    Eigen::VectorXd b_, lo_, hi_, first_;
    std::vector<double> xn_;                      // the forces of the rows solve_rows solves
    std::vector<int> normal_, live_rows_;         // an island's normal rows; the rows its second stage solves
    std::vector<Vec6> y_;                         // a solve's scratch
    std::vector<Mat6> X_;                         // unit_responses' scratch: a block of six solves
    std::vector<char> needed_, live_;             // per node, for unit_responses
    std::vector<int> needed_list_;                // the nodes it needs, children first
    std::vector<int> rank_;                       // each node's place in order_
    std::vector<int> row_block_, row_in_block_;   // an island's contact rows: contact, row in it
    std::vector<int> island_;                     // union-find over the bodies
    std::vector<std::pair<int, int>> by_island_;  // (island, contact)
};

}  // namespace neubot
