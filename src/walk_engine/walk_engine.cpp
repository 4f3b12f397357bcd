#include "gaitswarm/walk_engine/walk_engine.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaitswarm/walk_engine/swing.hpp"

namespace gaitswarm::walk_engine {

namespace {

using nao::Joint;
using nao::Side;

double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }
double mean_angle(double a, double b) { return wrap(a + wrap(b - a) / 2); }
Eigen::Vector2d xy(const Pose2& p) { return {p.x, p.y}; }

/// plan axes (x forward, y left, z up) -> SimSpark body axes (x right, y forward, z up)
Eigen::Matrix3d plan_to_body() {
  Eigen::Matrix3d c;
  c << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return c;
}

Eigen::Isometry3d pose3(const Pose2& p, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x, p.y, z);
  t.rotate(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

void set(JointArray& a, Joint j, double v) { a[static_cast<std::size_t>(nao::index(j))] = v; }
double get(const JointArray& a, Joint j) { return a[static_cast<std::size_t>(nao::index(j))]; }

}  // namespace

WalkEngine::WalkEngine(const WalkParameters& params)
    : params_(params),
      footsteps_(params),
      com_(params.body_height),
      controller_(params.robot_type, params.position_gain, params.velocity_feedforward),
      legs_{nao::leg_geometry(params.robot_type, Side::Left), nao::leg_geometry(params.robot_type, Side::Right)},
      blend_from_(params),
      blend_to_(params) {}

void WalkEngine::set_parameters(const WalkParameters& next, double blend_s) {
  if (next.robot_type != params_.robot_type)
    throw std::invalid_argument("set_parameters: robot type " + std::to_string(next.robot_type) + " instead of " +
                                std::to_string(params_.robot_type));
  if (!(blend_s >= 0.0)) throw std::invalid_argument("set_parameters: blend time must be >= 0 s");
  blend_from_ = params_;
  blend_to_ = next;
  blend_start_ = clock_;
  blend_s_ = (phase_ == WalkPhase::Standing || t0_ < 0) ? 0.0 : blend_s;
  if (blend_s_ == 0.0) {
    params_ = next;
    footsteps_.set_parameters(params_);
    com_.set_height(params_.body_height);
    controller_.set_gain(params_.position_gain);
    controller_.set_feedforward(params_.velocity_feedforward);
  }
}

void WalkEngine::apply_blend() {
  if (blend_s_ <= 0) return;
  const double alpha = std::clamp((clock_ - blend_start_) / blend_s_, 0.0, 1.0);
  params_ = alpha >= 1.0 ? blend_to_ : blend(blend_from_, blend_to_, alpha);
  footsteps_.set_parameters(params_);
  com_.set_height(params_.body_height);
  controller_.set_gain(params_.position_gain);
  controller_.set_feedforward(params_.velocity_feedforward);
  if (alpha >= 1.0) blend_s_ = 0;
}

void WalkEngine::start_walking(double t, const WalkRequest& request) {
  const bool left_first = request.turn > 0 || (request.turn == 0 && request.side >= 0);
  const Footstep support = left_first ? right_ : left_;
  const Footstep from = left_first ? left_ : right_;
  footsteps_.reset();
  const auto to = footsteps_.next(support, from, request);
  if (!to) return;
  const auto ss = plan_single_support(params_, from.pose, support.pose, to->pose);
  com_.reset(t);
  com_.append_rest((xy(left_.pose) + xy(right_.pose)) / 2, nao::kCycle);
  com_.append_double_support(support.pose, ss.state(0), params_.start_time);
  com_.append_single_support(ss);
  current_ = make_step(support, from, *to, t + nao::kCycle + params_.start_time, 0);
  next_.reset();
  stop_end_ = 0;
  phase_ = WalkPhase::Starting;
  plan_ahead(request);
}

void WalkEngine::plan_ahead(const WalkRequest& request) {
  const Step& cur = *current_;
  const auto n2 = footsteps_.next(cur.to, cur.support, request);
  if (n2) {
    const auto ss = plan_single_support(params_, cur.support.pose, cur.to.pose, n2->pose);
    com_.append_double_support(cur.support.pose, ss.state(0), params_.double_support_time);
    com_.append_single_support(ss);
    next_ = make_step(cur.to, cur.support, *n2, cur.t0 + cur.step_time + params_.double_support_time, cur.index + 1);
  } else {
    const Eigen::Vector2d mid = (xy(cur.support.pose) + xy(cur.to.pose)) / 2;
    com_.append_double_support(cur.support.pose, ComState{mid, {0, 0}}, params_.stop_time);
    next_.reset();
    stop_end_ = cur.t0 + cur.step_time + params_.stop_time;
  }
}

void WalkEngine::advance(double t, const WalkRequest& request) {
  if (phase_ == WalkPhase::Standing) {
    if (!request.is_zero()) start_walking(t, request);
    if (phase_ == WalkPhase::Standing) return;
  }
  while (next_ && t >= next_->t0) {
    current_ = next_;
    next_.reset();
    plan_ahead(request);
  }
  const Step& cur = *current_;
  if (!next_ && t >= stop_end_) {
    (cur.support.side == Side::Left ? left_ : right_) = cur.support;
    (cur.to.side == Side::Left ? left_ : right_) = cur.to;
    current_.reset();
    phase_ = WalkPhase::Standing;
    return;
  }
  const double tau = t - cur.t0;
  if (tau < 0)
    phase_ = WalkPhase::Starting;
  else if (tau < cur.step_time)
    phase_ = WalkPhase::SingleSupport;
  else
    phase_ = next_ ? WalkPhase::DoubleSupport : WalkPhase::Stopping;
  com_.drop_before(t - 1.0);
}

Pose2 WalkEngine::foot_at(Side side, double t, double* height, double* swing_x) const {
  *height = 0;
  if (swing_x) *swing_x = 0;
  if (!current_) return side == Side::Left ? left_.pose : right_.pose;
  const Step& st = (next_ && t >= next_->t0) ? *next_ : *current_;
  if (side == st.support.side) return st.support.pose;
  const double tau = t - st.t0;
  const double s = swing_progress(tau, st.step_time, st.linear_share);
  Pose2 p;
  p.x = st.from.pose.x + s * (st.to.pose.x - st.from.pose.x);
  p.y = st.from.pose.y + s * (st.to.pose.y - st.from.pose.y);
  p.yaw = wrap(st.from.pose.yaw + s * wrap(st.to.pose.yaw - st.from.pose.yaw));
  if (tau > 0 && tau < st.step_time) *height = swing_height(tau, st.step_time, st.swing_height);
  if (swing_x) *swing_x = relative(st.from.pose, p).x;
  return p;
}

void WalkEngine::measure(const SensorData& s, Telemetry& tel) const {
  const bool toes = nao::robot_type(params_.robot_type).has_toes;
  // Box centres relative to the sole centre in the foot frame (types 0-3 foot; type 4 foot/toe).
  const Eigen::Vector3d foot_box = toes ? Eigen::Vector3d(0, -0.017759, 0.01) : Eigen::Vector3d(0, 0, 0.01);
  const Eigen::Vector3d toe_box(0, 0.062241, 0.005);
  const Eigen::Matrix3d c = plan_to_body();
  std::array<nao::LegAngles, 2> q{};
  std::array<Eigen::Isometry3d, 2> fk;  // foot in torso, body axes
  std::array<double, 2> load{};
  for (int k = 0; k < 2; ++k) {
    const Side side = k == 0 ? Side::Left : Side::Right;
    const auto js = nao::leg_joints(side);
    for (std::size_t i = 0; i < 6; ++i) q[static_cast<std::size_t>(k)][i] = get(s.joints, js[i]);
    fk[static_cast<std::size_t>(k)] = nao::foot_pose(legs_[static_cast<std::size_t>(k)], q[static_cast<std::size_t>(k)]);
    const FootSensor& f = side == Side::Left ? s.left_foot : s.right_foot;
    const FootSensor& t = side == Side::Left ? s.left_toe : s.right_toe;
    load[static_cast<std::size_t>(k)] = (f.present ? f.force.z() : 0.0) + (t.present ? t.force.z() : 0.0);
  }
  int sup = tel.support == Side::Left ? 0 : 1;
  if (load[0] + load[1] > 5.0) sup = load[0] >= load[1] ? 0 : 1;
  const Pose2 planned = sup == 0 ? tel.left_foot : tel.right_foot;
  // Foot frame with body axes in the plan frame, then the torso through the inverse FK.
  Eigen::Isometry3d to_body_axes = Eigen::Isometry3d::Identity();
  to_body_axes.linear() = c.transpose();
  const Eigen::Isometry3d foot_world = pose3(planned, 0) * to_body_axes;
  const Eigen::Isometry3d torso = foot_world * fk[static_cast<std::size_t>(sup)].inverse();
  std::array<Eigen::Isometry3d, 2> feet;
  for (int k = 0; k < 2; ++k) {
    feet[static_cast<std::size_t>(k)] = torso * fk[static_cast<std::size_t>(k)];
    const Eigen::Vector3d p = feet[static_cast<std::size_t>(k)].translation();
    const Eigen::Vector3d fwd = feet[static_cast<std::size_t>(k)].linear() * Eigen::Vector3d::UnitY();
    (k == 0 ? tel.left_measured : tel.right_measured) = Pose2{p.x(), p.y(), std::atan2(fwd.y(), fwd.x())};
    (k == 0 ? tel.left_measured_z : tel.right_measured_z) = p.z();
  }
  const Eigen::Vector3d com = torso * nao::body_com(params_.robot_type, q[0], q[1], get(s.joints, Joint::LShoulderPitch),
                                                    get(s.joints, Joint::RShoulderPitch));
  tel.com_measured = Eigen::Vector2d(com.x(), com.y());
  Eigen::Vector3d sum(0, 0, 0);
  double total = 0;
  auto add = [&](const FootSensor& f, const Eigen::Vector3d& box, const Eigen::Isometry3d& foot) {
    if (!f.present || f.force.z() < 1.0) return;
    sum += f.force.z() * (foot * (f.centre + box));
    total += f.force.z();
  };
  add(s.left_foot, foot_box, feet[0]);
  add(s.right_foot, foot_box, feet[1]);
  if (toes) {
    add(s.left_toe, toe_box, feet[0]);
    add(s.right_toe, toe_box, feet[1]);
  }
  if (total >= 5.0) tel.cop_measured = Eigen::Vector2d(sum.x() / total, sum.y() / total);
}

JointArray WalkEngine::joint_targets(double te, const SensorData& s, Telemetry& tel) {
  const ComSample c = com_.empty() || !current_ ? ComSample{} : com_.sample(te);
  double hl = 0, hr = 0;
  const Pose2 lf = foot_at(Side::Left, te, &hl, nullptr);
  const Pose2 rf = foot_at(Side::Right, te, &hr, nullptr);
  Eigen::Vector2d com = current_ ? c.pos : (xy(left_.pose) + xy(right_.pose)) / 2;
  const double yaw = mean_angle(lf.yaw, rf.yaw);
  const Eigen::Matrix2d r2 = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  Eigen::Vector2d correction = params_.zmp_gain * zmp_error_;
  if (correction.norm() > 0.03) correction *= 0.03 / correction.norm();
  const Eigen::Vector2d hip_xy = com - r2 * Eigen::Vector2d(params_.com_offset, 0) - correction;

  const Eigen::Matrix3d cm = plan_to_body();
  const nao::RobotType& rt = nao::robot_type(params_.robot_type);
  const Eigen::Vector3d hip_centre_body(0, -0.01, rt.hip_z);
  JointArray target{};
  double h = params_.hip_height;
  std::array<nao::LegAngles, 2> q{};
  bool ok = true;
  for (int iter = 0; iter < 3; ++iter) {
    Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
    torso.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    torso.rotate(Eigen::AngleAxisd(params_.torso_pitch, Eigen::Vector3d::UnitY()));
    torso.translation() = Eigen::Vector3d(hip_xy.x(), hip_xy.y(), h) - torso.linear() * cm.transpose() * hip_centre_body;
    const Eigen::Isometry3d torso_inv = torso.inverse();
    double excess = 0;
    ok = true;
    for (int k = 0; k < 2; ++k) {
      const auto& leg = legs_[static_cast<std::size_t>(k)];
      const Eigen::Isometry3d foot_plan = pose3(k == 0 ? lf : rf, k == 0 ? hl : hr);
      const Eigen::Isometry3d rel = torso_inv * foot_plan;
      Eigen::Isometry3d in_body = Eigen::Isometry3d::Identity();
      in_body.linear() = cm * rel.linear() * cm.transpose();
      in_body.translation() = cm * rel.translation();
      const Eigen::Vector3d ankle = in_body * (leg.ankle_roll - leg.sole);
      excess = std::max(excess, (ankle - leg.hip).norm() - params_.leg_length);
      const auto res = nao::leg_ik(leg, in_body, true);
      ok = ok && res.reachable;
      q[static_cast<std::size_t>(k)] = res.q;
    }
    if (excess <= 1e-4) break;
    h -= excess;
  }
  for (int k = 0; k < 2; ++k) {
    const auto js = nao::leg_joints(k == 0 ? Side::Left : Side::Right);
    for (std::size_t i = 0; i < 6; ++i) set(target, js[i], q[static_cast<std::size_t>(k)][i]);
    // Gyro damping: pitch rate (about the right axis) on the ankle pitch, roll rate on the ankle roll.
    set(target, js[4], get(target, js[4]) + params_.gyro_pitch_gain * s.gyro.x());
    set(target, js[5], get(target, js[5]) + params_.gyro_roll_gain * s.gyro.y());
  }
  // Arms: the arm opposite to the forward foot swings forward.
  const double lead = std::clamp(relative(Pose2{hip_xy.x(), hip_xy.y(), yaw}, rf).x -
                                     relative(Pose2{hip_xy.x(), hip_xy.y(), yaw}, lf).x,
                                 -params_.step_length, params_.step_length) /
                      std::max(params_.step_length, 1e-3);
  set(target, Joint::LShoulderPitch, params_.shoulder_pitch + params_.arm_swing * lead);
  set(target, Joint::RShoulderPitch, params_.shoulder_pitch - params_.arm_swing * lead);
  set(target, Joint::LShoulderYaw, params_.shoulder_roll);
  set(target, Joint::RShoulderYaw, -params_.shoulder_roll);
  set(target, Joint::LArmYaw, -params_.elbow_roll);
  set(target, Joint::RArmYaw, params_.elbow_roll);
  tel.ik_ok = ok;
  return target;
}

WalkOutput WalkEngine::update(const SensorData& s, const WalkRequest& request) {
  if (t0_ < 0) {
    t0_ = s.time;
    left_ = {Side::Left, {0, params_.step_width / 2, 0}};
    right_ = {Side::Right, {0, -params_.step_width / 2, 0}};
  }
  const double elapsed = elapsed_time(t0_, s.time);
  const bool scaling = params_.joint_speed_share > 0 && has_target_;
  clock_ = scaling ? target_time_[0] : elapsed;
  apply_blend();
  advance(clock_, request);

  WalkOutput out;
  Telemetry& tel = out.telemetry;
  tel.time = s.time;
  tel.phase = phase_;
  double h = 0, sx = 0;
  if (current_) {
    const Step& st = *current_;
    tel.support = st.support.side;
    tel.step = st.index;
    const ComSample c = com_.sample(clock_);
    tel.com_planned = c.pos;
    tel.zmp_planned = c.zmp;
    const Pose2 swing = foot_at(st.to.side, clock_, &h, &sx);
    (void)swing;
    tel.swing_x = sx;
    tel.swing_z = h;
  } else {
    tel.com_planned = tel.zmp_planned = (xy(left_.pose) + xy(right_.pose)) / 2;
  }
  tel.left_foot = foot_at(Side::Left, clock_, &h, nullptr);
  tel.right_foot = foot_at(Side::Right, clock_, &h, nullptr);
  measure(s, tel);
  if (tel.cop_measured) zmp_error_ = 0.9 * zmp_error_ + 0.1 * (*tel.cop_measured - tel.zmp_planned);

  if (last_phase_ == WalkPhase::SingleSupport &&
      (phase_ == WalkPhase::DoubleSupport || phase_ == WalkPhase::Stopping)) {
    DoubleSupportEvent ev;
    ev.time = s.time;
    ev.step = tel.step;
    ev.com_planned = tel.com_planned;
    ev.left_foot = tel.left_foot;
    ev.right_foot = tel.right_foot;
    const Pose2 mid{(ev.left_foot.x + ev.right_foot.x) / 2, (ev.left_foot.y + ev.right_foot.y) / 2,
                    mean_angle(ev.left_foot.yaw, ev.right_foot.yaw)};
    ev.x_f_planned = relative(mid, Pose2{ev.com_planned.x(), ev.com_planned.y(), 0}).x;  // Eq. (25)
    ev.x_f = tel.com_measured ? relative(mid, Pose2{tel.com_measured->x(), tel.com_measured->y(), 0}).x
                              : ev.x_f_planned;
    ev.torso_position = s.torso_position;
    out.event = ev;
  }
  last_phase_ = phase_;

  if (params_.joint_speed_share > 0) {
    out.target = scaled_targets(elapsed, s, tel);
  } else {
    out.target = joint_targets(clock_ + 2 * nao::kCycle, s, tel);
    has_target_ = false;
  }
  out.velocity = controller_.command(s.joints, out.target);
  return out;
}

double WalkEngine::speed_demand(const JointArray& target, double dt) const {
  const nao::RobotType& rt = nao::robot_type(params_.robot_type);
  double demand = 0;
  for (const Side side : {Side::Left, Side::Right})
    for (const Joint j : nao::leg_joints(side)) {
      const auto i = static_cast<std::size_t>(nao::index(j));
      demand = std::max(demand, std::abs(target[i] - last_target_[i]) / (dt * rt.max_speed(j)));
    }
  return demand;
}

JointArray WalkEngine::scaled_targets(double elapsed, const SensorData& s, Telemetry& tel) {
  if (!has_target_) {  // the first target: real time, as without scaling
    target_time_[0] = clock_;
    target_time_[1] = clock_ + nao::kCycle;
    last_elapsed_ = elapsed;
  }
  const double real_dt = std::max(elapsed - last_elapsed_, 0.0);
  const double base = target_time_[1];
  JointArray target = joint_targets(base + (has_target_ ? real_dt : nao::kCycle), s, tel);
  double scale = 1;
  const double limit = params_.joint_speed_share;
  if (has_target_ && real_dt > 0 && speed_demand(target, real_dt) > limit) {
    // Bisection for the largest plan step in [kMinScale, 1] real_dt whose targets stay in the
    // limit; below kMinScale the walk would nearly stop, so that floor is taken as it is.
    constexpr double kMinScale = 0.1;
    double lo = kMinScale, hi = 1;
    Telemetry scratch = tel;
    if (speed_demand(joint_targets(base + lo * real_dt, s, scratch), real_dt) <= limit) {
      for (int it = 0; it < 6; ++it) {
        const double mid = (lo + hi) / 2;
        (speed_demand(joint_targets(base + mid * real_dt, s, scratch), real_dt) <= limit ? lo : hi) = mid;
      }
    }
    scale = lo;
    target = joint_targets(base + scale * real_dt, s, tel);
  }
  const double te = base + (has_target_ ? scale * real_dt : nao::kCycle);
  target_time_[0] = target_time_[1];
  target_time_[1] = te;
  last_elapsed_ = elapsed;
  last_target_ = target;
  has_target_ = true;
  tel.time_scale = scale;
  return target;
}

}  // namespace gaitswarm::walk_engine
