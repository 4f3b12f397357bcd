#include "walk_trial.hpp"

#include <cmath>
#include <deque>
#include <optional>

namespace gaitswarm::bench {

namespace we = walk_engine;

we::SensorData to_sensors(const sim::RobotSense& r, double time) {
  we::SensorData s;
  s.time = time;
  s.joints = r.joint_angle;
  s.gyro = r.gyro;
  s.acc = r.acc;
  auto foot = [&](sim::Foot f) {
    const auto& ff = r.feet[static_cast<std::size_t>(f)];
    return we::FootSensor{ff.touching, ff.centre, ff.force};
  };
  s.left_foot = foot(sim::Foot::Left);
  s.right_foot = foot(sim::Foot::Right);
  s.left_toe = foot(sim::Foot::LeftToe);
  s.right_toe = foot(sim::Foot::RightToe);
  s.torso_position = r.torso.translation();
  const Eigen::Vector3d fwd = r.torso.linear() * Eigen::Vector3d::UnitY();
  s.torso_yaw = std::atan2(fwd.y(), fwd.x());
  return s;
}

StartPose noisy_start(std::mt19937& rng, double noise_xy, double noise_yaw) {
  std::uniform_real_distribution<double> u(-1, 1);
  // y before x: the order in which the harness's earlier one-expression form was evaluated
  // (GCC, right to left), so its trials start where they always did.
  const double dy = u(rng);
  const double dx = u(rng);
  StartPose s;
  s.position = Eigen::Vector3d(-10 + noise_xy * dx, noise_xy * dy, 0.40);
  s.yaw = -std::numbers::pi / 2 + noise_yaw * u(rng);
  return s;
}

namespace {

/// The request of an open-loop path at time t (zero after its last segment).
we::WalkRequest path_request(const WalkPlan& plan, double t, double walk_start) {
  double acc = walk_start;
  for (const auto& s : plan.path) {
    if (t < acc + s.value) {
      if (s.kind == 'f') return {plan.forward, 0, 0};
      if (s.kind == 's') return {0, plan.side, 0};
      if (s.kind == 't') return {0, 0, plan.turn};
      if (s.kind == 'r') return {0, 0, -plan.turn};
      return {};
    }
    acc += s.value;
  }
  return {};
}

/// Updates the walk measures after a cycle at time t (the walk started at walk_start from p0).
void track(TrialResult& res, const sim::RobotSense& sense, double t, double walk_start,
           const Eigen::Vector3d& p0, Eigen::Vector3d& p_last, int cycle) {
  const Eigen::Vector3d p = sense.torso.translation();
  res.time = t - walk_start;
  res.distance = (p - p0).head<2>().norm();
  res.forward = p.x() - p0.x();
  res.lateral = p.y() - p0.y();
  const Eigen::Vector3d fwd = sense.torso.linear() * Eigen::Vector3d::UnitY();
  const double yaw_now = std::atan2(fwd.y(), fwd.x());
  if (res.time > 0) res.turned += std::remainder(yaw_now - res.yaw, 2 * std::numbers::pi);
  res.yaw = yaw_now;
  if (cycle % 10 == 0) {
    res.path += (p - p_last).head<2>().norm();
    p_last = p;
  }
}

/// The robot's joint velocities of one engine reply.
void apply(sim::World& world, int id, const we::JointArray& v) {
  for (const auto& ji : nao::joints())
    world.set_joint_velocity(id, ji.joint, v[static_cast<std::size_t>(nao::index(ji.joint))]);
}

}  // namespace

TrialResult run_trial(const we::WalkParameters& params, const WalkPlan& plan, const TrialParams& trial,
                      const CycleObserver& observe) {
  sim::WorldParams wp;
  wp.physics = trial.physics;
  sim::World world(wp);
  const int id = world.add_robot(params.robot_type);
  world.place_robot(id, trial.start.position, trial.start.yaw);
  we::WalkEngine engine(params);
  std::deque<we::JointArray> pending;  // replies waiting to be applied (server delay)
  we::HeadingEstimator heading;
  we::WaypointFollower follower(plan.waypoints);
  TrialResult res;
  double walk_start = -1;
  bool switched = false;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p_last = Eigen::Vector3d::Zero();
  for (int k = 0;; ++k) {
    if (pending.size() == 2) {
      apply(world, id, pending.front());
      pending.pop_front();
    }
    world.step();
    const auto sense = world.sense(id);
    const double t = world.time();
    const auto sensors = to_sensors(sense, t);
    const double yaw_true = *sensors.torso_yaw;
    const double yaw_est =
        heading.update(t, sense.gyro.z(), plan.absolute_yaw || k == 0 ? sensors.torso_yaw : std::nullopt);
    const we::Pose2 pose{sense.torso.translation().x(), sense.torso.translation().y(), yaw_est};
    we::WalkRequest req;
    if (t >= trial.settle) {
      if (walk_start < 0) {
        walk_start = t;
        p0 = sense.torso.translation();
        p_last = p0;
      }
      if (!plan.waypoints.empty()) {
        req = follower.update(we::Pose2{pose.x - p0.x(), pose.y - p0.y(), pose.yaw});
      } else if (plan.steer) {
        req = we::follow_line(pose, we::Pose2{p0.x(), p0.y(), 0}, plan.forward);
      } else if (plan.path.empty()) {
        req = {plan.forward, plan.side, plan.turn};
      } else {
        req = path_request(plan, t, walk_start);
      }
    }
    if (plan.switch_params && !switched && walk_start >= 0 && t - walk_start >= plan.switch_at) {
      engine.set_parameters(*plan.switch_params, plan.switch_blend);
      switched = true;
    }
    const auto o = engine.update(sensors, req);
    pending.push_back(o.velocity);
    if (observe) observe(CycleView{k, t, sense, o, yaw_est, yaw_true, walk_start >= 0});
    if (sense.torso.translation().z() < trial.fall_height) res.fell = true;
    if (walk_start >= 0) track(res, sense, t, walk_start, p0, p_last, k);
    const bool finished =
        !plan.waypoints.empty() && follower.done() && engine.phase() == we::WalkPhase::Standing;
    if (res.fell || res.distance >= trial.distance || res.time >= trial.max_time || (finished && res.time > 1.0))
      break;
  }
  return res;
}

}  // namespace gaitswarm::bench
