#include "neubot/tree_step.hpp"

#include "neubot/box_lcp.hpp"
#include "neubot/definite_inverse.hpp"
#include "neubot/grow_only.hpp"
#include "neubot/ode_eigen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace neubot {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = TreeStep::Vec6;
using Mat6 = TreeStep::Mat6;
using Rows = TreeStep::Rows;
using Body = TreeStep::Body;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A_c = J_c P J_c^T + S_c of an island's contact rows (solve_rows), as BoxLcp reads it (box_lcp.hpp):
// never written out but for the free rows' block. Row p is the island's row rows[p], with its J on one
// or two of the nt touched bodies (slot_a, slot_b; -1: none) and its response P J^T at each of them (6
// nt values). (A x)_p = S_p x_p + J_p . V, where V = P J_c^T x is the touched bodies' response to the
// forces x, which the sweeps keep as x moves: 12 + 6 nt products a row, where a written-out row costs n.
struct ContactLcpMatrix {
    const int* rows;
    int n, nt;
    const int *slot_a, *slot_b;
    const Vec6 *Ja, *Jb, *response;  // response at r * nt + alpha
    const double* soft;              // S_c: CFM over h
    double* V;                       // 6 nt

    using Span = Eigen::Map<Eigen::VectorXd>;
    using ConstSpan = Eigen::Map<const Eigen::VectorXd>;
    // J_c P J_c^T between island rows s and r: row s's J on row r's response.
    double entry(int s, int r) const {
        double v = 0;
        if (slot_a[s] >= 0) v += Ja[s].dot(response[r * nt + slot_a[s]]);
        if (slot_b[s] >= 0) v += Jb[s].dot(response[r * nt + slot_b[s]]);
        return v;
    }
    double diagonal(int p) const { return entry(rows[p], rows[p]) + soft[p]; }
    ConstSpan response_of(int p) const { return ConstSpan(response[rows[p] * nt].data(), 6 * nt); }
    void start(const double* x) {
        Span(V, 6 * nt).setZero();
        for (int p = 0; p < n; ++p)
            if (x[p] != 0) Span(V, 6 * nt) += x[p] * response_of(p);
    }
    double row(int p, const double* x) const {
        const int s = rows[p];
        double v = soft[p] * x[p];
        if (slot_a[s] >= 0) v += Ja[s].dot(Eigen::Map<const Vec6>(V + 6 * slot_a[s]));
        if (slot_b[s] >= 0) v += Jb[s].dot(Eigen::Map<const Vec6>(V + 6 * slot_b[s]));
        return v;
    }
    void moved(int p, double delta) { Span(V, 6 * nt) += delta * response_of(p); }
    void product(const double* x, double* out) {
        start(x);
        for (int p = 0; p < n; ++p) out[p] = row(p, x);
    }
    void block(const int* free, int nf, double* out) const {  // A_c symmetric, as P is
        for (int i = 0; i < nf; ++i) {
            for (int j = i; j < nf; ++j) out[j * nf + i] = out[i * nf + j] = entry(rows[free[i]], rows[free[j]]);
            out[i * nf + i] += soft[free[i]];
        }
    }
};

Mat3 rotation(dBodyID b) { return matrix3(dBodyGetRotation(b)); }

Eigen::Quaterniond quaternion(dBodyID b) {
    const dReal* q = dBodyGetQuaternion(b);
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

// The cross-product matrix: cross(a) x = a x x.
Mat3 cross(const Vec3& a) {
    Mat3 m;
    m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return m;
}

// Row r of a block on one body: linear part l, angular part w.
void set_row(Mat6& J, int r, const Vec3& l, const Vec3& w) {
    J.block<1, 3>(r, 0) = l.transpose();
    J.block<1, 3>(r, 3) = w.transpose();
}

// ODE's dPlaneSpace: two unit vectors that make a right-handed frame with n.
void plane_space(const Vec3& n, Vec3& p, Vec3& q) {
    dVector3 nn{n.x(), n.y(), n.z(), 0}, pp, qq;
    dPlaneSpace(nn, pp, qq);
    p = vec(pp);
    q = vec(qq);
}

// The three rows that keep anchor a1 (on body 1, world-frame lever) at a2 (on body 2): ODE's setBall.
void ball_rows(Rows& r, const Vec3& x1, const Vec3& a1, const Vec3& x2, const Vec3& a2, double k) {
    const Vec3 error = x2 + a2 - x1 - a1;
    for (int i = 0; i < 3; ++i) {
        const Vec3 e = Vec3::Unit(i);
        set_row(r.Ja, i, e, a1.cross(e));
        set_row(r.Jb, i, -e, -a2.cross(e));
        r.c[i] = k * error[i];
    }
}

// A hinge (ODE's joints/hinge.cpp): three ball rows, two that keep the axes together and, when powered,
// the motor's velocity row with its own CFM (dParamVel, dParamCFM; joint limits are not used here).
// False for a motor with a finite force bound: a bounded row, which the tree does not take.
bool hinge_rows(Rows& r, dJointID id, const JointFrames& fr, const Body& b1, const Body& b2, double fps, double erp) {
    const double k = fps * erp;
    ball_rows(r, b1.x, b1.R * fr.anchor1, b2.x, b2.R * fr.anchor2, k);
    const Vec3 ax1 = b1.R * fr.axis1, ax2 = b2.R * fr.axis2;
    Vec3 p, q;
    plane_space(ax1, p, q);
    const Vec3 b = ax1.cross(ax2);
    set_row(r.Ja, 3, Vec3::Zero(), p);
    set_row(r.Jb, 3, Vec3::Zero(), -p);
    r.c[3] = k * b.dot(p);
    set_row(r.Ja, 4, Vec3::Zero(), q);
    set_row(r.Jb, 4, Vec3::Zero(), -q);
    r.c[4] = k * b.dot(q);
    r.n = 5;
    const double fmax = dJointGetHingeParam(id, dParamFMax);
    if (fmax > 0) {
        if (fmax != kInf) return false;
        set_row(r.Ja, 5, Vec3::Zero(), ax1);
        set_row(r.Jb, 5, Vec3::Zero(), -ax1);
        r.c[5] = dJointGetHingeParam(id, dParamVel);
        r.cfm[5] = dJointGetHingeParam(id, dParamCFM);
        r.n = 6;
    }
    return true;
}

// A fixed joint (ODE's joints/fixed.cpp and setFixedOrientation in joint.cpp).
void fixed_rows(Rows& r, const JointFrames& fr, const Body& b1, const Body& b2, double fps, double erp) {
    const Vec3 ofs = b1.R * fr.offset;
    const double k = fps * erp;
    for (int i = 0; i < 3; ++i) {
        const Vec3 e = Vec3::Unit(i);
        set_row(r.Ja, i, e, e.cross(ofs));
        set_row(r.Jb, i, -e, Vec3::Zero());
        r.c[i] = k * (b2.x[i] - b1.x[i] + ofs[i]);
    }
    // The rotation error: body 2's rotation relative to body 1's, against the one recorded.
    Eigen::Quaterniond err = (b1.q.conjugate() * b2.q) * fr.relative.conjugate();
    if (err.w() < 0) err.vec() = -err.vec();  // the short way round
    const Vec3 e = b1.R * err.vec();
    for (int i = 0; i < 3; ++i) {
        set_row(r.Ja, 3 + i, Vec3::Zero(), Vec3::Unit(i));
        set_row(r.Jb, 3 + i, Vec3::Zero(), -Vec3::Unit(i));
        r.c[3 + i] = 2 * k * e[i];
    }
    r.n = 6;
}

// A contact point (ODE's joints/contact.cpp, for the surface modes the World uses: soft ERP and CFM,
// Approx1 friction, bounce). b1, b2: the geoms' bodies, either may be the world (null).
void contact_rows(Rows& r, const dContact& c, const Body* b1, const Body* b2, double fps, double world_cfm) {
    const dSurfaceParameters& s = c.surface;
    const Vec3 n = vec(c.geom.normal), at = vec(c.geom.pos);
    const Vec3 c1 = b1 ? Vec3(at - b1->x) : Vec3::Zero();
    const Vec3 c2 = b2 ? Vec3(at - b2->x) : Vec3::Zero();
    auto row = [&](int i, const Vec3& d) {
        set_row(r.Ja, i, d, c1.cross(d));
        set_row(r.Jb, i, -d, -c2.cross(d));
    };
    row(0, n);
    double rhs = fps * s.soft_erp * std::max(0.0, c.geom.depth);
    if ((s.mode & dContactBounce) && s.bounce_vel >= 0) {
        double outgoing = 0;  // the normal velocity of 1 from 2, negative when they close
        if (b1) outgoing += n.dot(b1->v.head<3>()) + c1.cross(n).dot(b1->v.tail<3>());
        if (b2) outgoing -= n.dot(b2->v.head<3>()) + c2.cross(n).dot(b2->v.tail<3>());
        if (-outgoing > s.bounce_vel) rhs = std::max(rhs, -s.bounce * outgoing);
    }
    r.c[0] = rhs;
    r.cfm[0] = s.soft_cfm;
    r.lo[0] = 0;
    r.hi[0] = kInf;
    r.n = 1;
    if (!(s.mu > 0)) return;
    Vec3 t1, t2;
    plane_space(n, t1, t2);
    for (const Vec3& t : {t1, t2}) {
        const int i = r.n++;
        row(i, t);
        r.cfm[i] = world_cfm;
        const bool unbounded = s.mu == kInf;  // no bound to scale (ODE's "nub" rows)
        r.lo[i] = unbounded ? -kInf : -s.mu;
        r.hi[i] = unbounded ? kInf : s.mu;
        r.findex[i] = unbounded ? -1 : 0;
    }
}

// Lacoursière's implicit gyroscopic torque (2006), as dWorldStep adds it: the torque that, applied
// explicitly with the old inertia, gives the semi-implicit update of the angular momentum.
Vec3 gyroscopic(const Mat3& I, const Vec3& w, double h) {
    const Vec3 L = I * w;
    const Mat3 tilde = I - h * cross(L);
    if (tilde.determinant() == 0) return Vec3::Zero();
    return (I * tilde.inverse() - Mat3::Identity()) * (L / h);
}

}  // namespace

JointFrames hinge_frames(dBodyID b1, dBodyID b2, const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis) {
    JointFrames f;
    f.hinge = true;
    const Mat3 R1 = rotation(b1), R2 = rotation(b2);
    f.anchor1 = R1.transpose() * (anchor - vec(dBodyGetPosition(b1)));
    f.anchor2 = R2.transpose() * (anchor - vec(dBodyGetPosition(b2)));
    const Vec3 unit = axis.normalized();
    f.axis1 = R1.transpose() * unit;
    f.axis2 = R2.transpose() * unit;
    return f;
}

JointFrames fixed_frames(dBodyID b1, dBodyID b2) {
    JointFrames f;
    f.offset = rotation(b1).transpose() * (vec(dBodyGetPosition(b1)) - vec(dBodyGetPosition(b2)));
    f.relative = quaternion(b1).conjugate() * quaternion(b2);
    return f;
}

TreeStep::TreeStep(std::vector<dBodyID> bodies) : ids_(std::move(bodies)), bodies_(ids_.size()) {
    for (std::size_t i = 0; i < ids_.size(); ++i) {
        index_[ids_[i]] = static_cast<int>(i);
        dMass m;  // fixed once the world is built (rigid groups merged; docks add joints, not mass)
        dBodyGetMass(ids_[i], &m);
        bodies_[i].mass = m.mass;
        bodies_[i].I_body = matrix3(m.I);
        bodies_[i].I_body_inv = bodies_[i].I_body.inverse();
    }
}

bool TreeStep::step(dWorldID world, const std::vector<TreeJoint>& joints, const std::vector<dContact>& contacts,
                    double h) {
    const int nb = static_cast<int>(ids_.size());
    h_ = h;
    const double fps = 1.0 / h, erp = dWorldGetERP(world), world_cfm = dWorldGetCFM(world);
    auto index = [&](dBodyID b) { return b ? index_.at(b) : -1; };

    dVector3 gravity;
    dWorldGetGravity(world, gravity);
    for (int i = 0; i < nb; ++i) {  // each body's state read once
        const dBodyID id = ids_[i];
        Body& b = bodies_[i];
        b.x = vec(dBodyGetPosition(id));
        b.R = rotation(id);
        b.q = quaternion(id);
        b.I = b.R * b.I_body * b.R.transpose();
        b.v << vec(dBodyGetLinearVel(id)), vec(dBodyGetAngularVel(id));
        Vec3 force = vec(dBodyGetForce(id)), torque = vec(dBodyGetTorque(id));
        if (dBodyGetGravityMode(id)) force += b.mass * vec(gravity);
        if (dBodyGetGyroscopicMode(id)) torque += gyroscopic(b.I, b.v.tail<3>(), h);
        b.f << force, torque;
    }

    joint_rows_.resize(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const TreeJoint& tj = joints[j];
        const dBodyID b1 = dJointGetBody(tj.id, 0), b2 = dJointGetBody(tj.id, 1);
        if (!b1 || !b2) return false;
        Rows& r = joint_rows_[j];
        r.clear();
        r.a = index(b1);
        r.b = index(b2);
        r.cfm.setConstant(world_cfm);
        if (tj.frames->hinge) {
            if (!hinge_rows(r, tj.id, *tj.frames, bodies_[r.a], bodies_[r.b], fps, erp)) return false;
        } else {
            fixed_rows(r, *tj.frames, bodies_[r.a], bodies_[r.b], fps, erp);
        }
    }
    if (!order_tree()) return false;

    contact_rows_.resize(contacts.size());
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        const dBodyID b1 = dGeomGetBody(contacts[k].geom.g1), b2 = dGeomGetBody(contacts[k].geom.g2);
        Rows& r = contact_rows_[k];
        r.clear();
        r.a = index(b1);
        r.b = index(b2);
        contact_rows(r, contacts[k], b1 ? &bodies_[r.a] : nullptr, b2 ? &bodies_[r.b] : nullptr, fps, world_cfm);
    }

    if (!factor()) return false;  // rounding has made a block singular: ODE's pivoting copes
    // The step without contacts: the external forces as the bodies' right-hand side, the joints' drift
    // and velocities as theirs.
    std::vector<Vec6>& x = x_;
    x.resize(nodes_.size());
    for (int i = 0; i < nb; ++i) x[i] = bodies_[i].f;
    for (std::size_t j = 0; j < joint_rows_.size(); ++j) {  // a joint's rows past r.n are zeros: their d is 0
        const Rows& r = joint_rows_[j];
        x[nb + j] = (r.c - (r.Ja * bodies_[r.a].v + r.Jb * bodies_[r.b].v)) * fps;
    }
    solve(x);
    solve_contacts(x);
    // A solve that overflowed writes nothing: ODE's step takes the step, and the guards see what it gives.
    for (const Vec6& v : x)
        if (!v.allFinite()) return false;

    for (int i = 0; i < nb; ++i) {
        const dBodyID id = ids_[i];
        const Body& b = bodies_[i];
        const Vec6 v = b.v + h * x[i];
        dBodySetLinearVel(id, v[0], v[1], v[2]);
        dBodySetAngularVel(id, v[3], v[4], v[5]);
        dBodySetPosition(id, b.x[0] + h * v[0], b.x[1] + h * v[1], b.x[2] + h * v[2]);
        // ODE's infinitesimal rotation: q += h/2 (0, w) q, then normalised (dBodySetQuaternion does).
        const Eigen::Quaterniond& q = b.q;
        const Eigen::Quaterniond dq = Eigen::Quaterniond(0, v[3], v[4], v[5]) * q;
        const dQuaternion next{q.w() + 0.5 * h * dq.w(), q.x() + 0.5 * h * dq.x(), q.y() + 0.5 * h * dq.y(),
                               q.z() + 0.5 * h * dq.z()};
        dBodySetQuaternion(id, next);
        dBodySetForce(id, 0, 0, 0);
        dBodySetTorque(id, 0, 0, 0);
    }
    for (std::size_t j = 0; j < joints.size(); ++j) {
        dJointFeedback* fb = joints[j].feedback;
        if (!fb) continue;
        const Rows& r = joint_rows_[j];
        const Vec6 force = -x[nb + j];  // the solve's unknown is minus the joint's forces
        const Vec6 on1 = r.Ja.transpose() * force, on2 = r.Jb.transpose() * force;
        for (int k = 0; k < 3; ++k) {
            fb->f1[k] = on1[k];
            fb->t1[k] = on1[3 + k];
            fb->f2[k] = on2[k];
            fb->t2[k] = on2[3 + k];
        }
    }
    return true;
}

double TreeStep::row_times(const Rows& r, int row, const std::vector<Vec6>& x) const {
    double s = 0;
    if (r.a >= 0) s += r.Ja.row(row).dot(x[r.a]);
    if (r.b >= 0) s += r.Jb.row(row).dot(x[r.b]);
    return s;
}

double TreeStep::row_velocity(const Rows& r, int row) const {
    double s = 0;
    if (r.a >= 0) s += r.Ja.row(row).dot(bodies_[r.a].v);
    if (r.b >= 0) s += r.Jb.row(row).dot(bodies_[r.b].v);
    return s;
}

bool TreeStep::order_tree() {
    const int nb = static_cast<int>(ids_.size());
    const int nj = static_cast<int>(joint_rows_.size());
    bool same = built_ && static_cast<int>(links_.size()) == nj;  // the last step's joints: its tree serves
    for (int j = 0; same && j < nj; ++j) same = links_[j] == std::make_pair(joint_rows_[j].a, joint_rows_[j].b);
    if (!same) {
        links_.resize(nj);
        for (int j = 0; j < nj; ++j) links_[j] = {joint_rows_[j].a, joint_rows_[j].b};
        tree_ok_ = build_tree();
        built_ = true;
    }
    if (!tree_ok_) return false;
    // Each node's block with its parent: a joint's rows on its parent body, or a body's on its parent
    // joint, transposed.
    for (int i = 0; i < nb + nj; ++i) {
        Node& node = nodes_[i];
        if (node.parent < 0) continue;
        if (i >= nb)
            node.H_up = node.on_a ? joint_rows_[i - nb].Ja : joint_rows_[i - nb].Jb;
        else
            node.H_up = (node.on_a ? joint_rows_[node.parent - nb].Ja : joint_rows_[node.parent - nb].Jb).transpose();
    }
    return true;
}

bool TreeStep::build_tree() {
    const int nb = static_cast<int>(ids_.size());
    const int nj = static_cast<int>(links_.size());
    nodes_.assign(nb + nj, Node{});
    std::vector<std::vector<int>> at_body(nb);  // the joints on each body
    for (int j = 0; j < nj; ++j) {
        at_body[links_[j].first].push_back(j);
        at_body[links_[j].second].push_back(j);
    }
    std::vector<char> seen(nb + nj, 0);
    order_.clear();
    for (int root = 0; root < nb; ++root) {  // breadth first from each body not yet reached
        if (seen[root]) continue;
        seen[root] = 1;
        const std::size_t start = order_.size();
        order_.push_back(root);
        for (std::size_t k = start; k < order_.size(); ++k) {
            const int body = order_[k];
            if (body >= nb) continue;
            for (int j : at_body[body]) {
                const int node = nb + j;
                if (seen[node]) continue;
                const bool from_a = links_[j].first == body;
                const int other = from_a ? links_[j].second : links_[j].first;
                if (seen[other]) return false;  // a second way to it: a loop
                seen[node] = seen[other] = 1;
                nodes_[node].parent = body;
                nodes_[node].on_a = from_a;
                nodes_[body].leaf = nodes_[node].leaf = false;
                nodes_[other].parent = node;
                nodes_[other].on_a = !from_a;
                order_.push_back(node);
                order_.push_back(other);
            }
        }
    }
    std::reverse(order_.begin(), order_.end());  // breadth-first reversed: children before parents
    rank_.assign(nb + nj, 0);
    for (std::size_t k = 0; k < order_.size(); ++k) rank_[order_[k]] = static_cast<int>(k);
    needed_.assign(nb + nj, 0);
    live_.assign(nb + nj, 0);
    return true;
}

bool TreeStep::factor() {
    const int nb = static_cast<int>(ids_.size());
    for (int i = 0; i < nb; ++i) {
        Mat6& D = nodes_[i].D;
        D.setZero();
        D.topLeftCorner<3, 3>().diagonal().setConstant(bodies_[i].mass);
        D.bottomRightCorner<3, 3>() = bodies_[i].I;
    }
    for (std::size_t j = 0; j < joint_rows_.size(); ++j) {
        const Rows& r = joint_rows_[j];
        Mat6& D = nodes_[nb + j].D;
        D.setZero();
        // CFM / h on each row; an unused row gets -1, which leaves its force at 0.
        for (int k = 0; k < 6; ++k) D(k, k) = k < r.n ? -r.cfm[k] / h_ : -1.0;
    }
    for (int i : order_) {  // a body's block is positive definite, a joint's negative definite
        Node& node = nodes_[i];
        if (i < nb && node.leaf) {  // diag(m I, I_w), inverted by blocks: I_w^-1 = R I_body^-1 R^T
            const Body& b = bodies_[i];
            node.D_inv.setZero();
            node.D_inv.topLeftCorner<3, 3>().diagonal().setConstant(1.0 / b.mass);
            node.D_inv.bottomRightCorner<3, 3>() = b.R * b.I_body_inv * b.R.transpose();
        } else if (!definite_inverse(node.D, i < nb ? 1.0 : -1.0, node.D_inv)) {
            return false;
        }
        if (node.parent < 0) continue;
        eliminate(node, i < nb, nodes_[node.parent].D);
    }
    return true;
}

// E = D^-1 H and the parent's D -= H^T E, for H the block between a node and its parent: a joint's rows
// on a body, or their transpose. Every joint's rows share one shape on each of its bodies, [s I, X; 0, Y]
// (three rows that hold a point, s = 1 on body a and -1 on body b; three that act on the rotation only:
// ball_rows, hinge_rows, fixed_rows), which halves the products.
void TreeStep::eliminate(Node& node, bool body, Mat6& D_parent) {
    const double s = node.on_a ? 1.0 : -1.0;
    const Mat6& Di = node.D_inv;
    Mat6& E = node.E;
    if (!body) {  // H = J = [s I, X; 0, Y] (joint rows x body columns)
        const Mat3 X = node.H_up.block<3, 3>(0, 3), Y = node.H_up.block<3, 3>(3, 3);
        E.leftCols<3>() = s * Di.leftCols<3>();
        E.rightCols<3>().noalias() = Di.leftCols<3>() * X + Di.rightCols<3>() * Y;
        D_parent.topRows<3>() -= s * E.topRows<3>();
        D_parent.bottomRows<3>().noalias() -= X.transpose() * E.topRows<3>() + Y.transpose() * E.bottomRows<3>();
    } else {  // H = J^T = [s I, 0; X^T, Y^T] (body rows x joint columns)
        const Mat3 X = node.H_up.block<3, 3>(3, 0).transpose(), Y = node.H_up.block<3, 3>(3, 3).transpose();
        E.leftCols<3>().noalias() = s * Di.leftCols<3>() + Di.rightCols<3>() * X.transpose();
        E.rightCols<3>().noalias() = Di.rightCols<3>() * Y.transpose();
        D_parent.topRows<3>().noalias() -= s * E.topRows<3>() + X * E.bottomRows<3>();
        D_parent.bottomRows<3>().noalias() -= Y * E.bottomRows<3>();
    }
}

void TreeStep::solve(std::vector<Vec6>& x) const {
    for (int i : order_)  // forward: each node's right-hand side reduced by its children's
        if (nodes_[i].parent >= 0) x[nodes_[i].parent] -= nodes_[i].E.transpose() * x[i];
    for (int i : order_) {
        x[i] = nodes_[i].D_inv * x[i];
    }
    for (auto it = order_.rbegin(); it != order_.rend(); ++it)  // back: roots first
        if (nodes_[*it].parent >= 0) x[*it] -= nodes_[*it].E * x[nodes_[*it].parent];
}

void TreeStep::unit_responses() {
    // The solve of solve(), for the six unit forces on one touched body at once (a 6x6 block a node),
    // and only where it is not zero or is needed: the touched bodies and their ancestors (forward from
    // the body to its root, back from the root to the touched bodies). needed_ and live_ are all 0
    // between calls.
    const int nt = static_cast<int>(touched_.size());
    needed_list_.clear();
    for (int t : touched_)
        for (int k = t; k >= 0 && !needed_[k]; k = nodes_[k].parent) {
            needed_[k] = 1;
            needed_list_.push_back(k);
        }
    std::sort(needed_list_.begin(), needed_list_.end(), [&](int i, int j) { return rank_[i] < rank_[j]; });
    // A block not live is zero, and holds whatever it held: it is assigned, not cleared and then
    // subtracted from (the clearing was a sixth of this function's time).
    X_.resize(nodes_.size());
    for (int beta = 0; beta < nt; ++beta) {
        for (int k : needed_list_) live_[k] = 0;
        X_[touched_[beta]].setIdentity();
        live_[touched_[beta]] = 1;
        for (int i : needed_list_) {  // children first
            const int p = nodes_[i].parent;
            if (!live_[i] || p < 0) continue;
            if (live_[p])
                X_[p].noalias() -= nodes_[i].E.transpose() * X_[i];
            else
                X_[p].noalias() = -(nodes_[i].E.transpose() * X_[i]);
            live_[p] = 1;
        }
        for (int i : needed_list_)
            if (live_[i]) X_[i] = (nodes_[i].D_inv * X_[i]).eval();
        for (auto it = needed_list_.rbegin(); it != needed_list_.rend(); ++it) {
            const int p = nodes_[*it].parent;
            if (p < 0 || !live_[p]) continue;  // another tree of the island: zero there
            if (live_[*it])
                X_[*it].noalias() -= nodes_[*it].E * X_[p];
            else
                X_[*it].noalias() = -(nodes_[*it].E * X_[p]);
            live_[*it] = 1;
        }
        for (int alpha = 0; alpha < nt; ++alpha) {
            const int t = touched_[alpha];
            if (live_[t])
                P_[alpha * nt + beta] = X_[t];
            else
                P_[alpha * nt + beta].setZero();
        }
    }
    for (int k : needed_list_) needed_[k] = live_[k] = 0;
}

void TreeStep::solve_contacts(std::vector<Vec6>& x) {
    if (contact_rows_.empty()) return;
    // Islands: bodies that joints or contacts join. Each island's contacts make an LCP of their own, as
    // ODE steps each island apart (a heap of lone modules is many small piles, not one big one).
    const int nb = static_cast<int>(ids_.size());
    island_.resize(nb);
    for (int i = 0; i < nb; ++i) island_[i] = i;
    auto root = [&](int i) {
        while (island_[i] != i) i = island_[i] = island_[island_[i]];
        return i;
    };
    auto unite = [&](int a, int b) {
        if (a >= 0 && b >= 0) island_[root(a)] = root(b);
    };
    for (const auto& [a, b] : links_) unite(a, b);
    for (const Rows& rows : contact_rows_) unite(rows.a, rows.b);
    by_island_.clear();  // (island, contact), in the contacts' order within each island
    for (std::size_t k = 0; k < contact_rows_.size(); ++k) {
        const Rows& rows = contact_rows_[k];
        by_island_.emplace_back(root(rows.a >= 0 ? rows.a : rows.b), static_cast<int>(k));
    }
    std::stable_sort(by_island_.begin(), by_island_.end(),
                     [](const auto& p, const auto& q) { return p.first < q.first; });
    std::vector<Vec6>& y = y_;  // the contact forces, then their effect through the joints
    y.assign(nodes_.size(), Vec6::Zero());
    slot_.assign(nb, -1);
    for (std::size_t first = 0; first < by_island_.size();) {
        std::size_t last = first;
        row_block_.clear();
        row_in_block_.clear();
        for (; last < by_island_.size() && by_island_[last].first == by_island_[first].first; ++last)
            for (int i = 0; i < contact_rows_[by_island_[last].second].n; ++i) {
                row_block_.push_back(by_island_[last].second);
                row_in_block_.push_back(i);
            }
        solve_island(x, y);
        first = last;
    }
    solve(y);  // linear: one solve for every island's contact forces
    for (std::size_t n = 0; n < x.size(); ++n) x[n] += y[n];
}

void TreeStep::solve_island(const std::vector<Vec6>& x, std::vector<Vec6>& y) {
    const int m = static_cast<int>(row_block_.size());
    // P, the bodies' response to forces through the joints (velocity change over h per unit force),
    // between the bodies the island's contacts touch: six solves for each, a unit force along each of
    // its axes. Two modules pressed together give up to 108 contact rows on two bodies: 12 solves.
    touched_.clear();
    for (int r = 0; r < m; ++r) {
        const Rows& rows = contact_rows_[row_block_[r]];
        for (int body : {rows.a, rows.b})
            if (body >= 0 && slot_[body] < 0) {
                slot_[body] = static_cast<int>(touched_.size());
                touched_.push_back(body);
            }
    }
    const int nt = static_cast<int>(touched_.size());
    P_.resize(static_cast<std::size_t>(nt) * nt);
    unit_responses();
    // The rows' J, as contiguous vectors, and their bodies as slots among the touched.
    row_a_.resize(m);
    row_b_.resize(m);
    Ja_.resize(m);
    Jb_.resize(m);
    response_.resize(static_cast<std::size_t>(m) * nt);
    responded_.assign(m, 0);
    for (int r = 0; r < m; ++r) {
        const Rows& rows = contact_rows_[row_block_[r]];
        const int i = row_in_block_[r];
        row_a_[r] = rows.a >= 0 ? slot_[rows.a] : -1;
        row_b_[r] = rows.b >= 0 ? slot_[rows.b] : -1;
        Ja_[r] = rows.Ja.row(i).transpose();
        Jb_[r] = rows.Jb.row(i).transpose();
    }
    Eigen::VectorXd &b = b_, &lo = lo_, &hi = hi_;
    b.resize(m);
    lo.resize(m);
    hi.resize(m);
    std::vector<int>& normal = normal_;
    normal.clear();
    for (int s = 0; s < m; ++s) {
        const Rows& rows = contact_rows_[row_block_[s]];
        const int i = row_in_block_[s];
        b[s] = (rows.c[i] - row_velocity(rows, i)) / h_ - row_times(rows, i, x);
        lo[s] = rows.lo[i];
        hi[s] = rows.hi[i];
        if (rows.findex[i] < 0) normal.push_back(s);
    }
    // As ODE's Dantzig solver does: the normal rows first, with no friction; their forces bound the
    // friction rows (mu times the normal force: dContactApprox1); then all rows within those bounds,
    // but for the friction rows of contacts with no normal force, held at 0 by bounds of 0, which only
    // cost time.
    std::vector<int>& live = live_rows_;
    live.clear();
    if (static_cast<int>(normal.size()) < m) {
        solve_rows(normal, nt, b, lo, hi, xn_);
        first_.setZero(m);
        for (std::size_t r = 0; r < normal.size(); ++r) first_[normal[r]] = xn_[r];
        for (int s = 0; s < m; ++s) {
            const Rows& rows = contact_rows_[row_block_[s]];
            const int i = row_in_block_[s];
            if (rows.findex[i] >= 0) {
                hi[s] = std::abs(hi[s] * first_[s - i + rows.findex[i]]);  // 0 with no normal force
                lo[s] = -hi[s];
                if (lo[s] == hi[s]) continue;
            }
            live.push_back(s);
        }
    } else {
        for (int s = 0; s < m; ++s) live.push_back(s);
    }
    solve_rows(live, nt, b, lo, hi, xn_);
    for (std::size_t k = 0; k < live.size(); ++k) {  // the island's forces, on its bodies
        const int r = live[k];
        const Rows& rows = contact_rows_[row_block_[r]];
        if (rows.a >= 0) y[rows.a] += xn_[k] * Ja_[r];
        if (rows.b >= 0) y[rows.b] += xn_[k] * Jb_[r];
    }
    for (int body : touched_) slot_[body] = -1;
}

void TreeStep::solve_rows(const std::vector<int>& rows, int nt, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                          const Eigen::VectorXd& hi, std::vector<double>& force) {
    // Each row's response at each touched body (once an island: the second stage reuses the first's).
    for (int r : rows) {
        if (responded_[r]) continue;
        responded_[r] = 1;
        for (int alpha = 0; alpha < nt; ++alpha) {
            Vec6 u = Vec6::Zero();
            if (row_a_[r] >= 0) u += P_[alpha * nt + row_a_[r]] * Ja_[r];
            if (row_b_[r] >= 0) u += P_[alpha * nt + row_b_[r]] * Jb_[r];
            response_[r * nt + alpha] = u;
        }
    }
    const int n = static_cast<int>(rows.size());
    double* at = grown(lcp_store_, static_cast<std::size_t>(n) * 4 + 6 * nt);
    Eigen::Map<Eigen::VectorXd> bn(at, n), lon(at + n, n), hin(at + 2 * n, n), soft(at + 3 * n, n);
    grown(force, n);  // the caller reads the first n
    for (int p = 0; p < n; ++p) {
        const int s = rows[p];
        soft[p] = contact_rows_[row_block_[s]].cfm[row_in_block_[s]] / h_;
        bn[p] = b[s];
        lon[p] = lo[s];
        hin[p] = hi[s];
    }
    ContactLcpMatrix A{rows.data(),      n,           nt,        row_a_.data(), row_b_.data(), Ja_.data(), Jb_.data(),
                       response_.data(), soft.data(), at + 4 * n};
    lcp_.solve_operator(A, bn, lon, hin, Eigen::Map<Eigen::VectorXd>(force.data(), n));
}

}  // namespace neubot
