#pragma once
/// `gaitswarm master` (Algorithm 2 of Tao et al. 2021): one per run.
///
/// Waits until all G swap groups joined, sends them the run parameters; at each exchange
/// collects every group's lbest into the Elite Pool, takes gbest and broadcasts it. Stops on
/// the evaluation budget, the target cost, the wall time or request_stop() (SIGINT/SIGTERM),
/// then tells the swaps to stop and writes the results.
///
/// Files in `out_dir`: master.json (checkpoint, atomically rewritten at every exchange),
/// exchanges.jsonl (one line per exchange), progress.json (for `gaitswarm train`), best.json.

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaitswarm/common/run_files.hpp"
#include "gaitswarm/problem/problem.hpp"
#include "gaitswarm/problem/train_config.hpp"
#include "gaitswarm/master/status_server.hpp"
#include "gaitswarm/net/session.hpp"
#include "gaitswarm/pso/types.hpp"

namespace gaitswarm::master {

struct MasterOptions {
  problem::TrainConfig config;
  net::tcp::endpoint listen{net::asio::ip::make_address("127.0.0.1"), 0};
  std::filesystem::path out_dir = ".";
  bool resume = false;               ///< continue from out_dir/master.json if present
  std::filesystem::path port_file;   ///< if set, the bound port is written here
  /// If set, the status page (StatusServer) listens here; its port goes to out_dir/status.port.
  std::optional<net::tcp::endpoint> status_listen;
  net::SessionOptions session;
  std::vector<std::string> parameter_names;  ///< for best.json; default x0..x(D-1)
  /// Extra best.json content for a position (the backend's describe(): units, robot type...);
  /// written under "describe" when set and not null.
  std::function<nlohmann::json(const std::vector<double>&)> describe;
  /// Describes the run's objective (its box checks lbest positions); the default knows the
  /// benchmark functions, `gaitswarm master` passes agent_client::describe_problem for gaits.
  problem::Describer problem = problem::describe_benchmark;
};

/// Why a run with these totals stops (evaluation budget, target cost, wall time), or nothing.
std::optional<std::string> stop_reason(const problem::TrainConfig& config, std::uint64_t evaluations,
                                       double best_cost, double elapsed_s);

/// The stop reason of the run checkpointed in `out_dir`/master.json if that run has finished
/// already (a resume would have nothing to do); nothing when there is no checkpoint or the run
/// goes on. Throws on an unreadable checkpoint.
std::optional<std::string> finished_run(const problem::TrainConfig& config, const std::filesystem::path& out_dir);

class Master {
 public:
  Master(net::asio::io_context& io, MasterOptions options, net::Token token);
  ~Master();
  Master(const Master&) = delete;
  Master& operator=(const Master&) = delete;

  /// Binds, loads the checkpoint (resume). `on_finished(0)` fires once the run stopped and the
  /// results are written; already within start() when the resumed run had finished before
  /// (its results are left untouched). Throws on bind failure or an unreadable checkpoint.
  void start(std::function<void(int)> on_finished);
  /// Stop command: results so far are written, swaps are told to stop.
  void request_stop(const std::string& reason);

  std::uint16_t port() const { return listener_->local_endpoint().port(); }
  const std::string& run_id() const { return run_id_; }
  std::uint64_t exchanges() const { return exchange_; }
  std::uint64_t evaluations() const;
  const pso::PbestEntry& best() const { return best_; }
  /// Wall time of the last completed exchange (for benchmarks): from the first lbest of the
  /// exchange to the gbest broadcast, and from the previous broadcast to this one.
  std::chrono::duration<double> last_collect_time() const { return last_collect_; }
  /// What the status page shows: run id, state, evaluations (done, budget, per second, ETA),
  /// best fitness (the user's sign: maximised for gaits), per group (connected, address,
  /// configured agents, evaluations, last lbest) and the best-so-far curve, one point per
  /// exchange as [evaluations, best fitness] (at most ~1000 points, evenly thinned).
  nlohmann::json status() const;
  /// Port of the status page, 0 when it is off.
  std::uint16_t status_port() const { return status_ ? status_->port() : 0; }

 private:
  void on_swap_ready(const std::shared_ptr<net::Session>& s);
  std::error_code on_swap_message(const std::shared_ptr<net::Session>& s, const net::Envelope& e);
  void send_params(const std::shared_ptr<net::Session>& s, int group);
  void complete_exchange();
  std::optional<std::string> stop_reason() const;
  double elapsed_s() const;
  void checkpoint();
  void load_checkpoint();
  void write_results();
  void tick();
  void finish();

  net::asio::io_context& io_;
  MasterOptions opt_;
  net::Token token_;
  std::unique_ptr<net::Listener> listener_;
  net::asio::steady_timer timer_;
  std::vector<std::shared_ptr<net::Session>> swaps_;  // by group
  std::vector<std::shared_ptr<net::Session>> pending_;
  std::string run_id_;
  bool started_ = false;
  std::uint64_t exchange_ = 0;  // last completed exchange (1-based count)
  std::map<int, net::Lbest> lbests_;  // for exchange_ + 1
  std::vector<net::Gbest> gbests_;    // gbests_[k-1] of exchange k (re-sent to restarted swaps)
  std::vector<std::uint64_t> group_evals_;
  pso::PbestEntry best_;
  std::uint64_t best_exchange_ = 0;
  double elapsed_before_ = 0.0;
  std::chrono::steady_clock::time_point started_at_;
  std::chrono::steady_clock::time_point first_lbest_at_;
  std::chrono::duration<double> last_collect_{0};
  std::unique_ptr<gaitswarm::Journal> exchange_log_;
  std::optional<std::string> stopping_;
  bool finished_ = false;
  std::vector<double> group_lbest_cost_;                        // last lbest per group (status)
  std::vector<std::pair<std::uint64_t, double>> curve_;          // [evaluations, best cost] per exchange
  std::uint64_t evaluations_at_start_ = 0;                       // for the rate of this process
  std::unique_ptr<StatusServer> status_;
  std::shared_ptr<bool> alive_;
  std::function<void(int)> on_finished_;
  std::optional<pso::SearchBox> box_;  // lbest positions must lie in it (unknown: dimension only)
};

}  // namespace gaitswarm::master
