#pragma once
/// Fast physics mode (`PhysicsMode::Fast`): a reduced-coordinate stepper for the World's bodies.
///
/// Exact mode hands ODE's dWorldStep a maximal-coordinate system (6 DOF per body, 5 constraint rows
/// per hinge, ~160 rows for one NAO) and pays for a dense LCP of that size. Fast mode keeps ODE for
/// storage, collision and sensors, but steps every articulated tree (a robot: torso root plus one
/// hinge per other body; or a free body such as the ball) in joint space: 6 + 22 coordinates,
/// hinge constraints satisfied exactly, and an LCP only for the rows that need one (hinge motors
/// and stops, contacts). The light collider-less joint bodies, which make dWorldQuickStep diverge,
/// are just terms of the joint-space mass matrix here.
///
/// It reproduces what dWorldStep does with the same data: semi-implicit Euler with ODE's row
/// definitions (motor rows with FMax, stop rows with StopERP/StopCFM/bounce/fudge factor, contact
/// rows with soft ERP/CFM, slip and surface layer, all CFM and right-hand sides scaled by 1/h),
/// ODE's implicit gyroscopic torque, ODE's auto-disable rules and island auto-enable through
/// contacts, and dJointFeedback-style contact forces. What differs is the discretisation of the
/// joint constraints (exact instead of soft, ERP-stabilised rows; their give is modelled by the
/// joint sag and, within the step, by the legs' compliance at the ground contacts), so
/// trajectories agree with Exact mode to within the tolerances in docs/simulator.md "Fast mode",
/// not bit for bit.

#include <ode/ode.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace gaitswarm::sim::detail {

/// One hinge of a tree, in the frames of the zero pose (all bodies unrotated at angle 0).
struct FastHinge {
  dJointID joint = nullptr;
  Eigen::Vector3d axis{1, 0, 0};           ///< unit axis, parent (= child) body frame
  Eigen::Vector3d anchor_parent{0, 0, 0};  ///< anchor relative to the parent's centre, parent frame, m
  Eigen::Vector3d anchor_child{0, 0, 0};   ///< anchor relative to the child's centre, child frame, m
  double lo = 0, hi = 0;                   ///< stops, rad
  double fmax = 0;                         ///< motor force limit, N m
  double cfm = 0, stop_erp = 0, stop_cfm = 0, fudge = 0, bounce = 0;
};

struct FastTree;

/// What the ODE body's user data points at in Fast mode.
struct FastBodyRef {
  FastTree* tree = nullptr;
  int index = 0;
};

/// An articulated tree over ODE bodies; parents come before children, body 0 is the root and
/// body i > 0 is attached to parent[i] by hinges[i - 1].
struct FastTree {
  std::vector<dBodyID> bodies;
  std::vector<int> parent;
  std::vector<FastHinge> hinges;
  std::vector<double> mass;                ///< kg
  std::vector<Eigen::Matrix3d> inertia;    ///< about the centre, body frame, kg m^2
  std::vector<char> isotropic;             ///< inertia = c * identity: no gyroscopic torque
  std::vector<FastBodyRef> refs;           ///< dBodyGetData targets (stable addresses)
  // ODE auto-disable bookkeeping (per body, util.cpp dInternalHandleAutoDisabling semantics).
  std::vector<int> steps_left;
  std::vector<char> disabled_by_us;
  int idle_steps = 10;
  double lin_threshold_sq = 1e-4;
  double ang_threshold_sq = 1e-4;
  /// The state the last fast_step wrote to the bodies is still theirs (nothing moved them since):
  /// the next step takes it from the stepper's own copy instead of reading ODE back. The owner
  /// clears it whenever it moves bodies itself (a placement, the divergence guard, the ball).
  bool warm = false;
  std::uint64_t stamp = 0;     ///< steps written, to match the stepper's copy
  std::vector<double> angles;  ///< hinge angles in hinge order, rad, while warm
  /// Per hinge: how far the child's anchor sits from the parent's, parent frame, m. ODE's hinge
  /// rows are soft (world CFM, ERP): a joint carrying force F settles F h CFM / ERP apart
  /// (1e-6 m/N), which decides how the weight splits between feet and toes. Fast mode keeps
  /// that sag as a state, e <- (1 - ERP) e - h CFM F, the same recursion as ODE's joint error,
  /// with F the force the parent exerts on the child's subtree in the step.
  std::vector<Eigen::Vector3d> sag;
  /// Per hinge: the force the parent exerted on the child's subtree in the last step, without the
  /// subtree's contact forces (world frame, N): the part of the sag's next change that the
  /// contacts do not decide (FastParams::leg_compliance).
  std::vector<Eigen::Vector3d> sag_load;
  /// Per body held by contacts in the last step: how far the step's integration moved it beyond
  /// what its new velocity says (centre, m; rotation vector, rad). Advancing the joint angles by h
  /// times their rates moves a body along the arc those rates sweep, so a foot that the contact
  /// rows hold still at the velocity level creeps by O(h^2 rate^2) per step; ODE's maximal
  /// coordinates move each body by its own velocity and leave that error in the joints. The next
  /// step's contact rows take it back (FastParams::contact_drift). Zero after a cold start.
  std::vector<Eigen::Vector3d> drift_pos, drift_rot;
};

/// Builds a tree from ODE bodies in their zero pose (joint angles 0) and the hinges attaching
/// bodies 1..n-1 (`hinges[i - 1]` has body i as ODE body 1 and parent[i] as body 2). Reads masses,
/// anchors, axes and joint parameters from ODE. Sets each body's user data to its FastBodyRef, so
/// the tree must not move in memory afterwards. Throws std::invalid_argument on a malformed tree.
void build_fast_tree(FastTree& tree, const std::vector<dBodyID>& bodies, const std::vector<int>& parent,
                     const std::vector<dJointID>& hinges);

/// One contact point as dCollide reported it, with the combined surface, between b1 (never null)
/// and b2 (null: static geometry). `feedback` (optional) receives the force on b1, as
/// dJointFeedback::f1 would.
struct FastContact {
  dContactGeom geom;
  dSurfaceParameters surface;
  dBodyID b1 = nullptr;
  dBodyID b2 = nullptr;
  dJointFeedback* feedback = nullptr;
};

struct FastParams {
  double step = 0.02;           ///< s
  double gravity_z = -9.81;     ///< m/s^2
  double world_cfm = 1e-5;      ///< CFM of rows that set none (dWorldSetCFM)
  double world_erp = 0.2;       ///< ERP of contacts without soft ERP (dWorldSetERP)
  double surface_layer = 0.0;   ///< contact depth that is not corrected, m
  double max_correcting_vel = 1e300;  ///< contact correcting-velocity cap, m/s
  bool joint_sag = true;        ///< model the soft hinge rows' positional sag (FastTree::sag)
  bool contact_drift = true;    ///< contact rows take back held bodies' drift (FastTree::drift_pos)
  /// Within the step, contacts with the ground see the soft hinge rows between their body and the
  /// root (the sag's change, lumped at the contacts: world_fast.cpp `sole_of`); needs joint_sag.
  bool leg_compliance = true;
};

/// Steps the trees one time step: auto-disable, islands (trees joined by contacts), joint-space
/// dynamics with an LCP for motors, stops and contacts, integration and write-back to ODE bodies
/// (poses, velocities; force accumulators cleared). Trees whose bodies are all disabled are not
/// stepped; their accumulators are cleared too.
void fast_step(const FastParams& params, const std::vector<FastTree*>& trees, std::vector<FastContact>& contacts);

}  // namespace gaitswarm::sim::detail
