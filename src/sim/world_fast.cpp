#include "sim/world_fast.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "sim/world_fast_lcp.hpp"

namespace gaitswarm::sim::detail {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Vec6 = Eigen::Matrix<double, 6, 1>;  // spatial vector: angular part first, then linear
using Mat6 = Eigen::Matrix<double, 6, 6>;

Vector3d v3(const dReal* p) { return {p[0], p[1], p[2]}; }

Matrix3d rot3(const dReal* r) {  // ODE dMatrix3: 3x4 row-major
  Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

Matrix3d skew(const Vector3d& a) {
  Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

/// V x s for spatial motion vectors V = (w, v), s = (sa, sl).
Vec6 cross_motion(const Vec6& v, const Vec6& s) {
  Vec6 r;
  r.head<3>() = v.head<3>().cross(s.head<3>());
  r.tail<3>() = v.head<3>().cross(s.tail<3>()) + v.tail<3>().cross(s.head<3>());
  return r;
}

/// Spatial force (n about o, f) of a force f and torque n acting at point c (relative to o).
Vec6 wrench_at(const Vector3d& c, const Vector3d& f, const Vector3d& n) {
  Vec6 r;
  r.head<3>() = n + c.cross(f);
  r.tail<3>() = f;
  return r;
}

/// Classical velocity of the body point at o + r, from the body's spatial velocity v at o.
Vector3d point_velocity(const Vec6& v, const Vector3d& r) { return v.tail<3>() + v.head<3>().cross(r); }

/// ODE's implicit gyroscopic torque (step.cpp, Lacoursiere 2006) for world inertia I.
Vector3d gyroscopic_torque(const Matrix3d& inertia, const Vector3d& w, double h) {
  const Vector3d l = inertia * w;
  const Matrix3d itilde = inertia - h * skew(l);
  Matrix3d inv;
  bool ok = false;
  double det = 0;
  itilde.computeInverseAndDetWithCheck(inv, det, ok, 0.0);
  if (!ok) return Vector3d::Zero();
  return (inertia * inv - Matrix3d::Identity()) * (l / h);
}

/// Per-step working data of one tree (kept between steps to avoid allocations).
struct Work {
  FastTree* tree = nullptr;
  const FastTree* owner = nullptr;  // whose state the arrays below hold after integrate
  std::uint64_t stamp = 0;          // owner->stamp at that time
  int n = 0;       // bodies
  int dof = 0;     // 6 + hinges
  int offset = 0;  // first column in the island system
  Vector3d o{0, 0, 0};  // reference point: root centre
  Quaterniond q0;
  std::vector<Quaterniond> q;
  std::vector<Matrix3d> rot;
  std::vector<Vector3d> x;
  std::vector<Vec6> s;    // hinge motion subspace at o (index = body)
  std::vector<Vec6> vel;  // spatial velocity at o
  std::vector<double> angle;
  VectorXd qd, tau;
  MatrixXd h_mat;
  Eigen::LLT<MatrixXd> llt;
  std::vector<Mat6> isp, ic;
  std::vector<Vec6> acc, force;
  std::vector<Vector3d> f_ext;   // gravity + accumulated force per body, this step, N
  std::vector<Vector3d> f_cont;  // contact force per body, this step, N
  std::vector<Vector3d> f_sub;   // scratch: force on each subtree from its parent
  std::vector<Vector3d> f_nsub;  // scratch: the same without the subtree's contact forces
};

int hinge_dof(int body) { return 5 + body; }

/// How far inside its range a joint on a stop is pulled back (see hinge_rows), rad.
constexpr double kStopRelease = 1e-6;

/// Poses (from root pose and joint angles) and motion subspaces at w.o.
void kinematics(Work& w) {
  const FastTree& t = *w.tree;
  w.q[0] = w.q0;
  w.rot[0] = w.q0.toRotationMatrix();
  for (int i = 1; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const auto p = static_cast<std::size_t>(t.parent[iu]);
    const FastHinge& hg = t.hinges[iu - 1];
    const Vector3d anchor = w.x[p] + w.rot[p] * (hg.anchor_parent + t.sag[iu - 1]);
    w.q[iu] = w.q[p] * Quaterniond(Eigen::AngleAxisd(w.angle[iu], hg.axis));
    w.rot[iu] = w.q[iu].toRotationMatrix();
    w.x[iu] = anchor - w.rot[iu] * hg.anchor_child;
    const Vector3d a = w.rot[p] * hg.axis;
    w.s[iu].head<3>() = a;
    w.s[iu].tail<3>() = (anchor - w.o).cross(a);
  }
}

void velocities(Work& w) {
  const FastTree& t = *w.tree;
  w.vel[0] = w.qd.head<6>();
  for (int i = 1; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    w.vel[iu] = w.vel[static_cast<std::size_t>(t.parent[iu])] + w.s[iu] * w.qd[hinge_dof(i)];
  }
}

void resize(Work& w) {
  const auto n = static_cast<std::size_t>(w.n);
  w.q.resize(n);
  w.rot.resize(n);
  w.x.resize(n);
  w.s.resize(n);
  w.vel.resize(n);
  w.angle.assign(n, 0.0);
  w.isp.resize(n);
  w.ic.resize(n);
  w.acc.resize(n);
  w.force.resize(n);
  w.f_ext.resize(n);
  w.f_cont.resize(n);
  w.f_sub.resize(n);
  w.f_nsub.resize(n);
  w.qd.resize(w.dof);
  w.tau.setZero(w.dof);
}

/// Reads the tree's state (root pose and velocity, joint angles and rates) from ODE, with its
/// kinematics.
void read_state(Work& w) {
  FastTree& t = *w.tree;
  w.n = static_cast<int>(t.bodies.size());
  w.dof = 6 + w.n - 1;
  resize(w);
  dBodyID root = t.bodies[0];
  const dReal* q = dBodyGetQuaternion(root);
  w.q0 = Quaterniond(q[0], q[1], q[2], q[3]);
  w.x[0] = v3(dBodyGetPosition(root));
  w.o = w.x[0];
  w.qd.segment<3>(0) = v3(dBodyGetAngularVel(root));
  w.qd.segment<3>(3) = v3(dBodyGetLinearVel(root));
  for (int i = 1; i < w.n; ++i) {
    dJointID j = t.hinges[static_cast<std::size_t>(i) - 1].joint;
    w.angle[static_cast<std::size_t>(i)] = dJointGetHingeAngle(j);
    w.qd[hinge_dof(i)] = dJointGetHingeAngleRate(j);
  }
  kinematics(w);
  velocities(w);
}

/// Takes the tree's state and builds H and the free generalised force.
void prepare(Work& w, const FastParams& prm) {
  FastTree& t = *w.tree;
  if (t.warm && w.owner == &t && w.stamp == t.stamp) {
    // What integrate() wrote to the bodies, with its kinematics, is still in w (ODE holds the
    // same values up to its quaternion normalisation and the atan2 of its hinge angles).
    w.tau.setZero(w.dof);
  } else {
    read_state(w);
    std::fill(t.drift_pos.begin(), t.drift_pos.end(), Vector3d::Zero());  // moved from outside
    std::fill(t.drift_rot.begin(), t.drift_rot.end(), Vector3d::Zero());
  }
  const double h = prm.step;
  // Spatial inertias at o, external wrenches, RNEA bias with zero joint accelerations.
  w.acc[0].setZero();
  for (int i = 0; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const Matrix3d iw = t.isotropic[iu] ? t.inertia[iu] : Matrix3d(w.rot[iu] * t.inertia[iu] * w.rot[iu].transpose());
    const Vector3d c = w.x[iu] - w.o;
    const double m = t.mass[iu];
    const Matrix3d cx = skew(c);
    Mat6& I = w.isp[iu];
    I.topLeftCorner<3, 3>() = iw - m * cx * cx;
    I.topRightCorner<3, 3>() = m * cx;
    I.bottomLeftCorner<3, 3>() = -m * cx;
    I.bottomRightCorner<3, 3>() = m * Matrix3d::Identity();
    if (i > 0) {
      const auto p = static_cast<std::size_t>(t.parent[iu]);
      w.acc[iu] = w.acc[p] + cross_motion(w.vel[iu], w.s[iu]) * w.qd[hinge_dof(i)];
    }
    const Vector3d om = w.vel[iu].head<3>();
    const Vector3d vc = point_velocity(w.vel[iu], c);
    dBodyID b = t.bodies[iu];
    const Vector3d f_ext = v3(dBodyGetForce(b)) + Vector3d(0, 0, m * prm.gravity_z);
    w.f_ext[iu] = f_ext;
    w.f_cont[iu].setZero();
    // ODE's implicit gyroscopic torque is zero (to rounding) for a sphere's inertia c I: the
    // inverse of c (I - h [w]x) maps c w back to w. The 11 spheres of a NAO skip the 3 x 3 solve.
    const Vector3d n_ext = v3(dBodyGetTorque(b)) + (t.isotropic[iu] ? Vector3d::Zero() : gyroscopic_torque(iw, om, h));
    w.force[iu] = I * w.acc[iu] + wrench_at(c, m * om.cross(vc) - f_ext, -n_ext);
  }
  thread_local VectorXd bias;
  bias.resize(w.dof);
  for (int i = w.n - 1; i >= 1; --i) {
    const auto iu = static_cast<std::size_t>(i);
    bias[hinge_dof(i)] = w.s[iu].dot(w.force[iu]);
    w.force[static_cast<std::size_t>(t.parent[iu])] += w.force[iu];
  }
  bias.head<6>() = w.force[0];

  // Composite-rigid-body mass matrix.
  w.h_mat.setZero(w.dof, w.dof);
  for (int i = 0; i < w.n; ++i) w.ic[static_cast<std::size_t>(i)] = w.isp[static_cast<std::size_t>(i)];
  for (int i = w.n - 1; i >= 1; --i) {
    const auto iu = static_cast<std::size_t>(i);
    w.ic[static_cast<std::size_t>(t.parent[iu])] += w.ic[iu];
  }
  w.h_mat.topLeftCorner<6, 6>() = w.ic[0];
  for (int i = 1; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const Vec6 f = w.ic[iu] * w.s[iu];
    const int di = hinge_dof(i);
    w.h_mat(di, di) = w.s[iu].dot(f);
    for (int j = t.parent[iu]; j >= 1; j = t.parent[static_cast<std::size_t>(j)]) {
      const double v = w.s[static_cast<std::size_t>(j)].dot(f);
      w.h_mat(hinge_dof(j), di) = v;
      w.h_mat(di, hinge_dof(j)) = v;
    }
    w.h_mat.block<6, 1>(0, di) = f;
    w.h_mat.block<1, 6>(di, 0) = f.transpose();
  }
  w.tau = -bias;  // fudge-factor torques are added while the hinge rows are made
}

/// The joint sag recursion (FastTree::sag) with the forces of this step: each body's classical
/// acceleration from its velocity before (w.vel) and after (`vnew`: w.qd in the old configuration,
/// `corr` the root's spatial-to-classical term), minus its external and contact forces, summed
/// over each hinge's subtree.
void update_sag(Work& w, const FastParams& prm, const std::vector<Vec6>& vnew, const Vector3d& corr) {
  FastTree& t = *w.tree;
  const double h = prm.step;
  const double gain = h * prm.world_cfm;
  const double keep = 1.0 - prm.world_erp;
  for (int i = 0; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const Vector3d r = w.x[iu] - w.o;
    const Vector3d v0 = point_velocity(w.vel[iu], r);
    const Vector3d v1 = point_velocity(vnew[iu], r) + corr;
    w.f_nsub[iu] = t.mass[iu] * (v1 - v0) / h - w.f_ext[iu];
    w.f_sub[iu] = w.f_nsub[iu] - w.f_cont[iu];
  }
  for (int i = w.n - 1; i >= 1; --i) {
    const auto iu = static_cast<std::size_t>(i);
    const auto p = static_cast<std::size_t>(t.parent[iu]);
    w.f_sub[p] += w.f_sub[iu];
    w.f_nsub[p] += w.f_nsub[iu];
    t.sag_load[iu - 1] = w.f_nsub[iu];
    Vector3d& e = t.sag[iu - 1];
    e = keep * e - gain * (w.rot[p].transpose() * w.f_sub[iu]);
  }
}

/// Writes the new state (generalised velocity w.qd) back to ODE: integration as dxStepBody does
/// for the root, joint angles advanced by h * rate, child poses and velocities from kinematics.
void integrate(Work& w, const FastParams& prm) {
  const FastTree& t = *w.tree;
  const double h = prm.step;
  const Vector3d w_old = w.vel[0].head<3>();
  const Vector3d v_old = w.vel[0].tail<3>();
  const Vector3d om = w.qd.segment<3>(0);
  // Classical acceleration of the root centre = spatial acceleration + w x v.
  const Vector3d v_new = w.qd.segment<3>(3) + h * w_old.cross(v_old);
  // New spatial velocities in the old configuration (what the rows constrained).
  thread_local std::vector<Vec6> vnew;
  vnew.resize(static_cast<std::size_t>(w.n));
  vnew[0] = w.qd.head<6>();
  for (int i = 1; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    vnew[iu] = vnew[static_cast<std::size_t>(t.parent[iu])] + w.s[iu] * w.qd[hinge_dof(i)];
  }
  FastTree& tw = *w.tree;
  const bool sagging = prm.joint_sag && w.n > 1;
  thread_local std::vector<Vector3d> old_sag;
  if (prm.contact_drift && sagging) old_sag = tw.sag;
  if (sagging) update_sag(w, prm, vnew, h * w_old.cross(v_old));
  // Where each held body would be if it moved by its own new velocity, integrated as the root
  // is (and as dxStepBody moves every body); the root itself gets exactly that, so no drift.
  thread_local std::vector<Vector3d> pred_x;
  thread_local std::vector<Quaterniond> pred_q;
  pred_x.resize(static_cast<std::size_t>(w.n));
  pred_q.resize(static_cast<std::size_t>(w.n));
  for (int i = 0; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    tw.drift_pos[iu].setZero();
    tw.drift_rot[iu].setZero();
    if (!prm.contact_drift || w.f_cont[iu].squaredNorm() == 0.0) continue;
    const Vector3d r = w.x[iu] - w.o;
    const Vector3d om_old = w.vel[iu].head<3>();
    const Vector3d om_new = vnew[iu].head<3>();
    const Vector3d v0 = point_velocity(w.vel[iu], r);
    const Vector3d v1 = point_velocity(vnew[iu], r) + h * om_old.cross(v0);
    pred_x[iu] = w.x[iu] + h * v1;
    Quaterniond q = w.q[iu];
    q.coeffs() += 0.5 * h * (Quaterniond(0, om_new.x(), om_new.y(), om_new.z()) * w.q[iu]).coeffs();
    pred_q[iu] = q.normalized();
  }
  w.x[0] += h * v_new;
  // dWtoDQ: dq = 0.5 (0, w) q; q += h dq; normalise.
  const Quaterniond wq(0, om.x(), om.y(), om.z());
  Quaterniond dq = wq * w.q0;
  w.q0.coeffs() += 0.5 * h * dq.coeffs();
  w.q0.normalize();
  for (int i = 1; i < w.n; ++i) w.angle[static_cast<std::size_t>(i)] += h * w.qd[hinge_dof(i)];
  w.o = w.x[0];
  w.qd.segment<3>(3) = v_new;
  kinematics(w);
  velocities(w);
  for (int i = 0; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    if (!prm.contact_drift || w.f_cont[iu].squaredNorm() == 0.0) continue;
    // The sag's change moved the body on purpose (compliance, not drift): not counted.
    Vector3d sagged(0, 0, 0);
    for (int k = sagging ? i : 0; k >= 1; k = t.parent[static_cast<std::size_t>(k)]) {
      const auto ku = static_cast<std::size_t>(k);
      sagged += w.rot[static_cast<std::size_t>(t.parent[ku])] * (tw.sag[ku - 1] - old_sag[ku - 1]);
    }
    tw.drift_pos[iu] = w.x[iu] - pred_x[iu] - sagged;
    // The rotation beyond it, world frame (small: a rotation vector from the vector part).
    Quaterniond rel = w.q[iu] * pred_q[iu].conjugate();
    if (rel.w() < 0) rel.coeffs() = -rel.coeffs();
    tw.drift_rot[iu] = 2.0 * rel.vec();
  }
  for (int i = 0; i < w.n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    dBodyID b = t.bodies[iu];
    const dQuaternion qq{w.q[iu].w(), w.q[iu].x(), w.q[iu].y(), w.q[iu].z()};
    dBodySetPosition(b, w.x[iu].x(), w.x[iu].y(), w.x[iu].z());
    dBodySetQuaternion(b, qq);
    const Vector3d wi = w.vel[iu].head<3>();
    const Vector3d vi = point_velocity(w.vel[iu], w.x[iu] - w.o);
    dBodySetLinearVel(b, vi.x(), vi.y(), vi.z());
    dBodySetAngularVel(b, wi.x(), wi.y(), wi.z());
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
  }
  tw.angles.resize(static_cast<std::size_t>(w.n - 1));
  for (int i = 1; i < w.n; ++i) tw.angles[static_cast<std::size_t>(i - 1)] = w.angle[static_cast<std::size_t>(i)];
  tw.warm = true;
  w.owner = &tw;
  w.stamp = ++tw.stamp;
}

struct Rows {
  MatrixXd j;
  VectorXd c, cfm, lo, hi;
  std::vector<int> unit_col;  // column of a row that is a unit vector (hinge rows), else -1
  RowPattern pattern;         // nonzero columns per hinge row / per contact's rows
  int m = 0;
  void reset(int rows, int cols) {
    j.setZero(rows, cols);
    pattern.clear();
    unit_col.assign(static_cast<std::size_t>(rows), -1);
    c.setZero(rows);
    cfm.setZero(rows);
    lo.setConstant(rows, -dInfinity);
    hi.setConstant(rows, dInfinity);
    m = 0;
  }
};

/// Adds sign * (row of the velocity of point p of body `body` along d) to row r.
void add_point_row(Rows& rows, int r, const Work& w, int body, const Vector3d& p, const Vector3d& d, double sign) {
  Vec6 f;
  f.head<3>() = (p - w.o).cross(d);
  f.tail<3>() = d;
  rows.j.block<1, 6>(r, w.offset) += sign * f.transpose();
  for (int i = body; i >= 1; i = w.tree->parent[static_cast<std::size_t>(i)])
    rows.j(r, w.offset + hinge_dof(i)) += sign * w.s[static_cast<std::size_t>(i)].dot(f);
}

int hinge_rows(Work& w, Rows& rows, const FastParams& prm, double world_cfm, bool count_only) {
  const FastTree& t = *w.tree;
  int added = 0;
  for (int i = 1; i < w.n; ++i) {
    const FastHinge& hg = t.hinges[static_cast<std::size_t>(i) - 1];
    const double angle = w.angle[static_cast<std::size_t>(i)];
    int limit = 0;
    double err = 0;
    if ((hg.lo >= -std::numbers::pi || hg.hi <= std::numbers::pi) && hg.lo <= hg.hi) {
      if (angle <= hg.lo) {
        limit = 1;
        err = angle - hg.lo;
      } else if (angle >= hg.hi) {
        limit = 2;
        err = angle - hg.hi;
      }
    }
    bool powered = hg.fmax > 0;
    if (!powered && limit == 0) continue;
    ++added;
    if (count_only) continue;
    const int r = rows.m++;
    const int col = w.offset + hinge_dof(i);
    rows.j(r, col) = 1.0;
    rows.unit_col[static_cast<std::size_t>(r)] = col;
    rows.pattern.cols.push_back(col);
    rows.pattern.close_group(1);
    rows.cfm[r] = world_cfm;
    if (limit != 0 && hg.lo == hg.hi) powered = false;
    const double vel = dJointGetHingeParam(hg.joint, dParamVel);
    if (powered) {
      rows.cfm[r] = hg.cfm;
      if (limit == 0) {
        rows.c[r] = vel;
        rows.lo[r] = -hg.fmax;
        rows.hi[r] = hg.fmax;
      } else {
        double fm = hg.fmax;
        if (vel > 0 || (vel == 0 && limit == 2)) fm = -fm;
        if ((limit == 1 && vel > 0) || (limit == 2 && vel < 0)) fm *= hg.fudge;
        w.tau[hinge_dof(i)] += -fm;  // -fm on body 1 (child), +fm on body 2 about the axis
      }
    }
    if (limit != 0) {
      // The stop pulls the joint back to kStopRelease inside its range, not exactly onto it. In
      // ODE's step the soft hinge rows let a stopped joint read slightly inside its range within
      // a few steps; here the joint is an exact coordinate and would converge onto the stop from
      // outside and stay there, and the hinge effector ignores every command for a joint that is
      // not strictly inside its range: the joint would be stuck with its last velocity.
      err += limit == 1 ? -kStopRelease : kStopRelease;
      rows.c[r] = -(hg.stop_erp / prm.step) * err;
      rows.cfm[r] = hg.stop_cfm;
      if (hg.lo == hg.hi) {
        rows.lo[r] = -dInfinity;
        rows.hi[r] = dInfinity;
      } else {
        const double rate = w.qd[hinge_dof(i)];
        if (limit == 1) {
          rows.lo[r] = 0;
          rows.hi[r] = dInfinity;
          if (hg.bounce > 0 && rate < 0) rows.c[r] = std::max(rows.c[r], -hg.bounce * rate);
        } else {
          rows.lo[r] = -dInfinity;
          rows.hi[r] = 0;
          if (hg.bounce > 0 && rate > 0) rows.c[r] = std::min(rows.c[r], -hg.bounce * rate);
        }
      }
    }
  }
  return added;
}

int friction_rows(const dSurfaceParameters& s) {
  const double mu2 = (s.mode & dContactMu2) != 0 ? s.mu2 : s.mu;
  return (s.mu > 0 ? 1 : 0) + (mu2 > 0 ? 1 : 0);
}

struct Island {
  std::vector<Work*> works;
  std::vector<FastContact*> contacts;
};

thread_local std::vector<Work> t_works;
/// fast_step's per-step bookkeeping, kept between steps so that a step allocates nothing.
struct StepScratch {
  std::vector<char> touched, awake, island_awake;
  std::vector<std::array<int, 2>> ctree;
  std::vector<int> up, island_of;
  std::vector<Island> islands;  // the first `count` are this step's
  std::size_t count = 0;
};
thread_local StepScratch t_scratch;
thread_local Rows t_rows;
thread_local Soles t_soles;

/// Which of the island's soles the ground contacts of `body` (> 0) act through: one per branch of
/// the tree (a leg), at the deepest body that all of its contacts this step hang from.
/// Why: ODE's hinge rows are soft within a step too (u = CFM * force per row), and the rows in
/// series between a foot and the torso, 6 * 1e-5 m/s per N, are more compliant than the foot's
/// four contacts (1e-4 / 4). Where the load moves between the feet (a landing) that decides the
/// split in the step; the joint sag (FastTree::sag) gives the same yield, but one step later.
struct SoleOf {
  const Work* w;
  int top, at;
};
int sole_of(std::vector<SoleOf>& soles, const Work& w, int body) {
  const std::vector<int>& parent = w.tree->parent;
  auto up = [&](int i) { return parent[static_cast<std::size_t>(i)]; };
  int top = body;
  while (up(top) > 0) top = up(top);
  for (std::size_t s = 0; s < soles.size(); ++s) {
    SoleOf& so = soles[s];
    if (so.w != &w || so.top != top) continue;
    auto depth = [&](int i) {
      int d = 0;
      for (; i > 0; i = up(i)) ++d;
      return d;
    };
    int a = so.at, b = body, da = depth(a), db = depth(b);
    for (; da > db; --da) a = up(a);
    for (; db > da; --db) b = up(b);
    while (a != b) {
      a = up(a);
      b = up(b);
    }
    so.at = a;
    return static_cast<int>(s);
  }
  soles.push_back({&w, top, body});
  return static_cast<int>(soles.size()) - 1;
}

/// The tie of each sole: CFM of the hinge rows in series (world CFM each, linear rows; the angular
/// rows' share, CFM times the lever arm squared, is left out) and the sag's change that the
/// contacts do not decide, sum over the chain of -ERP e / h - CFM F_rest (FastTree::sag_load).
void sole_ties(const std::vector<SoleOf>& in, Soles& soles, const FastParams& prm) {
  for (const SoleOf& so : in) {
    const FastTree& t = *so.w->tree;
    Vector3d c(0, 0, 0);
    int hinges = 0;
    for (int k = so.at; k >= 1; k = t.parent[static_cast<std::size_t>(k)], ++hinges) {
      const auto ku = static_cast<std::size_t>(k);
      const Matrix3d& rp = so.w->rot[static_cast<std::size_t>(t.parent[ku])];
      c -= prm.world_erp / prm.step * (rp * t.sag[ku - 1]) + prm.world_cfm * t.sag_load[ku - 1];
    }
    soles.cfm.push_back(hinges * prm.world_cfm);
    soles.c.push_back(c);
  }
}

const FastBodyRef* ref_of(dBodyID b) { return b == nullptr ? nullptr : static_cast<const FastBodyRef*>(dBodyGetData(b)); }

void step_island(Island& isl, const FastParams& prm, double world_cfm, double world_erp) {
  const double h = prm.step;
  int cols = 0;
  int m = 0;
  Rows& rows = t_rows;
  for (Work* w : isl.works) {
    w->offset = cols;
    cols += w->dof;
    m += hinge_rows(*w, rows, prm, world_cfm, true);
  }
  for (FastContact* c : isl.contacts) m += 1 + friction_rows(c->surface);
  rows.reset(m, cols);
  for (Work* w : isl.works) hinge_rows(*w, rows, prm, world_cfm, false);
  const bool with_soles = prm.leg_compliance && prm.joint_sag && world_cfm > 0;
  thread_local std::vector<SoleOf> sole_list;
  sole_list.clear();
  if (with_soles) t_soles.reset(m);

  struct ContactRows {
    FastContact* c;
    int first;
    int count;
    Vector3d dir[3];
    Work* work[2];  // the trees of b1 and b2 in this island (null: static geometry)
  };
  thread_local std::vector<ContactRows> crow;
  crow.clear();
  for (FastContact* fc : isl.contacts) {
    const dSurfaceParameters& s = fc->surface;
    const Vector3d n = v3(fc->geom.normal);
    const Vector3d p = v3(fc->geom.pos);
    Vector3d t1, t2;
    dVector3 nn{n.x(), n.y(), n.z(), 0}, a1, a2;
    dPlaneSpace(nn, a1, a2);
    t1 = v3(a1);
    t2 = v3(a2);
    const FastBodyRef* r1 = ref_of(fc->b1);
    const FastBodyRef* r2 = ref_of(fc->b2);
    Work* w1 = nullptr;
    Work* w2 = nullptr;
    for (Work* w : isl.works) {
      if (r1 != nullptr && w->tree == r1->tree) w1 = w;
      if (r2 != nullptr && w->tree == r2->tree) w2 = w;
    }
    // The held bodies' integration drift at this point (FastTree::drift_pos), to be taken back.
    Vector3d drift(0, 0, 0);
    if (prm.contact_drift) {
      auto at_point = [&](const Work* w, const FastBodyRef* ref) -> Vector3d {
        const auto i = static_cast<std::size_t>(ref->index);
        return ref->tree->drift_pos[i] + ref->tree->drift_rot[i].cross(p - w->x[i]);
      };
      if (w1 != nullptr) drift += at_point(w1, r1);
      if (w2 != nullptr) drift -= at_point(w2, r2);
    }
    ContactRows cr{fc, rows.m, 1 + friction_rows(s), {n, t1, t2}, {w1, w2}};
    // The contact's rows touch the root coordinates and the hinges up the chain of each body.
    auto add_chain = [&](const Work* w, int body) {
      std::vector<int>& pc = rows.pattern.cols;
      const auto first = static_cast<std::ptrdiff_t>(rows.pattern.col_begin.back());
      auto add = [&](int col) {
        if (std::find(pc.begin() + first, pc.end(), col) == pc.end()) pc.push_back(col);
      };
      for (int k = 0; k < 6; ++k) add(w->offset + k);
      for (int i = body; i >= 1; i = w->tree->parent[static_cast<std::size_t>(i)]) add(w->offset + hinge_dof(i));
    };
    if (w1 != nullptr) add_chain(w1, r1->index);
    if (w2 != nullptr) add_chain(w2, r2->index);
    const double mu2 = (s.mode & dContactMu2) != 0 ? s.mu2 : s.mu;
    Vector3d dirs[3] = {n, t1, t2};
    int k = 0;
    for (int d = 0; d < 3; ++d) {
      if (d == 1 && !(s.mu > 0)) continue;
      if (d == 2 && !(mu2 > 0)) continue;
      const int r = rows.m++;
      cr.dir[k++] = dirs[d];
      if (w1 != nullptr) add_point_row(rows, r, *w1, r1->index, p, dirs[d], 1.0);
      if (w2 != nullptr) add_point_row(rows, r, *w2, r2->index, p, dirs[d], -1.0);
      if (d == 0) {
        const double erp = (s.mode & dContactSoftERP) != 0 ? s.soft_erp : world_erp;
        const double depth = std::max(fc->geom.depth - prm.surface_layer, 0.0);
        double c = std::min(erp / h * depth, prm.max_correcting_vel);
        if ((s.mode & dContactBounce) != 0 && s.bounce_vel >= 0) {
          // outgoing velocity from the velocities at the start of the step
          double outgoing = 0;
          for (const Work* w : isl.works)
            outgoing += rows.j.row(r).segment(w->offset, w->dof).dot(w->qd);
          if (-outgoing > s.bounce_vel) c = std::max(c, s.bounce * -outgoing);
        }
        rows.c[r] = c - n.dot(drift) / h;
        rows.cfm[r] = (s.mode & dContactSoftCFM) != 0 ? s.soft_cfm : world_cfm;
        rows.lo[r] = 0;
        rows.hi[r] = dInfinity;
      } else {
        rows.c[r] = -dirs[d].dot(drift) / h;
        const bool slip = (s.mode & (d == 1 ? dContactSlip1 : dContactSlip2)) != 0;
        rows.cfm[r] = slip ? (d == 1 ? s.slip1 : s.slip2) : world_cfm;
        const double mu = d == 1 ? s.mu : mu2;
        rows.lo[r] = -mu;
        rows.hi[r] = mu;
      }
    }
    rows.pattern.close_group(k);
    if (with_soles && w1 != nullptr && w2 == nullptr && r1->index > 0) {
      const int so = sole_of(sole_list, *w1, r1->index);
      for (int q = 0; q < k; ++q) {
        t_soles.of_row[static_cast<std::size_t>(cr.first + q)] = so;
        t_soles.dir[static_cast<std::size_t>(cr.first + q)] = cr.dir[q];
      }
    }
    crow.push_back(cr);
  }

  thread_local VectorXd lambda, qd, p;
  thread_local MatrixXd hm;
  qd.resize(cols);
  const bool soft = m > 0 && (rows.cfm.head(m).array() > 0.0).all();
  if (soft) {
    // Every row is soft: the LCP in velocity space, one cols x cols solve per pivot.
    hm.setZero(cols, cols);
    p.resize(cols);
    for (Work* w : isl.works) {
      hm.block(w->offset, w->offset, w->dof, w->dof) = w->h_mat;
      p.segment(w->offset, w->dof).noalias() = w->h_mat * w->qd + h * w->tau;
    }
    if (!sole_list.empty()) sole_ties(sole_list, t_soles, prm);
    solve_velocity_lcp(hm, p, rows.j, rows.pattern, rows.c, rows.cfm, rows.lo, rows.hi, h, qd, lambda,
                       sole_list.empty() ? nullptr : &t_soles);
  } else {
    for (Work* w : isl.works) {
      w->llt.compute(w->h_mat);
      qd.segment(w->offset, w->dof) = w->qd + h * w->llt.solve(w->tau);
    }
  }
  if (m > 0 && !soft) {
    MatrixXd y(cols, m);
    for (Work* w : isl.works)
      y.middleRows(w->offset, w->dof) = w->llt.solve(rows.j.middleCols(w->offset, w->dof).transpose());
    MatrixXd a(m, m);
    for (int r = 0; r < m; ++r) {
      const int col = rows.unit_col[static_cast<std::size_t>(r)];
      if (col >= 0)
        a.row(r) = y.row(col);
      else
        a.row(r).noalias() = rows.j.row(r) * y;
    }
    a.diagonal() += rows.cfm / h;
    const VectorXd b = (rows.c - rows.j * qd) / h;
    solve_box_lcp(a, b, rows.lo, rows.hi, lambda);
    qd += h * (y * lambda);
  }
  for (const ContactRows& cr : crow) {
    Vector3d f(0, 0, 0);
    for (int k = 0; k < cr.count; ++k) f += cr.dir[k] * lambda[cr.first + k];
    for (int side = 0; side < 2; ++side) {  // the force on b1, and its reaction on b2
      if (cr.work[side] == nullptr) continue;
      const FastBodyRef* ref = ref_of(side == 0 ? cr.c->b1 : cr.c->b2);
      cr.work[side]->f_cont[static_cast<std::size_t>(ref->index)] += side == 0 ? f : Vector3d(-f);
    }
    if (cr.c->feedback == nullptr) continue;
    cr.c->feedback->f1[0] = f.x();
    cr.c->feedback->f1[1] = f.y();
    cr.c->feedback->f1[2] = f.z();
  }
  for (Work* w : isl.works) {
    w->qd = qd.segment(w->offset, w->dof);
    integrate(*w, prm);
  }
}

int find_root(std::vector<int>& up, int i) {
  while (up[static_cast<std::size_t>(i)] != i) i = up[static_cast<std::size_t>(i)] = up[static_cast<std::size_t>(up[static_cast<std::size_t>(i)])];
  return i;
}

}  // namespace

void build_fast_tree(FastTree& tree, const std::vector<dBodyID>& bodies, const std::vector<int>& parent,
                     const std::vector<dJointID>& hinges) {
  if (bodies.empty() || parent.size() != bodies.size() || hinges.size() + 1 != bodies.size() || parent[0] != -1)
    throw std::invalid_argument("fast tree: need n bodies, n parents (root -1) and n-1 hinges");
  tree = FastTree{};
  tree.bodies = bodies;
  tree.parent = parent;
  const std::size_t n = bodies.size();
  tree.refs.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && (parent[i] < 0 || static_cast<std::size_t>(parent[i]) >= i))
      throw std::invalid_argument("fast tree: parents must come before children");
    dMass m;
    dBodyGetMass(bodies[i], &m);
    tree.mass.push_back(m.mass);
    tree.inertia.push_back(rot3(m.I));
    const Matrix3d& in = tree.inertia.back();
    tree.isotropic.push_back(in.isDiagonal(0.0) && in(0, 0) == in(1, 1) && in(1, 1) == in(2, 2));
    tree.refs[i] = {&tree, static_cast<int>(i)};
    dBodySetData(bodies[i], &tree.refs[i]);
  }
  for (std::size_t i = 1; i < n; ++i) {
    dJointID j = hinges[i - 1];
    if (dJointGetBody(j, 0) != bodies[i] || dJointGetBody(j, 1) != bodies[static_cast<std::size_t>(parent[i])])
      throw std::invalid_argument("fast tree: hinge i-1 must attach body i (body 1) to its parent (body 2)");
    dBodyID c = bodies[i];
    dBodyID p = bodies[static_cast<std::size_t>(parent[i])];
    dVector3 a, ax;
    dJointGetHingeAnchor(j, a);
    dJointGetHingeAxis(j, ax);
    const Matrix3d rp = rot3(dBodyGetRotation(p));
    const Matrix3d rc = rot3(dBodyGetRotation(c));
    FastHinge hg;
    hg.joint = j;
    hg.axis = (rp.transpose() * v3(ax)).normalized();
    hg.anchor_parent = rp.transpose() * (v3(a) - v3(dBodyGetPosition(p)));
    hg.anchor_child = rc.transpose() * (v3(a) - v3(dBodyGetPosition(c)));
    hg.lo = dJointGetHingeParam(j, dParamLoStop);
    hg.hi = dJointGetHingeParam(j, dParamHiStop);
    hg.fmax = dJointGetHingeParam(j, dParamFMax);
    hg.cfm = dJointGetHingeParam(j, dParamCFM);
    hg.stop_erp = dJointGetHingeParam(j, dParamStopERP);
    hg.stop_cfm = dJointGetHingeParam(j, dParamStopCFM);
    hg.fudge = dJointGetHingeParam(j, dParamFudgeFactor);
    hg.bounce = dJointGetHingeParam(j, dParamBounce);
    tree.hinges.push_back(hg);
  }
  tree.steps_left.assign(n, dBodyGetAutoDisableSteps(bodies[0]));
  tree.disabled_by_us.assign(n, 0);
  tree.sag.assign(n - 1, Eigen::Vector3d::Zero());
  tree.sag_load.assign(n - 1, Eigen::Vector3d::Zero());
  tree.drift_pos.assign(n, Eigen::Vector3d::Zero());
  tree.drift_rot.assign(n, Eigen::Vector3d::Zero());
  tree.idle_steps = dBodyGetAutoDisableSteps(bodies[0]);
  const double lt = dBodyGetAutoDisableLinearThreshold(bodies[0]);
  const double at = dBodyGetAutoDisableAngularThreshold(bodies[0]);
  tree.lin_threshold_sq = lt * lt;
  tree.ang_threshold_sq = at * at;
}

void fast_step(const FastParams& prm, const std::vector<FastTree*>& trees, std::vector<FastContact>& contacts) {
  const std::size_t nt = trees.size();
  if (t_works.size() < nt) t_works.resize(nt);
  StepScratch& sc = t_scratch;
  std::vector<char>& touched = sc.touched;
  touched.assign(nt, 0);
  auto tree_index = [&](const FastBodyRef* r) -> int {
    if (r == nullptr) return -1;
    for (std::size_t i = 0; i < nt; ++i)
      if (trees[i] == r->tree) return static_cast<int>(i);
    return -1;
  };
  // Contacts: body 1 never static (dJointAttach swaps and reverses the normal).
  std::vector<std::array<int, 2>>& ctree = sc.ctree;
  ctree.resize(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    FastContact& c = contacts[k];
    if (c.b1 == nullptr) {
      std::swap(c.b1, c.b2);
      for (int i = 0; i < 3; ++i) c.geom.normal[i] = -c.geom.normal[i];
    }
    ctree[k] = {tree_index(ref_of(c.b1)), tree_index(ref_of(c.b2))};
    for (int t : ctree[k])
      if (t >= 0) touched[static_cast<std::size_t>(t)] = 1;
  }
  // Auto-disable (before stepping, with the velocities of the last step).
  std::vector<char>& awake = sc.awake;
  awake.assign(nt, 0);
  for (std::size_t ti = 0; ti < nt; ++ti) {
    FastTree& t = *trees[ti];
    const bool has_joints = t.bodies.size() > 1 || touched[ti] != 0;
    for (std::size_t i = 0; i < t.bodies.size(); ++i) {
      dBodyID b = t.bodies[i];
      if (dBodyIsEnabled(b) == 0) continue;
      if (t.disabled_by_us[i] != 0) {  // woken from outside (dBodyEnable resets the countdown)
        t.disabled_by_us[i] = 0;
        t.steps_left[i] = t.idle_steps;
      }
      if (dBodyGetAutoDisableFlag(b) == 0 || !has_joints) {
        awake[ti] = 1;
        continue;
      }
      const bool idle = v3(dBodyGetLinearVel(b)).squaredNorm() <= t.lin_threshold_sq &&
                        v3(dBodyGetAngularVel(b)).squaredNorm() <= t.ang_threshold_sq;
      t.steps_left[i] = idle ? t.steps_left[i] - 1 : t.idle_steps;
      if (t.steps_left[i] > 0) awake[ti] = 1;
    }
  }
  // Islands: trees joined by contacts; an island is stepped if any of its trees is awake.
  std::vector<int>& up = sc.up;
  up.resize(nt);
  std::iota(up.begin(), up.end(), 0);
  for (const auto& ct : ctree)
    if (ct[0] >= 0 && ct[1] >= 0) up[static_cast<std::size_t>(find_root(up, ct[0]))] = find_root(up, ct[1]);
  std::vector<char>& island_awake = sc.island_awake;
  island_awake.assign(nt, 0);
  for (std::size_t ti = 0; ti < nt; ++ti)
    if (awake[ti] != 0) island_awake[static_cast<std::size_t>(find_root(up, static_cast<int>(ti)))] = 1;
  std::vector<Island>& islands = sc.islands;
  sc.count = 0;
  std::vector<int>& island_of = sc.island_of;
  island_of.assign(nt, -1);
  for (std::size_t ti = 0; ti < nt; ++ti) {
    FastTree& t = *trees[ti];
    const auto root = static_cast<std::size_t>(find_root(up, static_cast<int>(ti)));
    if (island_awake[root] == 0) {
      for (std::size_t i = 0; i < t.bodies.size(); ++i) {
        dBodySetLinearVel(t.bodies[i], 0, 0, 0);
        dBodySetAngularVel(t.bodies[i], 0, 0, 0);
        dBodyDisable(t.bodies[i]);
        t.disabled_by_us[i] = 1;
      }
      t.warm = false;  // velocities zeroed here: read them back on waking
      continue;
    }
    for (std::size_t i = 0; i < t.bodies.size(); ++i) {
      if (dBodyIsEnabled(t.bodies[i]) == 0) {
        dBodyEnable(t.bodies[i]);  // island auto-enable; our countdown is kept, as ODE keeps its own
      }
      t.disabled_by_us[i] = 0;
    }
    if (island_of[root] < 0) {
      island_of[root] = static_cast<int>(sc.count++);
      if (islands.size() < sc.count) islands.emplace_back();
      islands[sc.count - 1].works.clear();
      islands[sc.count - 1].contacts.clear();
    }
    Work& w = t_works[ti];
    w.tree = &t;
    prepare(w, prm);
    islands[static_cast<std::size_t>(island_of[root])].works.push_back(&w);
  }
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const int t = ctree[k][0] >= 0 ? ctree[k][0] : ctree[k][1];
    if (t < 0) continue;
    const int isl = island_of[static_cast<std::size_t>(find_root(up, t))];
    if (isl >= 0) islands[static_cast<std::size_t>(isl)].contacts.push_back(&contacts[k]);
  }
  for (std::size_t i = 0; i < sc.count; ++i) step_island(islands[i], prm, prm.world_cfm, prm.world_erp);
}

}  // namespace gaitswarm::sim::detail
