#pragma once
/// `gaitswarm swap` (Algorithm 3 of Tao et al. 2021): the exchange daemon of one group.
///
/// Connects to the master and gets the run parameters, serves the group's K agents: gives each
/// a particle slot (with its last state after any restart), gathers the pbests into the Local
/// Pool each iteration, every P iterations sends lbest to the master and puts the gbest it gets
/// back into a random slot, then sends the pool to the agents.
///
/// Durability: every report is appended to `evaluations_g<G>.jsonl` before it is used, and the
/// state (pool, particle states, iteration, pending exchange) is written atomically to
/// `swap_g<G>.json` at every iteration and exchange. `resume` reloads both, so after kill -9 no
/// completed evaluation is lost or repeated.
///
/// Stragglers: a particle whose report is overdue (its agent is slow, stopped, disconnected or
/// dead) for longer than `distributed.straggler_deadline_s` is handed (`takeover`) with its last
/// state and the current pool to an agent that has already reported this iteration; the first
/// report of the particle counts, a later one is ignored, and the late owner gets the new state
/// of its particle (`params`) before the next pool. A slot without a connected agent is handed
/// on after a short grace (kVacantGrace) instead of the whole deadline.

#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/problem/problem.hpp"
#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/net/reconnect.hpp"
#include "gaitswarm/net/session.hpp"
#include "gaitswarm/pso/pools.hpp"

namespace gaitswarm::slave_swap {

struct SwapOptions {
  std::string master_host = "127.0.0.1";
  std::uint16_t master_port = 0;
  int group = 0;
  net::tcp::endpoint listen{net::asio::ip::make_address("127.0.0.1"), 0};
  std::filesystem::path state_dir = ".";     ///< checkpoint + journal directory
  bool resume = false;                       ///< continue from the checkpoint if there is one
  std::filesystem::path port_file;           ///< if set, the bound agent port is written here
  net::SessionOptions session;
  double retry_s = 30.0;                     ///< master reconnect window
  /// Describes the run's objective (its box checks reported positions); the default knows the
  /// benchmark functions, `gaitswarm swap` passes agent_client::describe_problem for gaits.
  problem::Describer problem = problem::describe_benchmark;
};

class SwapDaemon {
 public:
  SwapDaemon(net::asio::io_context& io, SwapOptions options, net::Token token);
  ~SwapDaemon();
  SwapDaemon(const SwapDaemon&) = delete;
  SwapDaemon& operator=(const SwapDaemon&) = delete;

  /// Loads the checkpoint (resume) and connects. Throws std::runtime_error on an unreadable
  /// checkpoint. `on_finished(code)`: 0 after a stop from the master, 1 if it stayed unreachable.
  void start(std::function<void(int)> on_finished);
  /// Stops agents and finishes with code 0 (state stays resumable).
  void stop();

  /// Port agents connect to (0 before listening).
  std::uint16_t agent_port() const;
  std::uint64_t iteration() const { return iteration_; }
  std::uint64_t evaluations() const { return evaluations_; }

 private:
  enum class Phase { evaluating, awaiting_gbest };

  void connect_master();
  void schedule_reconnect();
  void listen(const std::string& run_id);
  std::error_code on_master_message(const net::Envelope& e);
  void configure(const net::Params& p);
  void on_agent_ready(const std::shared_ptr<net::Session>& s);
  void assign_slot(const std::shared_ptr<net::Session>& s);
  /// The `params` of slot `slot` (with its last state).
  net::Params params_for(std::size_t slot) const;
  std::error_code on_agent_message(const std::shared_ptr<net::Session>& s, const net::Envelope& e);
  /// Applies one report (validated); `journal` false when replaying.
  void apply_report(std::size_t slot, const nlohmann::json& line, bool journal);
  void complete_iteration();
  void begin_iteration();
  void send_lbest();
  void checkpoint();
  void load_checkpoint();
  void finish(int code);
  /// Straggler deadline: a timer tick hands overdue particles to agents that are done.
  void schedule_straggler_check();
  void check_stragglers();
  /// Dimension of the search space: the box's, else that of the pool's points (0: none yet).
  std::size_t dimension() const;
  std::optional<pso::SearchBox> problem_box(const problem::TrainConfig& config) const;
  /// The deadline in force: the configured one, or the automatic one from eval_times_.
  double straggler_deadline_s() const;
  /// A slot whose agent reported this iteration and is not evaluating a borrowed particle.
  std::optional<std::size_t> free_helper() const;

  net::asio::io_context& io_;
  SwapOptions opt_;
  net::Token token_;
  std::filesystem::path checkpoint_file_, journal_file_;
  net::Reconnect retry_;  // towards the master: backoff up to 0.5 s
  std::shared_ptr<net::Session> master_;
  std::unique_ptr<net::Listener> listener_;
  std::vector<std::shared_ptr<net::Session>> waiting_;  // agents connected before params
  /// One particle's slot: its agent, state and progress in the iteration in progress.
  struct Slot {
    std::shared_ptr<net::Session> agent;  ///< the agent that owns the slot (null: vacant)
    nlohmann::json state = nullptr;        ///< particle state (null before its first report)
    bool reported = false;                 ///< reported in the iteration in progress
    /// The agents the particle was handed to this iteration (a report of it is accepted from
    /// them), and the time of the last hand-over.
    std::vector<std::weak_ptr<net::Session>> lent_to;
    std::optional<std::chrono::steady_clock::time_point> lent_at;
    std::optional<std::uint64_t> taken_over;      ///< last iteration continued by another agent
    std::optional<std::uint64_t> lent_iteration;  ///< last iteration handed to another agent
  };
  /// A new iteration: no slot has reported or is lent.
  void clear_iteration();
  bool all_reported() const;

  std::string run_id_;
  std::optional<problem::TrainConfig> config_;
  nlohmann::json params_config_;
  std::uint64_t seed_ = 0;
  std::optional<pso::LocalPool> lp_;
  std::vector<Slot> slots_;
  std::uint64_t iteration_ = 0;
  Phase phase_ = Phase::evaluating;
  std::optional<net::Lbest> pending_lbest_;
  std::optional<net::Pool> last_pool_;
  net::asio::steady_timer straggler_timer_;
  std::chrono::steady_clock::time_point iteration_started_;
  std::deque<double> eval_times_;  ///< recent eval_seconds of the group (automatic deadline)
  std::uint64_t takeovers_ = 0;
  std::uint64_t evaluations_ = 0;
  std::unique_ptr<gaitswarm::Journal> journal_;
  bool finished_ = false;
  std::shared_ptr<bool> alive_;
  std::function<void(int)> on_finished_;
  std::optional<pso::SearchBox> box_;  // reported points must lie in it (unknown: dimension only)
};

}  // namespace gaitswarm::slave_swap
