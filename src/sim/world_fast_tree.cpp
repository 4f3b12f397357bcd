// Fast mode, the articulated trees: kinematics, the composite-rigid-body mass matrix and the
// Newton-Euler bias forces, the joint sag, integration and write-back (world_fast_tree.hpp).
#include "sim/world_fast_tree.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace gaitswarm::sim::detail {
namespace fast {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;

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

}  // namespace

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

namespace {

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

}  // namespace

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

}  // namespace fast

using Eigen::Matrix3d;
using fast::v3;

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
    tree.inertia.push_back(fast::rot3(m.I));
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
    const Matrix3d rp = fast::rot3(dBodyGetRotation(p));
    const Matrix3d rc = fast::rot3(dBodyGetRotation(c));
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

}  // namespace gaitswarm::sim::detail
