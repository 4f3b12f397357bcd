#include "gaitswarm/sim/world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "gaitswarm/common/log.hpp"
#include "sim/contact.hpp"
#include "sim/nao_body.hpp"
#include "sim/world_fast.hpp"

namespace gaitswarm::sim {
namespace {

using detail::f32;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// spark.rb / rcssserver3d main.cpp values, passed through float setters as in the real server.
const double kStep = f32(0.02);
const double kGravity = f32(-9.81);
const double kWorldCfm = f32(1e-5);
const double kSurfaceLayer = f32(0.001);
const double kDrag = f32(0.01);
const double kBallAngularDrag = f32(0.00005);
const double kBallRadius = f32(0.042);
const double kBallMass = f32(0.026);
const Vector3d kTorsoCreation(0.0, -1.0, 1.5);  // nao_hetero.rsg $TorsoInit*

constexpr int kMaxContacts = 4;

Vector3d to_eigen(const dReal* v) { return {v[0], v[1], v[2]}; }

Matrix3d to_eigen_rot(const dReal* r) {  // ODE dMatrix3 is 3x4 row-major
  Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

/// Body frame -> world.
Eigen::Isometry3d pose_of(dBodyID b) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = to_eigen_rot(dBodyGetRotation(b));
  pose.translation() = to_eigen(dBodyGetPosition(b));
  return pose;
}

void set_rotation(dBodyID b, const Matrix3d& m) {
  dMatrix3 r{m(0, 0), m(0, 1), m(0, 2), 0, m(1, 0), m(1, 1), m(1, 2), 0, m(2, 0), m(2, 1), m(2, 2), 0};
  dBodySetRotation(b, r);
}

void ensure_ode() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  thread_local bool allocated = false;
  if (!allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    allocated = true;
  }
}

/// What a geom stands for; ODE geom data points at one of these.
struct GeomInfo {
  const detail::SurfaceParams* surface = nullptr;
  int robot = -1;  ///< robot id, -1 for ground/ball
  int foot = -1;   ///< FRP index for foot/toe boxes
};

struct ContactRecord {
  dContactGeom geom;
  dJointFeedback feedback;
};

struct FootState {
  std::deque<ContactRecord> contacts;  // stable addresses for dJointSetFeedback
  Vector3d last_force{0, 0, 0};        // world frame, repeated when the body is disabled
  Vector3d last_centre{0, 0, 0};
  FootForce reading;
};

struct PendingPlace {
  Vector3d pos;
  double yaw;
};

}  // namespace

struct World::Impl {
  struct Robot {
    int type = 0;
    const detail::NaoBlueprint* bp = nullptr;
    dSpaceID space = nullptr;
    std::vector<dBodyID> bodies;
    std::vector<dGeomID> geoms;
    std::vector<dJointID> hinges;  // blueprint hinge order
    std::array<int, nao::kJointCount> hinge_index{};  // Joint -> hinges index or -1
    std::deque<GeomInfo> infos;
    Vector3d last_vel{0, 0, 0};
    Vector3d acc{0, 0, 0};
    std::array<FootState, 4> feet;
    std::optional<PendingPlace> pending;
    detail::FastTree fast;  // Fast mode only
    // Fast mode: stepped exactly while fallen or falling (WorldParams::fast_exact_falls).
    bool exact_fall = false;
    int upright_steps = 0;
    Vector3d last_good_pos{0, 0, 0.45};  // torso centre of the last finite state (divergence guard)
    double last_good_yaw = 0;
    // Hinge angles (blueprint hinge order) as read from ODE at World revision `angles_rev`.
    mutable std::vector<double> angles;
    mutable long angles_rev = -1;
  };

  WorldParams params;
  dWorldID world = nullptr;
  dSpaceID top = nullptr;
  dJointGroupID contacts = nullptr;
  dGeomID ground = nullptr;
  dBodyID ball = nullptr;
  dGeomID ball_geom = nullptr;
  GeomInfo ground_info{&detail::ground_surface(), -1, -1};
  GeomInfo ball_info{&detail::ball_surface(), -1, -1};
  std::map<int, Robot> robots;
  int next_id = 0;
  long steps = 0;
  long revision = 0;  // bumped whenever bodies move (a step, a placement): invalidates cached angles
  long recoveries = 0;  // divergence-guard resets
  long exact_fall_steps = 0;  // fast mode: steps taken by dWorldStep (a robot falling or fallen)
  // Fast mode: the ball's tree and this step's contacts (no ODE contact joints are made).
  std::unique_ptr<detail::FastTree> ball_tree;
  std::vector<detail::FastContact> fast_contacts;
  std::vector<detail::FastTree*> fast_trees;

  bool fast() const { return params.physics == PhysicsMode::Fast; }
  bool step_fast = false;  // this step's stepper: fast mode and no robot handed to dWorldStep

  bool any_exact_fall() const {
    return std::any_of(robots.begin(), robots.end(), [](const auto& kv) { return kv.second.exact_fall; });
  }

  /// After a dWorldStep in fast mode: the fast stepper's own copies (pose, angles, joint sag,
  /// contact drift) no longer describe the bodies, so its next step starts cold from ODE.
  void after_exact_step() {
    for (auto& [id, r] : robots) {
      r.fast.warm = false;
      std::fill(r.fast.sag.begin(), r.fast.sag.end(), Vector3d::Zero());
      std::fill(r.fast.sag_load.begin(), r.fast.sag_load.end(), Vector3d::Zero());
      std::fill(r.fast.drift_pos.begin(), r.fast.drift_pos.end(), Vector3d::Zero());
      std::fill(r.fast.drift_rot.begin(), r.fast.drift_rot.end(), Vector3d::Zero());
    }
    if (ball_tree) ball_tree->warm = false;
  }

  /// Fast mode: hands a robot to dWorldStep when its torso tilts beyond exact_fall_tilt and back
  /// once it has stood within fast_upright_tilt for fast_upright_steps steps.
  void update_exact_falls() {
    if (!params.fast_exact_falls) return;
    const double enter = std::cos(params.exact_fall_tilt), leave = std::cos(params.fast_upright_tilt);
    for (auto& [id, r] : robots) {
      const double up = dBodyGetRotation(r.bodies[0])[10];  // torso z axis . world z = cos(tilt)
      if (!r.exact_fall) {
        r.exact_fall = up < enter;
        r.upright_steps = 0;
      } else {
        r.upright_steps = up > leave ? r.upright_steps + 1 : 0;
        if (r.upright_steps >= params.fast_upright_steps) r.exact_fall = false;
      }
    }
  }

  Robot& robot(int id) {
    auto it = robots.find(id);
    if (it == robots.end()) throw std::out_of_range("no robot with id " + std::to_string(id));
    return it->second;
  }
  const Robot& robot(int id) const { return const_cast<Impl*>(this)->robot(id); }

  /// The robot's hinge angles (dJointGetHingeAngle, blueprint hinge order), read from ODE at most
  /// once per revision: the effectors, the step and the perceptors all need them every cycle.
  const std::vector<double>& hinge_angles(const Robot& r) const {
    if (fast() && r.fast.warm) return r.fast.angles;  // the stepper's own, which it wrote to ODE
    if (r.angles_rev != revision) {
      r.angles.resize(r.hinges.size());
      for (std::size_t i = 0; i < r.hinges.size(); ++i) r.angles[i] = dJointGetHingeAngle(r.hinges[i]);
      r.angles_rev = revision;
    }
    return r.angles;
  }

  static void near_callback(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<Impl*>(data);
    if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
      // Robot spaces collide with the rest; their inner collisions are disabled (never collided).
      dSpaceCollide2(a, b, data, &near_callback);
      return;
    }
    self->collide_pair(a, b);
  }

  void collide_pair(dGeomID a, dGeomID b) {
    dBodyID ba = dGeomGetBody(a);
    dBodyID bb = dGeomGetBody(b);
    if (ba == nullptr && bb == nullptr) return;
    auto* ia = static_cast<GeomInfo*>(dGeomGetData(a));
    auto* ib = static_cast<GeomInfo*>(dGeomGetData(b));
    if (ia == nullptr || ib == nullptr) return;
    if (ia->robot >= 0 && ia->robot == ib->robot) return;  // same robot: never (inner collision off)
    std::array<dContact, kMaxContacts> cs{};
    const int n = dCollide(a, b, kMaxContacts, &cs[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      dContact& c = cs[static_cast<std::size_t>(i)];
      // The handler of the geom reported first creates the joint (rcssserver3d's CT_DIRECT call).
      c.surface = detail::combine_surfaces(*ia->surface, *ib->surface);
      if (step_fast) {
        detail::FastContact fc{c.geom, c.surface, ba, bb, nullptr};
        if (ia->foot >= 0) {
          auto& foot = robots.at(ia->robot).feet[static_cast<std::size_t>(ia->foot)];
          foot.contacts.push_back({c.geom, dJointFeedback{}});
          fc.feedback = &foot.contacts.back().feedback;
        }
        fast_contacts.push_back(fc);
        continue;
      }
      dJointID j = dJointCreateContact(world, contacts, &c);
      dJointAttach(j, ba, bb);
      if (ia->foot >= 0) {
        auto& foot = robots.at(ia->robot).feet[static_cast<std::size_t>(ia->foot)];
        foot.contacts.push_back({c.geom, dJointFeedback{}});
        dJointSetFeedback(j, &foot.contacts.back().feedback);
      }
    }
  }

  void place(Robot& r, const Vector3d& pos, const Matrix3d& m) {
    ++revision;
    r.fast.warm = false;
    r.exact_fall = false;  // placed at rest: the next step tells whether it still lies
    const Vector3d p0 = to_eigen(dBodyGetPosition(r.bodies[0]));
    for (dBodyID b : r.bodies) {
      const Vector3d p = pos + m * (to_eigen(dBodyGetPosition(b)) - p0);
      const Matrix3d rot = m * to_eigen_rot(dBodyGetRotation(b));
      dBodySetPosition(b, p.x(), p.y(), p.z());
      set_rotation(b, rot);
      dBodySetLinearVel(b, 0, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
    }
  }

  /// Divergence guard: true if a body of `r` has a non-finite or absurd position or velocity
  /// (an unstable step under extreme joint commands). ODE would abort on such a state in its
  /// collision pass (the AABB-to-integer assertion), taking the whole server down.
  static bool diverged(const Robot& r) {
    constexpr double kMaxCoord = 1e3, kMaxSpeed = 1e3, kMaxSpin = 1e4;  // m, m/s, rad/s
    for (dBodyID b : r.bodies) {
      const dReal* p = dBodyGetPosition(b);
      const dReal* v = dBodyGetLinearVel(b);
      const dReal* w = dBodyGetAngularVel(b);
      for (int i = 0; i < 3; ++i)
        if (!(std::abs(p[i]) < kMaxCoord) || !(std::abs(v[i]) < kMaxSpeed) || !(std::abs(w[i]) < kMaxSpin)) return true;
    }
    return false;
  }

  /// Puts a diverged robot back: zero pose, upright, at rest, at its last finite position.
  void recover(Robot& r) {
    const Vector3d torso0 = r.bp->parts[0].position;
    const dMatrix3 identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    for (std::size_t i = 0; i < r.bodies.size(); ++i) {
      dBodyID b = r.bodies[i];
      const Vector3d p = r.last_good_pos + (r.bp->parts[i].position - torso0);
      dBodySetPosition(b, p.x(), p.y(), p.z());
      dBodySetRotation(b, identity);
      dBodySetLinearVel(b, 0, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
      dBodySetForce(b, 0, 0, 0);
      dBodySetTorque(b, 0, 0, 0);
      dBodyEnable(b);
    }
    std::fill(r.fast.sag.begin(), r.fast.sag.end(), Vector3d::Zero());  // the zero pose has none
    std::fill(r.fast.sag_load.begin(), r.fast.sag_load.end(), Vector3d::Zero());
    place_upright(r, r.last_good_pos, r.last_good_yaw);
    r.last_vel = Vector3d::Zero();
  }

  /// Checks every robot before a step; remembers the last finite torso pose.
  void guard() {
    for (auto& [id, r] : robots) {
      if (diverged(r)) {
        logger("sim")->warn("robot {}: physics diverged at step {}; reset upright at ({:.2f}, {:.2f})", id, steps,
                            r.last_good_pos.x(), r.last_good_pos.y());
        ++recoveries;
        recover(r);
        continue;
      }
      const Vector3d p = to_eigen(dBodyGetPosition(r.bodies[0]));
      const Matrix3d m = to_eigen_rot(dBodyGetRotation(r.bodies[0]));
      r.last_good_pos = Vector3d(p.x(), p.y(), std::max(p.z(), 0.45));
      r.last_good_yaw = std::atan2(m(1, 0), m(0, 0));
    }
  }

  void place_upright(Robot& r, const Vector3d& pos, double yaw) {
    const Matrix3d torso_rot = to_eigen_rot(dBodyGetRotation(r.bodies[0]));
    const Matrix3d m = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix() * torso_rot.transpose();
    place(r, pos, m);
  }

  static void add_drag(dBodyID b, double lin, double ang) {
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    dBodyAddForce(b, -lin * v[0], -lin * v[1], -lin * v[2]);
    dBodyAddTorque(b, -ang * w[0], -ang * w[1], -ang * w[2]);
  }

  /// Pre-physics pass in rcssserver3d's scene order: torso drag, accelerometer, beam, other drags,
  /// FRP contact lists cleared.
  void pre_physics(Robot& r) {
    dBodyID torso = r.bodies[0];
    add_drag(torso, kDrag, kDrag);
    const Vector3d v = to_eigen(dBodyGetLinearVel(torso));
    const Vector3d a_world = (v - r.last_vel) / kStep - Vector3d(0, 0, kGravity);
    r.acc = to_eigen_rot(dBodyGetRotation(torso)).transpose() * a_world;
    r.last_vel = v;
    if (r.pending) {
      place_upright(r, r.pending->pos, r.pending->yaw);
      r.pending.reset();
    }
    for (std::size_t i = 1; i < r.bodies.size(); ++i) add_drag(r.bodies[i], kDrag, kDrag);
    for (auto& f : r.feet) f.contacts.clear();
  }

  /// ForceResistancePerceptor: force-weighted contact centre and total force, box frame.
  void read_feet(Robot& r) {
    for (std::size_t p = 0; p < r.bp->parts.size(); ++p) {
      const int fi = r.bp->parts[p].foot;
      if (fi < 0) continue;
      FootState& f = r.feet[static_cast<std::size_t>(fi)];
      f.reading.touching = !f.contacts.empty();
      if (!f.reading.touching) continue;
      Vector3d force(0, 0, 0), centre(0, 0, 0);
      double sum = 0;
      for (const auto& c : f.contacts) {
        const Vector3d fv = to_eigen(c.feedback.f1);
        const double len = fv.norm();
        force += fv;
        centre += to_eigen(c.geom.pos) * len;
        sum += len;
      }
      if (sum != 0) {
        centre /= sum;
        f.last_force = force;
        f.last_centre = centre;
      } else {
        force = f.last_force;
        centre = f.last_centre;
      }
      dBodyID b = r.bodies[p];
      const Matrix3d rt = to_eigen_rot(dBodyGetRotation(b)).transpose();
      f.reading.force = rt * force;
      f.reading.centre = rt * (centre - to_eigen(dBodyGetPosition(b)));
    }
  }

  void destroy(Robot& r) {
    for (dJointID j : r.hinges) dJointDestroy(j);
    for (dGeomID g : r.geoms)
      if (g != nullptr) dGeomDestroy(g);
    dSpaceDestroy(r.space);
    for (dBodyID b : r.bodies) dBodyDestroy(b);
  }
};

World::World(const WorldParams& params) : impl_(std::make_unique<Impl>()) {
  ensure_ode();
  auto& w = *impl_;
  w.params = params;
  w.world = dWorldCreate();
  dWorldSetGravity(w.world, 0, 0, kGravity);
  dWorldSetCFM(w.world, kWorldCfm);
  dWorldSetContactSurfaceLayer(w.world, kSurfaceLayer);
  dWorldSetAutoDisableFlag(w.world, 1);  // thresholds: ODE defaults, as rcssserver3d
  w.top = dHashSpaceCreate(nullptr);
  w.contacts = dJointGroupCreate(0);
  w.ground = dCreatePlane(w.top, 0, 0, 1, 0);
  dGeomSetData(w.ground, &w.ground_info);
  if (params.with_ball) {
    w.ball = dBodyCreate(w.world);
    dMass m;
    dMassSetSphereTotal(&m, kBallMass, kBallRadius);
    dBodySetMass(w.ball, &m);
    dBodySetPosition(w.ball, 0, 0, kBallRadius);
    w.ball_geom = dCreateSphere(w.top, kBallRadius);
    dGeomSetBody(w.ball_geom, w.ball);
    dGeomSetData(w.ball_geom, &w.ball_info);
    if (w.fast()) {
      w.ball_tree = std::make_unique<detail::FastTree>();
      detail::build_fast_tree(*w.ball_tree, {w.ball}, {-1}, {});
    }
  }
}

World::~World() {
  auto& w = *impl_;
  dJointGroupEmpty(w.contacts);
  for (auto& [id, r] : w.robots) w.destroy(r);
  dJointGroupDestroy(w.contacts);
  dSpaceDestroy(w.top);  // destroys ground and ball geoms
  dWorldDestroy(w.world);
}

int World::add_robot(int type, const Eigen::Vector3d& offset) {
  ensure_ode();
  auto& w = *impl_;
  const auto& bp = detail::nao_blueprint(type);  // throws on a bad type
  const int id = w.next_id++;
  auto& r = w.robots[id];
  r.type = type;
  r.bp = &bp;
  r.hinge_index.fill(-1);
  r.space = dHashSpaceCreate(w.top);
  const Vector3d base = kTorsoCreation;
  for (std::size_t i = 0; i < bp.parts.size(); ++i) {
    const auto& part = bp.parts[i];
    dBodyID b = dBodyCreate(w.world);
    dMass m;
    switch (part.shape) {
      case detail::Shape::Box: dMassSetBoxTotal(&m, part.mass, part.size.x(), part.size.y(), part.size.z()); break;
      case detail::Shape::Capsule: dMassSetCapsuleTotal(&m, part.mass, 3, part.size.x(), part.size.y()); break;
      case detail::Shape::Sphere: dMassSetSphereTotal(&m, part.mass, part.size.x()); break;
    }
    dBodySetMass(b, &m);
    const Vector3d p(f32(base.x() + part.position.x()), f32(base.y() + part.position.y()),
                     f32(base.z() + part.position.z()));
    dBodySetPosition(b, p.x() + offset.x(), p.y() + offset.y(), p.z() + offset.z());
    r.bodies.push_back(b);
    dGeomID g = nullptr;
    if (part.collider) {
      switch (part.shape) {
        case detail::Shape::Box: g = dCreateBox(r.space, part.size.x(), part.size.y(), part.size.z()); break;
        case detail::Shape::Capsule: g = dCreateCapsule(r.space, part.size.x(), part.size.y()); break;
        case detail::Shape::Sphere: g = dCreateSphere(r.space, part.size.x()); break;
      }
      dGeomSetBody(g, b);
      r.infos.push_back({&detail::nao_surface(), id, part.foot});
      dGeomSetData(g, &r.infos.back());
    }
    r.geoms.push_back(g);
    if (const auto h = bp.hinge_of_part(static_cast<int>(i))) {
      const auto& hs = bp.hinges[static_cast<std::size_t>(*h)];
      dJointID j = dJointCreateHinge(w.world, nullptr);
      dJointAttach(j, r.bodies[static_cast<std::size_t>(hs.child)], r.bodies[static_cast<std::size_t>(hs.parent)]);
      const Vector3d a(f32(base.x() + hs.anchor.x()) + offset.x(), f32(base.y() + hs.anchor.y()) + offset.y(),
                       f32(base.z() + hs.anchor.z()) + offset.z());
      dJointSetHingeAnchor(j, a.x(), a.y(), a.z());
      dJointSetHingeAxis(j, hs.axis.x(), hs.axis.y(), hs.axis.z());
      dJointSetHingeParam(j, dParamCFM, f32(1e-8));
      dJointSetHingeParam(j, dParamStopCFM, f32(1e-8));
      dJointSetHingeParam(j, dParamStopERP, f32(0.8));
      dJointSetHingeParam(j, dParamFudgeFactor, f32(1e-5));
      dJointSetHingeParam(j, dParamBounce, 1.0);
      dJointSetHingeParam(j, dParamLoStop, hs.lo);
      dJointSetHingeParam(j, dParamHiStop, hs.hi);
      dJointSetHingeParam(j, dParamFMax, 10.0);
      r.hinge_index[static_cast<std::size_t>(nao::index(hs.joint))] = static_cast<int>(r.hinges.size());
      r.hinges.push_back(j);
    }
  }
  if (w.fast()) {
    std::vector<int> parent(bp.parts.size(), -1);
    for (const auto& hs : bp.hinges) parent[static_cast<std::size_t>(hs.child)] = hs.parent;
    detail::build_fast_tree(r.fast, r.bodies, parent, r.hinges);
  }
  return id;
}

void World::remove_robot(int id) {
  auto& w = *impl_;
  auto it = w.robots.find(id);
  if (it == w.robots.end()) return;
  dJointGroupEmpty(w.contacts);
  w.destroy(it->second);
  w.robots.erase(it);
}

bool World::has_robot(int id) const { return impl_->robots.count(id) != 0; }

int World::robot_type(int id) const { return impl_->robot(id).type; }

void World::set_joint_velocity(int id, nao::Joint joint, double velocity) {
  auto& r = impl_->robot(id);
  const int hi = r.hinge_index[static_cast<std::size_t>(nao::index(joint))];
  if (hi < 0 || !std::isfinite(velocity)) return;
  const auto& hs = r.bp->hinges[static_cast<std::size_t>(hi)];
  dJointID j = r.hinges[static_cast<std::size_t>(hi)];
  const double v = std::copysign(std::min(std::abs(velocity), hs.max_speed), velocity);
  const double angle = impl_->hinge_angles(r)[static_cast<std::size_t>(hi)];
  if (angle > hs.lo && angle < hs.hi) dJointSetHingeParam(j, dParamVel, f32(v));
  if (v != 0) dBodyEnable(r.bodies[static_cast<std::size_t>(hs.child)]);
}

void World::place_robot(int id, const Eigen::Vector3d& torso_pos, double yaw, PlaceTiming timing) {
  auto& r = impl_->robot(id);
  if (timing == PlaceTiming::AfterSensors) {
    r.pending = PendingPlace{torso_pos, yaw};
    return;
  }
  impl_->place_upright(r, torso_pos, yaw);
}

void World::translate_robot(int id, const Eigen::Vector3d& torso_pos) {
  auto& r = impl_->robot(id);
  impl_->place(r, torso_pos, Matrix3d::Identity());
}

void World::step() {
  ensure_ode();
  auto& w = *impl_;
  w.guard();
  if (w.ball != nullptr) Impl::add_drag(w.ball, kDrag, kBallAngularDrag);
  for (auto& [id, r] : w.robots) w.pre_physics(r);
  w.step_fast = w.fast() && !w.any_exact_fall();
  dSpaceCollide(w.top, &w, &Impl::near_callback);
  if (w.step_fast) {
    w.fast_trees.clear();
    for (auto& [id, r] : w.robots) w.fast_trees.push_back(&r.fast);
    if (w.ball_tree) w.fast_trees.push_back(w.ball_tree.get());
    detail::FastParams fp{kStep, kGravity, kWorldCfm, dWorldGetERP(w.world), kSurfaceLayer, dInfinity};
    fp.contact_drift = w.params.fast_contact_drift;
    fp.leg_compliance = w.params.fast_leg_compliance;
    detail::fast_step(fp, w.fast_trees, w.fast_contacts);
    w.fast_contacts.clear();
  } else {
    dWorldStep(w.world, kStep);
    if (w.fast()) {
      w.after_exact_step();
      ++w.exact_fall_steps;
    }
  }
  if (w.fast()) w.update_exact_falls();
  ++w.revision;
  for (auto& [id, r] : w.robots) w.read_feet(r);
  dJointGroupEmpty(w.contacts);
  ++w.steps;
}

RobotSense World::sense(int id) const {
  const auto& r = impl_->robot(id);
  RobotSense s;
  const std::vector<double>& angles = impl_->hinge_angles(r);
  for (std::size_t j = 0; j < s.joint_angle.size(); ++j) {
    const int hi = r.hinge_index[j];
    s.joint_angle[j] = hi < 0 ? 0.0 : angles[static_cast<std::size_t>(hi)];
  }
  dBodyID torso = r.bodies[0];
  s.torso = pose_of(torso);
  s.gyro = s.torso.linear().transpose() * to_eigen(dBodyGetAngularVel(torso));
  s.acc = r.acc;
  for (std::size_t f = 0; f < 4; ++f) s.feet[f] = r.feet[f].reading;
  s.head = pose_of(r.bodies[static_cast<std::size_t>(r.bp->part_index("head"))]);
  s.resting = std::none_of(r.bodies.begin(), r.bodies.end(), [](dBodyID b) { return dBodyIsEnabled(b) != 0; });
  return s;
}

Eigen::Isometry3d World::torso_pose(int id) const { return pose_of(impl_->robot(id).bodies[0]); }

std::vector<BodyPose> World::body_poses(int id) const {
  const auto& r = impl_->robot(id);
  std::vector<BodyPose> out;
  out.reserve(r.bodies.size());
  for (std::size_t i = 0; i < r.bodies.size(); ++i) {
    out.push_back({std::string(r.bp->parts[i].name), pose_of(r.bodies[i])});
  }
  return out;
}

Eigen::Vector3d World::ball_position() const {
  if (impl_->ball == nullptr) return {0, 0, 0};
  return to_eigen(dBodyGetPosition(impl_->ball));
}

void World::set_ball(const Eigen::Vector3d& pos, const Eigen::Vector3d& vel) {
  if (impl_->ball == nullptr) return;
  dBodySetPosition(impl_->ball, pos.x(), pos.y(), pos.z());
  dBodySetLinearVel(impl_->ball, vel.x(), vel.y(), vel.z());
  dBodySetAngularVel(impl_->ball, 0, 0, 0);
  dBodyEnable(impl_->ball);
  if (impl_->ball_tree) impl_->ball_tree->warm = false;
}

long World::divergence_resets() const { return impl_->recoveries; }

long World::exact_fall_steps() const { return impl_->exact_fall_steps; }

double World::time() const { return static_cast<double>(impl_->steps) * nao::kCycle; }

}  // namespace gaitswarm::sim
