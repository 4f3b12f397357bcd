#pragma once
/// The physics of one field of the embedded simulator: NAO robots (and a ball) in ODE, built and
/// stepped as rcssserver3d 0.7.3 does (spec: simspark-nao.md sections 5, 6, 10).
///
/// A World knows nothing about the network, play modes or what is being trained. The server
/// (sim::Simulation) owns one World per field: one shared field, or one per agent with
/// `--isolated`. Frames: world x toward the right team's goal, y left, z up; robot body frame
/// x = right, y = forward, z = up. All values SI (radians, m, N, m/s^2, rad/s).
///
/// Contract used by the simulation loop, once per 0.02 s cycle:
///   1. set_joint_velocity() for every hinge command read this cycle (applied immediately, as
///      rcssserver3d writes dParamVel while parsing);
///   2. place_robot()/translate_robot() for beam, init and trainer commands;
///   3. step(): pre-physics (accelerometer sampling, drag, contact reset), collision,
///      one ODE step, post-physics;
///   4. sense() for each robot: the state after that step.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gaitswarm/nao/robot_model.hpp"

namespace gaitswarm::sim {

enum class PhysicsMode {
  Exact,  ///< dWorldStep(0.02) once per cycle, bodies/joints/contacts in rcssserver3d's order
  /// Joint-space (reduced-coordinate) stepper with the same bodies, rows, contacts, auto-disable and
  /// sensors; hinge constraints exact instead of ODE's soft rows. Several times cheaper per step,
  /// within the "Fast mode" tolerances of docs/simulator.md on every recorded trace, not bit-exact.
  Fast,
};

struct WorldParams {
  PhysicsMode physics = PhysicsMode::Exact;
  bool with_ball = true;
  /// Fast mode only: contact rows take back the integration drift of the bodies they hold
  /// (docs/simulator.md "Contact drift"). Off only to measure what it does.
  bool fast_contact_drift = true;
  /// Fast mode only: ground contacts see the soft hinge rows between their body and the torso
  /// within the step (docs/simulator.md "Leg compliance"). Off only to measure what it does.
  bool fast_leg_compliance = true;
  /// Fast mode only: a robot whose torso tilts beyond `exact_fall_tilt` is stepped by ODE's
  /// dWorldStep (exact mode's stepper, the whole field with it) until it is upright again
  /// (`fast_upright_tilt` for `fast_upright_steps` steps) or placed; docs/simulator.md
  /// "Falls in fast mode". Off: fast mode steps falls itself.
  bool fast_exact_falls = true;
  double exact_fall_tilt = 0.5236;     ///< rad (30 deg)
  double fast_upright_tilt = 0.2618;   ///< rad (15 deg)
  int fast_upright_steps = 25;         ///< 0.5 s
};

/// Force resistance perceptor reading of one foot (or toe) box, in that box's body frame.
struct FootForce {
  bool touching = false;          ///< had >= 1 contact in the last physics step
  Eigen::Vector3d centre{0, 0, 0};  ///< force-weighted mean contact point, m (box frame)
  Eigen::Vector3d force{0, 0, 0};   ///< total contact force on the box, N (box frame)
};

enum class Foot : int { Right = 0, Left = 1, RightToe = 2, LeftToe = 3 };  ///< rf lf rf1 lf1

/// One robot part's pose for vision and the monitor.
struct BodyPose {
  std::string name;           ///< "torso", "head", "rlowerarm", "lfoot", ...
  Eigen::Isometry3d pose;     ///< body frame -> world
};

/// Everything the server's perceptors read from one robot after a step.
struct RobotSense {
  std::array<double, nao::kJointCount> joint_angle{};  ///< rad, Joint order (toes 0 if absent)
  Eigen::Vector3d gyro{0, 0, 0};   ///< torso angular velocity in torso frame, rad/s
  Eigen::Vector3d acc{0, 0, 0};    ///< proper acceleration in torso frame, m/s^2 (one-step lag)
  std::array<FootForce, 4> feet;   ///< indexed by Foot
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();  ///< torso body -> world
  Eigen::Isometry3d head = Eigen::Isometry3d::Identity();   ///< head body -> world
  bool resting = false;            ///< all bodies disabled by ODE auto-disable ("frozen")
};

class World {
 public:
  explicit World(const WorldParams& params = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Builds a NAO of `type` (0..4) with all joints at 0, torso centre at (0, -1, 1.5) + offset,
  /// unrotated (facing world +y), as `(scene ...)` does. Returns its id. Throws on a bad type.
  int add_robot(int type, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());
  /// Deletes a robot and all its ODE objects. Unknown ids are ignored.
  void remove_robot(int id);
  bool has_robot(int id) const;
  int robot_type(int id) const;

  /// Hinge effector (spec 4.1): clamp to the joint's max speed, write the ODE motor velocity
  /// only if the current angle is strictly inside the stops, wake the body if v != 0.
  /// Joints the type lacks are ignored.
  void set_joint_velocity(int id, nao::Joint joint, double velocity);

  /// Rigidly moves the whole robot so the torso centre is at `torso_pos`, torso upright with world
  /// yaw `yaw` (0 = facing +y, -pi/2 = facing +x), joint angles kept, all velocities zero.
  /// Used by init, beam and trainer `move`. A resting robot stays asleep (spec 6.4).
  /// `timing`: Immediate (init, trainer) moves now; AfterSensors (beam) is executed inside the next
  /// step() after the accelerometer has sampled, as rcssserver3d's BeamEffector (a later scene node
  /// than the Accelerometer) does; the ACC spike then shows one frame later (fixtures: init spike in
  /// frame 2 after an init sent at frame 0, beam spike in frame 6 after a beam sent at frame 3).
  enum class PlaceTiming { Immediate, AfterSensors };
  void place_robot(int id, const Eigen::Vector3d& torso_pos, double yaw,
                   PlaceTiming timing = PlaceTiming::Immediate);
  /// Translates the whole robot (orientation and joints kept), velocities zero: trainer `pos`.
  void translate_robot(int id, const Eigen::Vector3d& torso_pos);

  /// One 0.02 s cycle of physics.
  void step();

  RobotSense sense(int id) const;
  /// The torso's pose alone (sense(id).torso without reading the joints and feet).
  Eigen::Isometry3d torso_pose(int id) const;
  /// Poses of the robot parts (for vision and the monitor).
  std::vector<BodyPose> body_poses(int id) const;

  Eigen::Vector3d ball_position() const;
  void set_ball(const Eigen::Vector3d& pos, const Eigen::Vector3d& vel = Eigen::Vector3d::Zero());

  /// Robots put back by the divergence guard so far (a non-finite or absurd body state before a
  /// step: reset upright at rest at the last finite position, with a warning, instead of ODE
  /// aborting the process).
  long divergence_resets() const;
  /// Fast mode: steps so far that dWorldStep took because a robot was falling or fallen
  /// (WorldParams::fast_exact_falls).
  long exact_fall_steps() const;
  /// Simulated time of this world, s (number of steps x 0.02).
  double time() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitswarm::sim
