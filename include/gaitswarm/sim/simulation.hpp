#pragma once
/// The embedded simulator's server logic, without sockets: agents connect and disconnect, their
/// frames and the trainer's are fed in, and cycles are run in the order of rcssserver3d 0.7.3
/// (spec simspark-nao.md 2.2):
///
///   begin_cycle(): (1) realise every agent command read since the last cycle (hinge velocities
///                  are written at once, scene/init/beam are kept for the pre-physics pass, say
///                  is broadcast, syn marks the agent synced); trainer commands only every
///                  second cycle; (2) the frames built at the end of the previous cycle become
///                  the ones to send now (sense_frame()).
///   end_cycle():   (4a) stored scene/init/beam, (4b-d) one physics step of every field,
///                  (4e) game control (clock, ball in BeforeKickOff, fall rule), (5) build every
///                  agent's next sense frame; every second cycle a monitor frame.
///
/// A reply to frame k therefore shows in frame k+2 (fixtures README 6.2). Tests drive this class
/// in-process; sim::Server wires it to TCP.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "gaitswarm/sim/game_state.hpp"
#include "gaitswarm/sim/world.hpp"

namespace gaitswarm::sim {

struct SimulationParams {
  PhysicsMode physics = PhysicsMode::Fast;  ///< World stepper
  bool fast_exact_falls = true;   ///< fast mode: falling robots stepped by dWorldStep (WorldParams)
  bool sync_mode = true;          ///< wait for every agent's (syn) before a cycle
  bool training = false;          ///< beam noise off; mypos/myorien/ballpos in See (fixtures config)
  bool isolated = true;           ///< one World per agent (they never meet); false: one shared field
  std::uint64_t seed = 0;         ///< vision and beam noise
  bool vision_noise = true;       ///< stock vision noise
  bool full_view = false;         ///< 360 x 360 degree view cone (setViewCones 360 360)
  int max_agents = 22;            ///< connections beyond this are refused (1..1000)
  double start_time = 0.0;        ///< simulation time before the first cycle, s
};

using AgentId = int;

/// What the simulation reports about one agent (for tests, logs and the benchmark).
struct AgentInfo {
  AgentId id = -1;
  bool has_robot = false;
  int robot_type = 0;
  Side side = Side::None;
  int unum = 0;                   ///< 0 until init succeeded
  Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();  ///< world pose (if has_robot)
  bool fallen = false;            ///< torso centre below 0.25 m (spec 7.3)
  bool on_ground = false;         ///< torso centre below 0.15 m
  int not_standing_cycles = 0;    ///< fall-rule counters (only count when not paused)
  int on_ground_cycles = 0;
  long frames_built = 0;          ///< sense frames built for this agent so far
};

class Simulation {
 public:
  /// Throws std::invalid_argument for bad parameters (max_agents outside 1..1000).
  explicit Simulation(const SimulationParams& params);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// A new agent connection (TCP accept). nullopt when max_agents are connected.
  std::optional<AgentId> connect_agent();
  /// The agent's connection closed: it is removed at the end of the current cycle (its robot
  /// deleted, its uniform number returned). Unknown ids are ignored.
  void disconnect_agent(AgentId agent);
  /// One complete frame payload from `agent`. A frame that is not valid S-expression text gets
  /// one log line and the agent is dropped (see take_dropped()); returns false then.
  bool on_agent_bytes(AgentId agent, std::string_view payload);
  /// One complete frame payload from a monitor/trainer client; executed in the next cycle that
  /// reads trainer commands (every second cycle). Malformed frames are logged and ignored.
  void on_trainer_bytes(std::string_view payload);

  /// True when a cycle may run: in sync mode every live agent has synced (or is exempt);
  /// false in sync mode while no agent is connected.
  bool ready() const;
  void begin_cycle();
  void end_cycle();
  /// begin_cycle() + end_cycle().
  void run_cycle();

  /// The frame sent to `agent` in the sense phase of the last begun cycle; empty if none.
  std::string_view sense_frame(AgentId agent) const;
  /// Whether the last end_cycle() produced a monitor frame, and its text.
  bool has_monitor_frame() const;
  std::string_view monitor_frame() const;
  /// A full-state monitor frame (for a monitor client that just connected).
  std::string monitor_full_state();
  /// Build monitor frames only while some monitor client is connected (default: off).
  void set_monitor_enabled(bool enabled);

  /// Agents dropped by the simulation (malformed frame) since the last call; the server closes
  /// their connections.
  std::vector<AgentId> take_dropped();
  /// A trainer sent (killsim).
  bool kill_requested() const;

  std::vector<AgentId> agents() const;  ///< live agents, in connection order
  std::optional<AgentInfo> agent_info(AgentId agent) const;
  const GameState& game() const;
  double time() const;   ///< simulation time after the last cycle, s
  long cycle() const;    ///< cycles run so far
  const SimulationParams& params() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitswarm::sim
