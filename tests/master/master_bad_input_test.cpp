// The master daemon against hostile peers: every kind of bad input of docs/protocol.md (garbage,
// oversized, truncated and out-of-order frames, wrong version, wrong run id, bad or missing
// auth, lying swaps) while a real run of in-process swaps and agents goes on. Each bad peer must
// be dropped with a log line naming the problem; the run must finish with the right evaluation
// count and a gbest that a real agent evaluated.
#include <gtest/gtest.h>

#include "common/cluster.hpp"

namespace gaitswarm::test {
namespace {

using nlohmann::json;

net::Envelope envelope(const std::string& run, const std::string& type, json body, int version = net::kProtocolVersion) {
  net::Envelope e;
  e.version = version;
  e.run = run;
  e.type = type;
  e.body = std::move(body);
  return e;
}

std::string hello_frame(const std::string& run = "", int version = net::kProtocolVersion) {
  auto e = net::make_envelope(run, net::Hello{"swap", 0, net::to_hex(net::random_bytes(net::kNonceSize))});
  e.version = version;
  return net::encode_frame(net::encode_envelope(e));
}

class MasterBadInput : public ::testing::Test {
 protected:
  MasterBadInput() : log_({"master", "net"}) {}
  LogCapture log_;
};

// Transport and handshake attacks from peers without a valid session, during a running run.
TEST_F(MasterBadInput, UnauthenticatedJunkIsDroppedWhileARunGoesOn) {
  // 2 groups x 2 agents, exchange every 2 iterations; 10 ms per evaluation keeps the run going
  // for a few seconds while the hostile peers come and go.
  Cluster c(sphere_config(2, 2, 2, 800, 4, 10.0));
  const std::uint16_t port = c.start_master();
  for (int g = 0; g < 2; ++g) c.start_swap(g);
  for (int g = 0; g < 2; ++g)
    for (int k = 0; k < 2; ++k) c.start_agent(g);
  ASSERT_TRUE(wait_until([&] { return c.evaluations() > 0; }, 20s)) << log_.all();
  const std::string run = c.run_id();

  {  // garbage: "GET " reads as a 1.2 GB length
    HostilePeer p(port);
    p.send("GET / HTTP/1.1\r\nHost: master\r\n\r\n");
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("frame exceeds the size cap")) << log_.all();
  }
  {  // a header announcing 2 GB
    HostilePeer p(port);
    p.send(std::string("\x80\x00\x00\x00", 4));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("2147483648-byte frame")) << log_.all();
  }
  {  // random bytes with a small length: not JSON
    HostilePeer p(port);
    p.send(std::string("\x00\x00\x00\x08\xff\xfe\x01\x02garbage!", 12));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("payload is not valid JSON")) << log_.all();
  }
  {  // a frame cut off mid-way, then the socket closed
    HostilePeer p(port);
    p.send(hello_frame().substr(0, 20));
    p.close();
    EXPECT_TRUE(log_.wait_for("peer closed the connection")) << log_.all();
  }
  {  // wrong protocol version
    HostilePeer p(port);
    p.send(hello_frame("", net::kProtocolVersion + 1));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("protocol version 2, this build speaks 1")) << log_.all();
  }
  {  // another run's id in the hello
    HostilePeer p(port);
    p.send(hello_frame("run-of-someone-else"));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("client wants run \"run-of-someone-else\"")) << log_.all();
  }
  {  // no token: hello, then silence (the handshake deadline drops it)
    HostilePeer p(port);
    p.send(hello_frame());
    EXPECT_TRUE(p.read_frame());  // the challenge
    EXPECT_TRUE(p.closed_by_peer(4s));
    EXPECT_TRUE(log_.wait_for("handshake did not finish in time")) << log_.all();
  }
  {  // the wrong token: its proof does not verify
    HostilePeer p(port);
    EXPECT_FALSE(p.handshake(net::Token("not-the-token-of-this-run"), "swap", 0));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("does not hold the shared token")) << log_.all();
  }
  {  // a forged HMAC in the auth message
    HostilePeer p(port);
    p.send(hello_frame());
    auto ch = p.read_frame();
    ASSERT_TRUE(ch);
    p.send_envelope(net::make_envelope(run, net::AuthProof{std::string(64, 'a')}));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("handshake authentication failed")) << log_.all();
  }
  {  // a handshake message out of order (auth before hello)
    HostilePeer p(port);
    p.send_envelope(net::make_envelope(run, net::AuthProof{std::string(64, 'b')}));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("expected \"hello\", got \"auth\"")) << log_.all();
  }
  {  // an agent where a swap belongs
    HostilePeer p(port);
    ASSERT_TRUE(p.handshake(cluster_token(), "agent", -1));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("is not a swap of this run")) << log_.all();
  }
  {  // a swap of a group the run does not have
    HostilePeer p(port);
    ASSERT_TRUE(p.handshake(cluster_token(), "swap", 7));
    EXPECT_TRUE(p.closed_by_peer());
    EXPECT_TRUE(log_.wait_for("(swap of group 7) is not a swap of this run")) << log_.all();
  }

  ASSERT_FALSE(c.wait_finished(0ms)) << "the run ended before the hostile peers were done; raise the budget";
  ASSERT_TRUE(c.wait_finished(60s)) << log_.all();
  c.expect_undisturbed_run();
  EXPECT_FALSE(log_.contains("swap of group 0 left")) << log_.all();
  EXPECT_FALSE(log_.contains("swap of group 1 left")) << log_.all();
}

// Group 1 is first joined by a series of authenticated but lying swaps, each dropped at its
// first bad message; then the real swap of group 1 joins and the run finishes undisturbed.
TEST_F(MasterBadInput, LyingSwapsAreDroppedAndTheRealGroupFinishesTheRun) {
  Cluster c(sphere_config(2, 2, 2, 80, 4));
  const std::uint16_t port = c.start_master();
  c.start_swap(0);
  for (int k = 0; k < 2; ++k) c.start_agent(0);
  const std::string run = c.run_id();

  const json in_box = {1.0, 2.0, 3.0, 4.0};
  auto lbest = [&](json position, json cost, std::uint64_t exchange = 1, int group = 1, std::uint64_t evals = 4) {
    return envelope(run, "lbest",
                    {{"exchange", exchange}, {"group", group},
                     {"best", {{"position", std::move(position)}, {"cost", std::move(cost)}, {"origin", 2}}},
                     {"evaluations", evals}});
  };
  struct Lie {
    std::string what;
    std::string text;    // sealed as is
    std::string phrase;  // the master's log line must contain it
  };
  const std::vector<Lie> lies = {
      {"NaN cost", R"({"v":1,"run":")" + run +
                       R"(","type":"lbest","body":{"exchange":1,"group":1,"best":{"position":[1,2,3,4],"cost":NaN,"origin":2},"evaluations":4}})",
       "payload is not valid JSON"},
      {"infinite cost", R"({"v":1,"run":")" + run +
                            R"(","type":"lbest","body":{"exchange":1,"group":1,"best":{"position":[1,2,3,4],"cost":1e999,"origin":2},"evaluations":4}})",
       "payload is not valid JSON"},
      {"position of the wrong length", net::encode_envelope(lbest({1.0, 2.0}, -5.0)),
       "position has 2 values, the search space 4"},
      {"position outside the box", net::encode_envelope(lbest({1.0, 2.0, 3.0, 1e6}, -5.0)),
       "position is outside the search box"},
      {"another group's lbest", net::encode_envelope(lbest(in_box, -5.0, 1, 0)), "it names group 0"},
      {"a future exchange", net::encode_envelope(lbest(in_box, -5.0, 9)), "the next exchange is 1"},
      {"more evaluations than possible", net::encode_envelope(lbest(in_box, 1.0, 1, 1, 1000000)),
       "1000000 evaluations, at most 4 are possible"},
      {"a message the master never expects", net::encode_envelope(envelope(run, "pool", {{"iteration", 0}, {"members", json::array()}})),
       "unexpected \"pool\" from the swap of group 1"},
      {"wrong run id after auth", net::encode_envelope(lbest(in_box, 1.0)).replace(
                                      net::encode_envelope(lbest(in_box, 1.0)).find(run), run.size(), "run-other"),
       "is not this run"},
      {"wrong version after auth", net::encode_envelope(envelope(run, "lbest", json::object(), 3)),
       "protocol version 3"},
      {"an unsealed frame after auth", "", "does not verify"},
      {"a handshake message after auth", net::encode_envelope(net::make_envelope(run, net::AuthProof{std::string(64, 'c')})),
       "handshake message \"auth\" after authentication"},
  };
  for (const auto& lie : lies) {
    SCOPED_TRACE(lie.what);
    HostilePeer p(port);
    ASSERT_TRUE(p.handshake(cluster_token(), "swap", 1));
    auto params = p.read_message();
    ASSERT_TRUE(params);
    EXPECT_EQ(params->type, "params");
    if (lie.text.empty()) {
      p.send_envelope(lbest(in_box, 1.0));  // no MAC
    } else {
      p.send_sealed(lie.text);
    }
    EXPECT_TRUE(p.closed_by_peer()) << lie.what;
    EXPECT_TRUE(log_.wait_for(lie.phrase)) << lie.what << "\n" << log_.all();
  }
  // The real group 0 went on meanwhile and waits for exchange 1: no lie completed it.
  EXPECT_EQ(c.exchanges(), 0U);
  c.start_swap(1);
  for (int k = 0; k < 2; ++k) c.start_agent(1);
  ASSERT_TRUE(c.wait_finished(60s)) << log_.all();
  c.expect_undisturbed_run();
  // No gbest was a lie: every exchange's gbest cost is a real (non-negative) sphere value.
  std::ifstream in(c.master_dir() / "exchanges.jsonl");
  std::string line;
  int exchanges = 0;
  while (std::getline(in, line)) {
    const auto l = json::parse(line);
    EXPECT_GE(l.at("gbest_cost").get<double>(), 0.0) << line;
    ++exchanges;
  }
  EXPECT_GE(exchanges, 10);
}

}  // namespace
}  // namespace gaitswarm::test
