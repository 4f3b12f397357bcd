// The engine in-process against the embedded simulator's ODE world with the server's timing
// (reply to frame k applied before the step producing frame k+2): a few simulated seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>

#include "gaitswarm/sim/world.hpp"
#include "gaitswarm/walk_engine/navigation.hpp"
#include "gaitswarm/walk_engine/parameter_files.hpp"
#include "gaitswarm/walk_engine/walk_engine.hpp"
#include "support/world_sensors.hpp"

namespace we = gaitswarm::walk_engine;
namespace sim = gaitswarm::sim;
namespace nao = gaitswarm::nao;

namespace {

struct WalkRun {
  double forward = 0, lateral = 0, min_z = 1, com_rms = 0, final_speed = 0;
  we::WalkPhase final_phase = we::WalkPhase::Starting;
};

WalkRun walk(const we::WalkParameters& params, double walk_s, double stop_s,
             sim::PhysicsMode physics = sim::PhysicsMode::Exact) {
  sim::WorldParams wp;
  wp.physics = physics;
  sim::World world(wp);
  const int id = world.add_robot(params.robot_type);
  world.place_robot(id, {-5, 0, 0.40}, -std::numbers::pi / 2);
  we::WalkEngine engine(params);
  we::HeadingEstimator heading;
  std::deque<we::JointArray> pending;
  WalkRun r;
  Eigen::Vector3d p0;
  double sq = 0;
  int n = 0;
  const double settle = 0.5;
  for (int k = 0; world.time() < settle + walk_s + stop_s; ++k) {
    gaitswarm::test::step_replying_late(world, id, pending);
    const auto sense = world.sense(id);
    const double t = world.time();
    we::SensorData s = gaitswarm::test::sensor_data(sense, t);
    const double yaw = heading.update(t, sense.gyro.z(), k == 0 ? std::optional<double>(0.0) : std::nullopt);
    const Eigen::Vector3d p = sense.torso.translation();
    if (k == 0) p0 = p;
    we::WalkRequest req;
    if (t > settle && t < settle + walk_s) req = we::follow_line({p.x(), p.y(), yaw}, {p0.x(), p0.y(), 0}, 1.0);
    const auto o = engine.update(s, req);
    pending.push_back(o.velocity);
    if (o.telemetry.com_measured && engine.phase() != we::WalkPhase::Standing) {
      sq += (*o.telemetry.com_measured - o.telemetry.com_planned).squaredNorm();
      ++n;
    }
    r.min_z = std::min(r.min_z, p.z());
    r.forward = p.x() - p0.x();
    r.lateral = p.y() - p0.y();
  }
  r.com_rms = n > 0 ? std::sqrt(sq / n) : 1.0;
  r.final_phase = engine.phase();
  return r;
}

}  // namespace

TEST(WorldWalk, DefaultGaitWalksForwardStraightAndStopsStanding) {
  const std::string src = GAITSWARM_SOURCE_DIR;
  const auto table = we::load_parameter_table(src + "/configs/walk/parameters.json");
  const auto params = we::load_walk_parameters(src + "/configs/walk/default.json", table);
  const WalkRun r = walk(params, 4.0, 6.0);
  EXPECT_GT(r.min_z, 0.28) << "fell";
  EXPECT_GT(r.forward, 1.2);      // >= 0.3 m/s over 4 s including the start ramp
  EXPECT_LT(std::abs(r.lateral), 0.15);
  EXPECT_LT(r.com_rms, 0.03);     // measured (FK) COM follows the plan
  EXPECT_EQ(r.final_phase, we::WalkPhase::Standing);
}

// The trainer and eval use fast physics by default: the default gait must hold there too.
TEST(WorldWalk, DefaultGaitWalksForwardInFastPhysics) {
  const std::string src = GAITSWARM_SOURCE_DIR;
  const auto table = we::load_parameter_table(src + "/configs/walk/parameters.json");
  const auto params = we::load_walk_parameters(src + "/configs/walk/default.json", table);
  const WalkRun r = walk(params, 4.0, 6.0, sim::PhysicsMode::Fast);
  EXPECT_GT(r.min_z, 0.28) << "fell";
  EXPECT_GT(r.forward, 1.2);
  EXPECT_LT(std::abs(r.lateral), 0.15);
  EXPECT_EQ(r.final_phase, we::WalkPhase::Standing);
}
