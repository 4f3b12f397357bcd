// In-process PCLPSO swarm over real loopback TCP: one master, G swap daemons and G*K agents on
// one io_context thread (agents evaluate on their own worker threads unless --inline).
// Prints evaluations/s and the master's exchange coordination time.
//
//   gaitswarm_swarm_bench --groups 1 --agents 2 --evals 4000 --cost-ms 1
//   gaitswarm_swarm_bench --groups 64 --agents 16 --evals 200000 --inline
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gaitswarm/agent_client/agent.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/master/master.hpp"
#include "gaitswarm/slave_swap/swap.hpp"

using namespace gaitswarm;

int main(int argc, char** argv) {
  int groups = 1, agents = 2, period = 10, evals = 4000;
  double cost_ms = 0.0;
  bool inline_eval = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string("0"); };
    if (a == "--groups") groups = std::stoi(next());
    else if (a == "--agents") agents = std::stoi(next());
    else if (a == "--period") period = std::stoi(next());
    else if (a == "--evals") evals = std::stoi(next());
    else if (a == "--cost-ms") cost_ms = std::stod(next());
    else if (a == "--inline") inline_eval = true;
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  set_log_level("warn");
  const auto dir = std::filesystem::temp_directory_path() / ("gaitswarm_swarm_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const nlohmann::json cfg = {{"algorithm", "pclpso"},
                              {"objective", {{"function", "rastrigin"}, {"dimension", 10}}},
                              {"max_evaluations", evals},
                              {"seed", 1},
                              {"swarm", {{"groups", groups}, {"agents_per_group", agents}, {"exchange_period", period}}},
                              {"distributed", {{"eval_cost_ms", cost_ms}}}};
  const net::Token token("bench-token-0123456789");
  net::asio::io_context io;
  master::MasterOptions mo;
  mo.config = problem::parse_train_config(cfg, "bench");
  mo.out_dir = dir;
  master::Master m(io, mo, token);
  bool done = false;
  m.start([&](int) { done = true; });

  std::vector<std::unique_ptr<slave_swap::SwapDaemon>> swaps;
  for (int g = 0; g < groups; ++g) {
    slave_swap::SwapOptions so;
    so.master_port = m.port();
    so.group = g;
    so.state_dir = dir;
    swaps.push_back(std::make_unique<slave_swap::SwapDaemon>(io, so, token));
    swaps.back()->start([](int) {});
  }
  // Agents connect once their swap listens (after its master handshake).
  while (std::any_of(swaps.begin(), swaps.end(), [](const auto& s) { return s->agent_port() == 0; })) io.run_one();
  std::vector<std::unique_ptr<agent_client::Agent>> ags;
  for (int g = 0; g < groups; ++g) {
    for (int k = 0; k < agents; ++k) {
      agent_client::AgentOptions ao;
      ao.swap_port = swaps[static_cast<std::size_t>(g)]->agent_port();
      ao.inline_evaluation = inline_eval;
      ags.push_back(std::make_unique<agent_client::Agent>(io, ao, token));
      ags.back()->start([](int) {});
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  double collect_sum = 0, collect_max = 0;
  std::uint64_t seen = 0;
  while (!done) {
    io.run_one();
    if (m.exchanges() != seen) {
      seen = m.exchanges();
      const double c = m.last_collect_time().count();
      collect_sum += c;
      collect_max = std::max(collect_max, c);
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io.run_for(std::chrono::milliseconds(200));
  std::printf("groups %d agents/group %d period %d cost %.3f ms%s: %llu evaluations in %.3f s = %.0f eval/s; "
              "%llu exchanges, lbest collection mean %.3f ms max %.3f ms; best cost %.4g\n",
              groups, agents, period, cost_ms, inline_eval ? " (inline)" : "",
              static_cast<unsigned long long>(m.evaluations()), secs, static_cast<double>(m.evaluations()) / secs,
              static_cast<unsigned long long>(m.exchanges()), 1e3 * collect_sum / std::max<double>(1.0, static_cast<double>(seen)),
              1e3 * collect_max, m.best().cost);
  ags.clear();
  swaps.clear();
  std::filesystem::remove_all(dir);
  return 0;
}
