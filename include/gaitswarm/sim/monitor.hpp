#pragma once
/// Monitor-port frames (spec simspark-nao.md 8.1): a full state (environment parameters,
/// `(RSG 0 1)` and the whole scene graph) and incremental `(RDS 0 1)` deltas that carry an SLT
/// transform only for nodes that moved by more than 0.005. Numbers use 6 significant digits.
///
/// The scene graph is rcssserver3d's: its static nodes as recorded (lights, field, sky box,
/// goals, borders), the ball, and per robot a group node with one node per body in the server's
/// order, drawn with the league's NAO meshes (models/naobody<type>.obj, ...) or small primitives
/// for the joint bodies, so RoboViz and rcssmonitor3d show the NAO as with the real server.

#include <Eigen/Geometry>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitswarm/sim/game_state.hpp"
#include "gaitswarm/sim/world.hpp"

namespace gaitswarm::sim {

/// One robot of the monitor scene.
struct MonitorRobot {
  int key = 0;                       ///< stable identity (structure changes are detected by it)
  Side side = Side::None;
  std::span<const BodyPose> parts;
  int unum = 0;  ///< uniform number (materials matNum<unum>)
  int type = 0;  ///< robot type 0..4 (models and materials of that type)
};

class MonitorWriter {
 public:
  /// Builds the next monitor frame into `out` (replaced): a full state when `full` is true or
  /// the set of robots changed since the last frame, else a delta.
  void write(const GameState& game, const Eigen::Vector3d& ball,
             std::span<const MonitorRobot> robots, bool full, std::string& out);
  /// A full state for a client that just connected, without changing the delta baseline.
  void write_full(const GameState& game, const Eigen::Vector3d& ball,
                  std::span<const MonitorRobot> robots, std::string& out);

 private:
  void game_predicates(const GameState& game, bool full, std::string& out);
  void scene(const Eigen::Vector3d& ball, std::span<const MonitorRobot> robots, bool full,
             bool update_baseline, std::string& out);
  void transform_node(const Eigen::Isometry3d& pose, bool full, std::size_t slot,
                      bool update_baseline, std::string& out);

  std::vector<int> keys_;                  ///< robot keys of the last frame, in order
  std::vector<std::array<double, 16>> last_;  ///< last sent SLT per transform slot
  bool sent_any_ = false;
  bool first_delta_ = false;               ///< the next delta is the first after a full state
  bool team_left_sent_ = false, team_right_sent_ = false;
  int half_ = -1, score_left_ = -1, score_right_ = -1, play_mode_ = -1;
};

}  // namespace gaitswarm::sim
