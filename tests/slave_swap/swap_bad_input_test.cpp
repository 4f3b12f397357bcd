// The swap daemon against hostile agents: transport junk on its agent port, and authenticated
// agents that lie in their reports (NaN/inf cost, wrong particle, future iteration, state of the
// wrong dimension, points outside the box). Each must be dropped with a log line naming the
// problem while the real agent of slot 0 waits; then a real agent takes slot 1 and the run
// finishes with every particle's history complete and a gbest that was really evaluated.
#include <gtest/gtest.h>

#include "common/cluster.hpp"
#include "gaitswarm/pso/particle.hpp"

namespace gaitswarm::test {
namespace {

using nlohmann::json;

std::string hello_frame(const std::string& run = "", int version = net::kProtocolVersion) {
  auto e = net::make_envelope(run, net::Hello{"agent", -1, net::to_hex(net::random_bytes(net::kNonceSize))});
  e.version = version;
  return net::encode_frame(net::encode_envelope(e));
}

/// A consistent particle state of slot `slot` at `position` (pbest = position).
json state_at(std::size_t slot, const std::vector<double>& position, double cost) {
  pso::Particle p;
  p.slot = slot;
  p.id = static_cast<std::int64_t>(slot);
  p.learning_probability = 0.1;
  p.position = position;
  p.velocity.assign(position.size(), 0.0);
  p.pbest = position;
  p.pbest_cost = cost;
  p.exemplars.assign(position.size(), slot);
  return p;
}

json report_body(std::uint64_t iteration, int particle, const std::vector<double>& position, double cost,
                 json state) {
  return {{"iteration", iteration}, {"particle", particle}, {"position", position}, {"cost", cost},
          {"evaluated", true},      {"metrics", json::object()}, {"eval_seconds", 0.01}, {"state", std::move(state)}};
}

std::string sealed_text(const std::string& run, const std::string& type, const json& body) {
  net::Envelope e;
  e.run = run;
  e.type = type;
  e.body = body;
  return net::encode_envelope(e);
}

class SwapBadInput : public ::testing::Test {
 protected:
  SwapBadInput() : log_({"swap", "net"}) {}
  LogCapture log_;
};

TEST_F(SwapBadInput, HostileAgentsAreDroppedAndTheRunFinishes) {
  Cluster c(sphere_config(1, 2, 2, 40, 4));
  c.start_master();
  c.start_swap(0);
  c.start_agent(0);  // the real agent of slot 0
  const std::uint16_t port = c.agent_port(0);
  const std::string run = c.run_id();
  ASSERT_TRUE(wait_until([&] { return fs::exists(c.master_dir() / "evaluations_g0.jsonl") &&
                                      fs::file_size(c.master_dir() / "evaluations_g0.jsonl") > 0; }, 10s))
      << log_.all();

  // ---- transport and handshake junk -------------------------------------------------------
  {
    HostilePeer p(port);
    p.send(std::string("\x80\x00\x00\x00", 4));  // 2 GB header
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("2147483648-byte frame")) << log_.all();
  }
  {
    HostilePeer p(port);
    p.send(std::string("\x00\x00\x00\x05{{{{{", 9));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("payload is not valid JSON")) << log_.all();
  }
  {
    HostilePeer p(port);
    p.send(hello_frame().substr(0, 30));
    p.close();
    EXPECT_TRUE(log_.wait_for("peer closed the connection")) << log_.all();
  }
  {
    HostilePeer p(port);
    p.send(hello_frame("", 0));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("protocol version 0, this build speaks 1")) << log_.all();
  }
  {
    HostilePeer p(port);
    p.send(hello_frame("run-19700101T000000Z-000000"));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("client wants run \"run-19700101T000000Z-000000\"")) << log_.all();
  }
  {
    HostilePeer p(port);
    EXPECT_FALSE(p.handshake(net::Token("a-token-of-another-run"), "agent", -1));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("does not hold the shared token")) << log_.all();
  }
  {
    HostilePeer p(port);
    p.send(hello_frame());
    EXPECT_TRUE(p.closed_by_peer(4s));  // never answers the challenge
    EXPECT_TRUE(log_.wait_for("handshake did not finish in time")) << log_.all();
  }

  // ---- authenticated agents that lie ------------------------------------------------------
  const std::vector<double> x = {1.0, -2.0, 3.0, -4.0};
  const std::vector<double> far = {1.0, -2.0, 3.0, 400.0};  // sphere box: [-100, 100]^4
  struct Lie {
    std::string what;
    std::string text;    // sealed as is; "" = the same report without a MAC
    std::string phrase;  // the swap's log line must contain it
  };
  const std::string good = sealed_text(run, "report", report_body(0, 1, x, 30.0, state_at(1, x, 30.0)));
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::vector<Lie> lies = {
      {"NaN fitness", with("\"cost\":30.0", "\"cost\":NaN"), "payload is not valid JSON"},
      {"infinite fitness", with("\"cost\":30.0", "\"cost\":-1e999"), "payload is not valid JSON"},
      {"no fitness", with("\"cost\":30.0", "\"cost\":null"), "field \"cost\" must be a number"},
      {"wrong particle index", sealed_text(run, "report", report_body(0, 0, x, 30.0, state_at(0, x, 30.0))),
       "it is for particle 0, which was not handed to it"},
      {"a future iteration", sealed_text(run, "report", report_body(5, 1, x, 30.0, state_at(1, x, 30.0))),
       "the group is at iteration 0"},
      {"a state of the wrong dimension",
       sealed_text(run, "report", report_body(0, 1, {1.0, 2.0, 3.0}, 14.0, state_at(1, {1.0, 2.0, 3.0}, 14.0))),
       "wrong dimension (search space: 4)"},
      {"a state of another slot", sealed_text(run, "report", report_body(0, 1, x, 30.0, state_at(0, x, 30.0))),
       "its state is of slot 0"},
      {"a pbest outside the box", sealed_text(run, "report", report_body(0, 1, x, 30.0, state_at(1, far, -1.0))),
       "pbest is outside the search box"},
      {"an evaluated position outside the box",
       sealed_text(run, "report", report_body(0, 1, far, -1.0, state_at(1, x, 30.0))),
       "evaluated position is outside the search box"},
      {"a state that is not a particle", sealed_text(run, "report", report_body(0, 1, x, 30.0, {{"slot", "one"}})),
       "bad particle state"},
      {"a message an agent never sends", sealed_text(run, "gbest", {{"exchange", 1}, {"source_group", 0},
                                                                    {"best", {{"position", x}, {"cost", -1.0}, {"origin", 0}}}}),
       "expected \"report\", got \"gbest\""},
      {"wrong run id after auth", with(run, "run-other"), "is not this run"},
      {"wrong version after auth", with("\"v\":1", "\"v\":7"), "protocol version 7"},
      {"an unsealed frame after auth", "", "does not verify"},
  };
  for (const auto& lie : lies) {
    SCOPED_TRACE(lie.what);
    HostilePeer p(port);
    ASSERT_TRUE(p.handshake(cluster_token(), "agent", -1));
    auto params = p.read_message();
    ASSERT_TRUE(params);
    ASSERT_EQ(params->type, "params");
    ASSERT_EQ(params->body.at("particle"), 1) << "the real agent should hold slot 0";
    if (lie.text.empty()) {
      p.send_frame(good);
    } else {
      p.send_sealed(lie.text);
    }
    EXPECT_TRUE(p.closed_by_peer()) << lie.what;
    EXPECT_TRUE(log_.wait_for(lie.phrase)) << lie.what << "\n" << log_.all();
  }
  EXPECT_EQ(c.swap_iteration(0), 0U) << "a lie completed the iteration";

  c.start_agent(0);  // the real agent of slot 1
  ASSERT_TRUE(c.wait_finished(60s)) << log_.all();
  c.expect_undisturbed_run();
}

}  // namespace
}  // namespace gaitswarm::test
