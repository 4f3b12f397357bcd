// The monitor stream against the one recorded from rcssserver3d 0.7.x (fixtures monitor/): the
// full state's scene graph has the server's node structure, models and materials node for node,
// its robot bodies sit where the real server put them for the same standing NAO, and deltas have
// the recorded structure. A monitor that displays the real server (RoboViz, rcssmonitor3d)
// parses exactly this.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "gaitswarm/sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace gaitswarm::sim {
namespace {

using test::standing_nao;
using test::step;
using test::training_params;

std::string fixture(const std::string& name) {
  std::ifstream in(std::filesystem::path(GAITSWARM_FIXTURES_DIR) / "monitor" / name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The scene graph after (RSG 0 1) / (RDS 0 1).
std::string scene_of(const std::string& msg) {
  for (const char* head : {"(RSG 0 1)", "(RDS 0 1)"}) {
    const auto i = msg.find(head);
    if (i != std::string::npos) return msg.substr(i + 9);
  }
  return {};
}

/// The structure without the numbers of the transforms: SLT contents dropped, "(nd (" = "(nd(".
std::string skeleton(std::string scene) {
  scene = std::regex_replace(scene, std::regex("\\(SLT[^)]*\\)"), "");
  scene = std::regex_replace(scene, std::regex("\\(nd TRF \\(nd"), "(nd TRF(nd");
  scene = std::regex_replace(scene, std::regex("\\(nd \\("), "(nd(");
  return std::regex_replace(scene, std::regex("\\(nd TRF \\)"), "(nd TRF)");
}

/// Translations of every SLT in order (column-major 4x4: elements 12..14).
std::vector<std::array<double, 3>> translations(const std::string& scene) {
  std::vector<std::array<double, 3>> out;
  const std::regex slt("\\(SLT([^)]*)\\)");
  for (std::sregex_iterator it(scene.begin(), scene.end(), slt), end; it != end; ++it) {
    std::stringstream s((*it)[1]);
    std::array<double, 16> m{};
    for (double& v : m) s >> v;
    out.push_back({m[12], m[13], m[14]});
  }
  return out;
}

class MonitorFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    // As the recorder: one NAO of type 0, unum 1, beamed to (-3, 0) facing +x and settled, then
    // the monitor connects.
    agent_ = standing_nao(sim_, "ref", 1, -3, 0, 0, 100);
    sim_.set_monitor_enabled(true);
  }
  /// The next `n` monitor messages while the agent turns its head, as in the recording.
  std::vector<std::string> monitor_messages(std::size_t n) {
    std::vector<std::string> out;
    for (int i = 0; i < 40 && out.size() < n; ++i) {
      step(sim_, agent_, "(he1 1.0)");
      if (sim_.has_monitor_frame()) out.emplace_back(sim_.monitor_frame());
    }
    return out;
  }
  Simulation sim_{training_params()};
  AgentId agent_{};
};

TEST_F(MonitorFixture, FullStateHasTheServersSceneGraph) {
  const std::string real = scene_of(fixture("00_full_state.sexp"));
  const std::string ours = scene_of(sim_.monitor_full_state());
  ASSERT_FALSE(real.empty());
  ASSERT_FALSE(ours.empty());
  EXPECT_EQ(skeleton(ours), skeleton(real));
  for (const char* model : {"models/naobody0.obj", "models/naohead.obj", "models/rupperarm0.obj", "models/lshank0.obj",
                            "models/lfoot.obj", "matNum1 matLeft matType0 naowhite"})
    EXPECT_NE(ours.find(model), std::string::npos) << model;
}

TEST_F(MonitorFixture, StandingRobotBodiesAreWhereTheRealServerPutThem) {
  const auto real = translations(scene_of(fixture("00_full_state.sexp")));
  const auto ours = translations(scene_of(sim_.monitor_full_state()));
  ASSERT_EQ(ours.size(), real.size());
  // The static nodes and the ball exactly (6 significant digits), the bodies of the standing
  // NAO within 1 mm (measured: within 0.2 mm after the same beam and settling).
  const std::size_t first_robot_node = real.size() - 27;  // group + 23 bodies + 2 mesh rotations + selection
  for (std::size_t i = 0; i < real.size(); ++i) {
    // The ball rests 0.24 mm deeper in the real server's soft contact.
    const double tol = i + 1 == first_robot_node ? 0.001 : i < first_robot_node ? 1e-5 : 0.001;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(ours[i][static_cast<std::size_t>(k)], real[i][static_cast<std::size_t>(k)], tol)
          << "transform " << i << " axis " << k;
  }
}

TEST_F(MonitorFixture, FullStateThenDeltasHaveTheRecordedStructure) {
  const auto msgs = monitor_messages(4);
  ASSERT_EQ(msgs.size(), 4u);
  EXPECT_NE(msgs[0].find("(RSG 0 1)"), std::string::npos);
  EXPECT_EQ(skeleton(scene_of(msgs[0])), skeleton(scene_of(fixture("00_full_state.sexp"))));
  // The first delta after a full state repeats the visibility of every node; later ones do not.
  const char* names[] = {"01_delta.sexp", "02_delta.sexp", "03_delta.sexp"};
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(msgs[i].rfind("((time ", 0), 0u) << msgs[i].substr(0, 80);
    EXPECT_EQ(skeleton(scene_of(msgs[i])), skeleton(scene_of(fixture(names[i - 1])))) << names[i - 1];
  }
  // The head turned: a few body nodes carry a transform in the deltas, not every node.
  const auto moved = translations(scene_of(msgs[3])).size();
  EXPECT_GE(moved, 1u);
  EXPECT_LT(moved, 24u);
}

}  // namespace
}  // namespace gaitswarm::sim
