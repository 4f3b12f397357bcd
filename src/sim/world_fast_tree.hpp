#pragma once
/// Internals of the Fast-mode stepper shared by its two halves: the articulated-tree dynamics
/// (world_fast_tree.cpp: kinematics, mass matrix and bias forces, joint sag, integration) and the
/// step (world_fast.cpp: constraint rows, islands, the LCP, contacts). Not part of any interface.

#include <ode/ode.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/world_fast.hpp"

namespace gaitswarm::sim::detail::fast {

using Vec6 = Eigen::Matrix<double, 6, 1>;  // spatial vector: angular part first, then linear
using Mat6 = Eigen::Matrix<double, 6, 6>;

inline Eigen::Vector3d v3(const dReal* p) { return {p[0], p[1], p[2]}; }

/// Per-step working data of one tree (kept between steps to avoid allocations).
struct Work {
  FastTree* tree = nullptr;
  const FastTree* owner = nullptr;  // whose state the arrays below hold after integrate
  std::uint64_t stamp = 0;          // owner->stamp at that time
  int n = 0;       // bodies
  int dof = 0;     // 6 + hinges
  int offset = 0;  // first column in the island system
  Eigen::Vector3d o{0, 0, 0};  // reference point: root centre
  Eigen::Quaterniond q0;
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::Matrix3d> rot;
  std::vector<Eigen::Vector3d> x;
  std::vector<Vec6> s;    // hinge motion subspace at o (index = body)
  std::vector<Vec6> vel;  // spatial velocity at o
  std::vector<double> angle;
  Eigen::VectorXd qd, tau;
  Eigen::MatrixXd h_mat;
  Eigen::LLT<Eigen::MatrixXd> llt;
  std::vector<Mat6> isp, ic;
  std::vector<Vec6> acc, force;
  std::vector<Eigen::Vector3d> f_ext;   // gravity + accumulated force per body, this step, N
  std::vector<Eigen::Vector3d> f_cont;  // contact force per body, this step, N
  std::vector<Eigen::Vector3d> f_sub;   // scratch: force on each subtree from its parent
  std::vector<Eigen::Vector3d> f_nsub;  // scratch: the same without the subtree's contact forces
};

/// Column of body i's hinge in a tree's coordinates (0-5: the root's angular and linear velocity).
inline int hinge_dof(int body) { return 5 + body; }

/// Takes the tree's state (the stepper's own copy while warm, else read from ODE) and builds the
/// joint-space mass matrix w.h_mat and the free generalised force w.tau.
void prepare(Work& w, const FastParams& prm);
/// Writes the new state (generalised velocity w.qd) back to ODE: integration as dxStepBody does
/// for the root, joint angles advanced by h * rate, child poses and velocities from kinematics;
/// updates the joint sag and the contact drift.
void integrate(Work& w, const FastParams& prm);

}  // namespace gaitswarm::sim::detail::fast
