#pragma once
/// `gaitswarm agent` (Algorithm 4 of Tao et al. 2021): owns one particle of one group.
///
/// Connects to its swap daemon, receives the run parameters (and, after a restart of either
/// side, the particle state to continue from), evaluates its position through the fitness
/// backend on a worker thread (the session keeps heartbeating), reports the position, cost and
/// whole particle state, receives the Local Pool and steps (Eq. 21). A completed evaluation the
/// swap did not acknowledge is re-sent after a reconnect instead of being recomputed.
/// Reconnects for `retry_s`; exits on a `stop` message.
///
/// Stragglers: on a `takeover` the agent evaluates another particle of its group (whose owner
/// is overdue) from that particle's state, pool and seed, reports it under that particle's
/// index and keeps its own particle as it was. An owner that gets a newer state of its own
/// particle (`params` sent after a takeover) drops whatever it was evaluating for the old one.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "gaitswarm/agent_client/fitness_backend.hpp"
#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/net/reconnect.hpp"
#include "gaitswarm/net/session.hpp"
#include "gaitswarm/pso/particle.hpp"

namespace gaitswarm::agent_client {

struct AgentOptions {
  std::string swap_host = "127.0.0.1";
  std::uint16_t swap_port = 0;
  SimulatorEndpoint sim;
  net::SessionOptions session;
  /// Reconnect window before the first `params` (afterwards the config's distributed.retry_s).
  double retry_s = 30.0;
  /// Evaluate on the io thread instead of a worker thread (in-process benchmarks with many
  /// agents and a cheap function).
  bool inline_evaluation = false;
  /// Fault injection (tests, `gaitswarm agent --slowdown`): every evaluation takes this many
  /// times its real duration (the worker sleeps for the rest). 1 = off.
  double slowdown = 1.0;
  /// Fault injection (in-process tests): builds the fitness backend instead of make_backend(),
  /// e.g. one whose evaluations fail. Empty = make_backend(config, sim).
  std::function<std::unique_ptr<FitnessBackend>(const problem::TrainConfig&)> make_backend;
};

class Agent {
 public:
  /// Does not connect yet. `io` must outlive the agent.
  Agent(net::asio::io_context& io, AgentOptions options, net::Token token);
  ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  /// Exit code when the simulator is not in the training profile (no ground truth, no sync
  /// mode): `gaitswarm train` does not restart such an agent, it stops the run with the reason.
  static constexpr int kExitServerProfile = 3;
  /// Starts connecting. `on_finished(exit_code)` fires once: 0 after `stop`, 1 when the swap
  /// stayed unreachable for the retry window, kExitServerProfile (see there).
  void start(std::function<void(int)> on_finished);
  /// Closes the session and finishes with exit code 0.
  void stop();

  std::uint64_t evaluations() const { return evaluations_; }

 private:
  void connect();
  void schedule_reconnect();
  std::error_code on_message(const net::Envelope& e);
  std::error_code on_params(const net::Params& p);
  std::error_code on_pool(const net::Pool& p);
  std::error_code on_takeover(const net::Takeover& t);
  /// Particle `slot` at iteration 0 as its owner creates it from its seed.
  pso::Particle initial_particle(int slot, std::uint64_t seed) const;
  void evaluate(std::uint64_t iteration);
  void finish_evaluation(std::uint64_t iteration, std::uint64_t epoch, const pso::Point& x, Evaluation e,
                         double seconds);
  /// Evaluates a borrowed particle (takeover) and reports it; the own particle is not touched.
  void evaluate_borrowed(std::shared_ptr<pso::Particle> p, std::uint64_t iteration, std::uint64_t seed);
  /// Backend evaluation on the worker thread, with the fault-injection slowdown.
  Evaluation timed_evaluate(const pso::Point& x, std::uint64_t seed, double& seconds);
  /// Runs a pool that arrived while an evaluation was in flight.
  void run_deferred_pool();
  void send_report(const net::Report& r);
  /// Reports the current iteration as not evaluated (pbest kept).
  void report_skipped(std::uint64_t iteration);
  void finish(int code);

  net::asio::io_context& io_;
  AgentOptions opt_;
  net::Token token_;
  net::Reconnect retry_;  // towards the swap: backoff up to 1 s
  std::shared_ptr<net::Session> session_;
  std::optional<problem::TrainConfig> config_;
  std::unique_ptr<FitnessBackend> backend_;
  std::optional<pso::Particle> particle_;
  int group_ = -1;
  int slot_ = -1;
  std::uint64_t seed_ = 0;
  std::optional<net::Report> pending_;  // last completed report (re-sent after a reconnect)
  bool evaluating_ = false;
  std::uint64_t epoch_ = 0;                 ///< bumped whenever particle_ is replaced by the swap
  std::optional<net::Pool> deferred_pool_;  ///< newest pool received while evaluating
  int eval_failures_ = 0;  ///< consecutive failed attempts of the current evaluation
  bool finished_ = false;
  std::uint64_t evaluations_ = 0;
  std::unique_ptr<net::asio::thread_pool> worker_;
  std::shared_ptr<bool> alive_;
  std::function<void(int)> on_finished_;
};

}  // namespace gaitswarm::agent_client
