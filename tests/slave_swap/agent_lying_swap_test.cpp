// A real agent_client::Agent as the client of a lying swap: a fake swap server (a real
// net::Listener/Session with the run's token) sends it pools and resumed states of the wrong
// dimension, outside the box, of the wrong size or of an unexpected type. The agent must refuse
// each (drop the session with a log line naming the problem), reconnect, and keep evaluating
// correctly for an honest swap.
#include <gtest/gtest.h>

#include <condition_variable>
#include <deque>

#include "common/cluster.hpp"
#include "gaitswarm/pso/particle.hpp"

namespace gaitswarm::test {
namespace {

using nlohmann::json;

/// The fake swap: accepts agents, records what they send and when they leave.
class FakeSwap {
 public:
  FakeSwap() : work_(net::asio::make_work_guard(io_)) {
    listener_ = std::make_unique<net::Listener>(
        io_.get_executor(), net::tcp::endpoint(net::asio::ip::make_address("127.0.0.1"), 0), cluster_token(),
        "run-fake", fast_session(), [this](std::shared_ptr<net::Session> s) {
          std::weak_ptr<net::Session> weak = s;
          s->start(
              [this, weak] {
                std::lock_guard lock(m_);
                session_ = weak.lock();
                ++sessions_;
                cv_.notify_all();
              },
              [this](const net::Envelope& e) {
                std::lock_guard lock(m_);
                received_.push_back(e);
                cv_.notify_all();
                return std::error_code{};
              },
              [this](std::error_code, const std::string&) {
                std::lock_guard lock(m_);
                ++closed_;
                cv_.notify_all();
              });
          accepted_.push_back(std::move(s));
        });
    port_ = listener_->local_endpoint().port();
    thread_ = std::thread([this] { io_.run(); });
  }
  ~FakeSwap() {
    std::promise<void> done;
    net::asio::post(io_, [this, &done] {
      if (agent_) agent_->stop();
      listener_->close();
      for (auto& s : accepted_) s->close();
      done.set_value();
    });
    done.get_future().wait_for(10s);
    work_.reset();
    io_.stop();
    thread_.join();
    agent_.reset();
  }

  void start_agent() {
    net::asio::post(io_, [this] {
      agent_client::AgentOptions o;
      o.swap_port = port_;
      o.session = fast_session();
      o.retry_s = 10;
      agent_ = std::make_unique<agent_client::Agent>(io_, o, cluster_token());
      agent_->start([](int) {});
    });
  }

  /// Waits for the agent's `n`-th authenticated session.
  bool wait_session(int n) {
    std::unique_lock lock(m_);
    return cv_.wait_for(lock, 10s, [&] { return sessions_ >= n; });
  }
  bool wait_closed(int n) {
    std::unique_lock lock(m_);
    return cv_.wait_for(lock, 5s, [&] { return closed_ >= n; });
  }
  std::optional<net::Report> next_report() {
    std::unique_lock lock(m_);
    if (!cv_.wait_for(lock, 10s, [&] { return !received_.empty(); })) return std::nullopt;
    net::Envelope e = received_.front();
    received_.pop_front();
    net::Report r;
    if (net::decode(e, r)) return std::nullopt;
    return r;
  }
  void send(net::Envelope e) {
    net::asio::post(io_, [this, e = std::move(e)] {
      std::lock_guard lock(m_);
      if (session_) session_->send_envelope(e);
    });
  }
  template <class M>
  void send(const M& m) {
    send(net::make_envelope("run-fake", m));
  }

 private:
  net::asio::io_context io_;
  net::asio::executor_work_guard<net::asio::io_context::executor_type> work_;
  std::unique_ptr<net::Listener> listener_;
  std::vector<std::shared_ptr<net::Session>> accepted_;
  std::uint16_t port_ = 0;
  std::thread thread_;
  std::mutex m_;
  std::condition_variable cv_;
  std::shared_ptr<net::Session> session_;
  int sessions_ = 0, closed_ = 0;
  std::deque<net::Envelope> received_;
  std::unique_ptr<agent_client::Agent> agent_;
};

net::Params params_for(const json& config, const json& state) {
  net::Params p;
  p.config = config;
  p.group = 0;
  p.particle = 1;
  p.seed = 99;
  p.state = state;
  return p;
}

net::Pool pool_of(std::uint64_t iteration, std::vector<std::vector<double>> positions) {
  net::Pool p;
  p.iteration = iteration;
  double cost = 10.0;
  for (auto& x : positions) p.members.push_back({std::move(x), cost++, 0});
  return p;
}

TEST(AgentLyingSwap, RefusesBadPoolsAndStatesAndKeepsWorkingForAnHonestSwap) {
  LogCapture log({"agent"});
  const json config = sphere_config(1, 2, 2, 40, 4);
  FakeSwap swap;
  swap.start_agent();
  ASSERT_TRUE(swap.wait_session(1));
  swap.send(params_for(config, nullptr));
  auto first = swap.next_report();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->iteration, 0U);
  EXPECT_EQ(first->particle, 1);
  ASSERT_EQ(first->position.size(), 4U);
  const json state = first->state;
  const std::vector<double> in = {1.0, 2.0, 3.0, 4.0};

  struct Lie {
    std::string what;
    std::function<void()> send;
    std::string phrase;
  };
  const std::vector<Lie> lies = {
      {"pool members of the wrong dimension", [&] { swap.send(pool_of(1, {{1.0, 2.0}, {3.0, 4.0}})); },
       "pool of iteration 1 refused: member 0 has 2 values, the search space 4"},
      {"a pool member outside the box", [&] { swap.send(pool_of(1, {in, {1.0, 2.0, 3.0, 1e5}})); },
       "pool of iteration 1 refused: member 1 is outside the search box"},
      {"a pool of the wrong size", [&] { swap.send(pool_of(1, {in})); }, "1 members, the group has 2"},
      {"a resumed state of the wrong dimension",
       [&] {
         json s = state;
         s["position"] = {1.0, 2.0};
         s["velocity"] = {0.0, 0.0};
         s["pbest"] = {1.0, 2.0};
         s["exemplars"] = {1, 1};
         swap.send(params_for(config, s));
       },
       "particle state from the swap refused: it has 2 dimensions, the search space 4"},
      {"a resumed state with a pbest outside the box",
       [&] {
         json s = state;
         s["pbest"] = {1.0, 2.0, 3.0, -1e4};
         s["pbest_cost"] = -1.0;
         swap.send(params_for(config, s));
       },
       "its pbest is outside the search box"},
      {"a message a swap never sends", [&] { swap.send(net::Lbest{1, 0, {in, 1.0, 0}, 2}); },
       "unexpected \"lbest\" from the swap"},
      {"parameters of a slot outside the group",
       [&] {
         auto p = params_for(config, nullptr);
         p.particle = 5;
         swap.send(p);
       },
       "params with particle 5 outside the group"},
  };
  int sessions = 1, closed = 0;
  for (const auto& lie : lies) {
    SCOPED_TRACE(lie.what);
    lie.send();
    ASSERT_TRUE(swap.wait_closed(++closed)) << lie.what << "\n" << log.all();
    EXPECT_TRUE(log.wait_for(lie.phrase)) << log.all();
    ASSERT_TRUE(swap.wait_session(++sessions)) << "the agent did not reconnect";
    swap.send(params_for(config, state));  // resume: the agent has its particle again
  }
  // The honest swap: a good pool of iteration 1 gets a good report of iteration 1.
  swap.send(pool_of(1, {in, {-1.0, -2.0, -3.0, -4.0}}));
  auto r = swap.next_report();
  ASSERT_TRUE(r) << log.all();
  EXPECT_EQ(r->iteration, 1U);
  EXPECT_EQ(r->particle, 1);
  EXPECT_EQ(r->position.size(), 4U);
  EXPECT_TRUE(std::isfinite(r->cost));
  EXPECT_TRUE(agent_client::describe_problem(problem::parse_train_config(config, "config"))->box.contains(
      r->state.get<pso::Particle>().pbest));
}

}  // namespace
}  // namespace gaitswarm::test
