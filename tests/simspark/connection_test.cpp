// Connection / TrainerConnection against a test server replaying rcssserver3d traces.
#include "gaitswarm/simspark/connection.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <numbers>

#include "simspark/fixtures.hpp"
#include "simspark/test_server.hpp"

namespace gaitswarm::simspark {
namespace {

namespace fx = testing;
using std::chrono::milliseconds;

// Server side of the recorded sync-mode session: scene, (syn) pokes until the first frame, then
// one recorded frame per reply; every reply must equal the recorded "sent" bytes.
void replay_sync(fx::TestServer& srv, const std::vector<fx::TraceRecord>& recs, std::atomic<int>* pokes) {
  auto peer = srv.accept();
  if (!peer) return srv.fail("no client");
  srv.expect_eq(peer->read(), "(scene rsg/agent/nao/nao.rsg)", "scene");
  // Like rcssserver3d, the first frame only comes after a (syn) of the built robot: wait for 3.
  for (int i = 0; i < 3; ++i) {
    srv.expect_eq(peer->read(), "(syn)", "poke");
    if (pokes) ++*pokes;
  }
  std::size_t i = 1;  // recs[0] is the connect record (cycle -1)
  peer->write(*recs[i].recv);
  for (; i < recs.size(); ++i) {
    if (!recs[i].sent) break;
    auto m = peer->read();
    while (recs[i].cycle == 0 && m && *m == "(syn)") m = peer->read();  // late pokes
    srv.expect_eq(m, *recs[i].sent, "reply to cycle " + std::to_string(recs[i].cycle));
    if (!m || *m != *recs[i].sent) return;
    if (i + 1 < recs.size() && recs[i + 1].recv) peer->write(*recs[i + 1].recv);
  }
  peer->close();
}

TEST(Connection, ReplaysRecordedSyncSessionByteExact) {
  const auto recs = fx::named_trace("squat_open");
  ASSERT_EQ(recs.front().cycle, -1);
  fx::TestServer srv;
  std::atomic<int> pokes{0};
  srv.start([&](fx::TestServer& s) { replay_sync(s, recs, &pokes); });

  ConnectionOptions o;
  o.port = srv.port();
  o.unum = 1;
  o.team_name = "ref";
  o.read_timeout = milliseconds(3000);
  Connection c(o);
  ASSERT_FALSE(c.connect()) << c.last_error();
  EXPECT_TRUE(c.connected());
  EXPECT_EQ(c.unum(), 1);
  EXPECT_EQ(c.side(), TeamSide::Left);
  EXPECT_EQ(c.frames_received(), 3u);  // frames 0, 1 and the placement frame 2
  EXPECT_EQ(c.last_perception().game.unum, 1);
  EXPECT_GE(pokes.load(), 3);

  Perception p;
  SexpDocument doc;
  AgentMessage m;
  std::size_t replied = 0;
  for (const auto& r : recs) {
    if (r.cycle < 3) continue;
    ASSERT_FALSE(c.receive(p)) << c.last_error() << " at cycle " << r.cycle;
    ASSERT_EQ(format_perception(p), *r.recv) << r.cycle;
    if (!r.sent) break;
    ASSERT_FALSE(decode_agent_message(*r.sent, m, doc));
    std::vector<AgentCommand> cmds;
    for (const auto& cmd : m.commands)
      if (!std::holds_alternative<SynCommand>(cmd)) cmds.push_back(cmd);
    ASSERT_FALSE(c.send(cmds)) << c.last_error();
    ++replied;
  }
  EXPECT_EQ(replied, recs.size() - 5);  // all but connect, cycles 0-2 and the end record
  const std::error_code closed = c.receive(p, milliseconds(2000));
  EXPECT_EQ(closed, Errc::connection_closed) << closed.message();
  c.disconnect();
  srv.join();
  EXPECT_EQ(srv.failures(), std::vector<std::string>{});
}

TEST(Connection, SilentServerTimesOutWithClearError) {
  fx::TestServer srv;
  std::atomic<int> pokes{0};
  srv.start([&](fx::TestServer& s) {
    auto peer = s.accept();
    if (!peer) return s.fail("no client");
    while (auto m = peer->read(milliseconds(1000)))
      if (*m == "(syn)") ++pokes;
  });
  ConnectionOptions o;
  o.port = srv.port();
  o.read_timeout = milliseconds(200);
  Connection c(o);
  const auto t0 = std::chrono::steady_clock::now();
  const std::error_code ec = c.connect();
  const auto took = std::chrono::steady_clock::now() - t0;
  EXPECT_EQ(ec, Errc::timeout);
  EXPECT_NE(c.last_error().find("first sense frame"), std::string::npos) << c.last_error();
  EXPECT_LT(took, milliseconds(1500));
  c.disconnect();
  srv.join();
  EXPECT_GE(pokes.load(), 5);  // (syn) re-sent about every 10 ms while waiting
}

// Connects as unum 1 of team "ref" with a beam to (-3, 0) against `srv`; checks that the connect
// consumed `frames` frames and that the server saw what it expected.
void connect_and_check(fx::TestServer& srv, std::size_t frames) {
  ConnectionOptions o;
  o.port = srv.port();
  o.unum = 1;
  o.team_name = "ref";
  o.beam = BeamCommand{-3.0, 0.0, 0.0};
  Connection c(o);
  ASSERT_FALSE(c.connect()) << c.last_error();
  EXPECT_EQ(c.frames_received(), frames);
  EXPECT_EQ(c.last_perception().game.unum, 1);
  c.disconnect();
  srv.join();
  EXPECT_EQ(srv.failures(), std::vector<std::string>{});
}

// Server side of a sync-mode connect whose first frame comes unasked (as `gaitswarm sim` sends
// it): scene, frame 0, init (no poke before it), frame 1, (syn), the placement frame 2 and the
// client's reply to it, `want_reply` (beam or bare syn).
void serve_unasked_start(fx::TestServer& s, fx::Peer& peer, const std::vector<fx::TraceRecord>& recs,
                         const std::string& want_reply) {
  s.expect_eq(peer.read(), "(scene rsg/agent/nao/nao.rsg)", "scene");
  peer.write(*recs[1].recv);
  s.expect_eq(peer.read(), "(init (unum 1)(teamname ref))(syn)", "init, no poke before it");
  peer.write(*recs[2].recv);
  s.expect_eq(peer.read(), "(syn)", "reply to frame 1");
  peer.write(*recs[3].recv);
  s.expect_eq(peer.read(), want_reply, "reply to the placement frame");
}

// Like `gaitswarm sim`: the first frame comes unasked. The client must not poke before it waits
// (a poke crossing that frame would be taken as the reply to it), so the first thing after the
// scene is the init.
TEST(Connection, FirstFrameThatComesUnaskedIsAnsweredWithoutPokes) {
  const auto recs = fx::named_trace("stand_idle");
  fx::TestServer srv;
  srv.start([&](fx::TestServer& s) {
    auto peer = s.accept();
    if (!peer) return s.fail("no client");
    serve_unasked_start(s, *peer, recs, "(beam -3 0 0)(syn)");
    peer->close();
  });
  connect_and_check(srv, 3);
}

// A server that needs a poke for the first frame and takes a second, crossing poke as the reply
// to it sends two frames. The client reads both before the init, so its replies answer the newest
// frame from then on (no frame stays queued for the session).
TEST(Connection, FrameMadeByACrossingPokeIsReadBeforeTheInit) {
  const auto recs = fx::named_trace("stand_idle");
  fx::TestServer srv;
  srv.start([&](fx::TestServer& s) {
    auto peer = s.accept();
    if (!peer) return s.fail("no client");
    s.expect_eq(peer->read(), "(scene rsg/agent/nao/nao.rsg)", "scene");
    s.expect_eq(peer->read(), "(syn)", "poke");
    peer->write(*recs[1].recv);
    peer->write(*recs[2].recv);  // the frame the crossing poke made
    auto m = peer->read();
    while (m && *m == "(syn)") m = peer->read();  // pokes that crossed the first frame
    s.expect_eq(m, "(init (unum 1)(teamname ref))(syn)", "init");
    peer->write(*recs[3].recv);
    s.expect_eq(peer->read(), "(beam -3 0 0)(syn)", "beam in reply to the placement frame");
    peer->close();
  });
  connect_and_check(srv, 3);
}

TEST(Connection, InitWithoutUniformIsRejected) {
  const auto frames = fx::messages("after_init.txt");
  fx::TestServer srv;
  srv.start([&](fx::TestServer& s) {
    auto peer = s.accept();
    if (!peer) return s.fail("no client");
    peer->read();                 // scene
    peer->read();                 // poke
    peer->write(frames.at(0));    // never a GS with unum
    while (auto m = peer->read(milliseconds(1000))) peer->write(frames.at(0));
  });
  ConnectionOptions o;
  o.port = srv.port();
  o.placement_frames = 3;
  Connection c(o);
  EXPECT_EQ(c.connect(), Errc::init_rejected);
  EXPECT_NE(c.last_error().find("teamname gaitswarm"), std::string::npos) << c.last_error();
  c.disconnect();
  srv.join();
}

// A frame that cannot be decoded (here a joint angle the server printed as nan) is skipped: the
// server gets a bare (syn) for it, the caller the next frame. More than max_bad_frames in a row is
// an error that says so.
TEST(Connection, UndecodableFramesAreSkippedUpToALimit) {
  const auto recs = fx::named_trace("stand_idle");
  std::string bad = *recs[5].recv;
  const std::size_t hj = bad.find("(ax ", bad.find("(n hj1)"));
  ASSERT_NE(hj, std::string::npos);
  bad.replace(hj, bad.find(')', hj) - hj, "(ax nan");
  fx::TestServer srv;
  srv.start([&](fx::TestServer& s) {
    auto peer = s.accept();
    if (!peer) return s.fail("no client");
    serve_unasked_start(s, *peer, recs, "(syn)");
    for (int k = 0; k < 2; ++k) {  // two bad frames, each answered with a bare (syn)
      peer->write(bad);
      s.expect_eq(peer->read(), "(syn)", "reply to a skipped frame");
    }
    peer->write(*recs[6].recv);
    s.expect_eq(peer->read(), "(he1 0.5)(syn)", "the caller's reply to the good frame");
    for (int k = 0; k < 4; ++k) {
      peer->write(bad);
      if (k < 3) s.expect_eq(peer->read(), "(syn)", "reply to a skipped frame");
    }
    peer->read(milliseconds(500));
    peer->close();
  });
  ConnectionOptions o;
  o.port = srv.port();
  o.unum = 1;
  o.team_name = "ref";
  o.max_bad_frames = 3;
  Connection c(o);
  ASSERT_FALSE(c.connect()) << c.last_error();
  Perception p;
  ASSERT_FALSE(c.receive(p)) << c.last_error();
  EXPECT_EQ(format_perception(p), *recs[6].recv);
  EXPECT_EQ(c.frames_skipped(), 2u);
  const AgentCommand he1 = JointVelocityCommand{nao::Joint::HeadYaw, 0.5};
  ASSERT_FALSE(c.send(std::span(&he1, 1))) << c.last_error();
  const std::error_code ec = c.receive(p);
  EXPECT_EQ(ec, Errc::bad_number) << ec.message();
  EXPECT_NE(c.last_error().find("4 sense frame(s) in a row could not be decoded"), std::string::npos)
      << c.last_error();
  EXPECT_EQ(c.frames_skipped(), 6u);
  c.disconnect();
  srv.join();
  EXPECT_EQ(srv.failures(), std::vector<std::string>{});
}

// Serves frames 0..2 of a recorded session in real-time mode (no (syn) expected) and checks the
// beam sent in reply to the placement frame.
void serve_realtime_start(fx::TestServer& s, fx::Peer& peer, const std::vector<fx::TraceRecord>& recs,
                          const std::string& want_beam) {
  s.expect_eq(peer.read(), "(scene rsg/agent/nao/nao.rsg)", "scene");
  peer.write(*recs[1].recv);
  s.expect_eq(peer.read(), "(init (unum 1)(teamname ref))", "init");
  peer.write(*recs[2].recv);
  peer.write(*recs[3].recv);
  s.expect_eq(peer.read(), want_beam, "beam");
  peer.close();
}

TEST(Connection, RealTimeModeWithBeamAndReconnect) {
  const auto recs = fx::named_trace("stand_idle");
  fx::TestServer srv;
  std::atomic<int> accepted{0};
  srv.start([&](fx::TestServer& s) {
    auto first = s.accept();  // first attempt: dropped at once
    if (!first) return s.fail("no first client");
    ++accepted;
    first->close();
    auto second = s.accept();
    if (!second) return s.fail("no second client");
    ++accepted;
    serve_realtime_start(s, *second, recs, "(beam -3 0.5 90)");
  });
  ConnectionOptions o;
  o.port = srv.port();
  o.unum = 1;
  o.team_name = "ref";
  o.sync_mode = false;
  o.beam = BeamCommand{-3.0, 0.5, std::numbers::pi / 2};
  o.reconnect.attempts = 2;
  o.reconnect.initial_backoff = milliseconds(10);
  Connection c(o);
  ASSERT_FALSE(c.connect()) << c.last_error();
  EXPECT_EQ(c.unum(), 1);
  c.disconnect();
  EXPECT_FALSE(c.connected());
  srv.join();
  EXPECT_EQ(accepted.load(), 2);
  EXPECT_EQ(srv.failures(), std::vector<std::string>{});
}

TEST(Connection, RefusedConnectionReportsTheAddress) {
  std::uint16_t port = 0;
  {
    fx::TestServer probe;  // take a free port, then close it
    port = probe.port();
  }
  ConnectionOptions o;
  o.port = port;
  o.reconnect.attempts = 1;
  o.reconnect.initial_backoff = milliseconds(5);
  Connection c(o);
  EXPECT_TRUE(c.connect());
  EXPECT_NE(c.last_error().find("127.0.0.1:" + std::to_string(port)), std::string::npos);
  EXPECT_FALSE(c.connected());
}

TEST(Connection, BadOptionsThrow) {
  ConnectionOptions o;
  o.robot_type = 5;
  EXPECT_THROW(Connection{o}, std::out_of_range);
  o.robot_type = 0;
  o.team_name = "a b";
  EXPECT_THROW(Connection{o}, std::invalid_argument);
  o.team_name = "ok";
  o.unum = 12;
  EXPECT_THROW(Connection{o}, std::invalid_argument);
}

TEST(TrainerConnection, SendsCommandsAndReadsMonitorFrames) {
  const std::string full = fx::read_file(fx::fixtures_dir() / "monitor" / "00_full_state.sexp");
  std::string deltas;
  for (const char* n : {"01_delta.sexp", "02_delta.sexp", "03_delta.sexp"})
    deltas += encode_frame(fx::read_file(fx::fixtures_dir() / "monitor" / n));
  std::string recorded;
  for (const auto& r : fx::named_trace("trainer_move"))
    if (r.trainer) recorded = *r.trainer;
  ASSERT_FALSE(recorded.empty());

  fx::TestServer srv;
  srv.start([&](fx::TestServer& s) {
    auto peer = s.accept();
    if (!peer) return s.fail("no client");
    peer->write_raw(encode_frame(full) + deltas);  // one write: full state and three deltas
    s.expect_eq(peer->read(), recorded, "trainer command");
    peer->close();
  });
  TrainerOptions o;
  o.port = srv.port();
  TrainerConnection t(o);
  ASSERT_FALSE(t.connect()) << t.last_error();
  std::string frame;
  ASSERT_FALSE(t.receive_frame(frame)) << t.last_error();
  SexpDocument doc;
  MonitorHeader h;
  ASSERT_FALSE(decode_monitor_header(frame, h, doc));
  EXPECT_TRUE(h.full_state);
  EXPECT_EQ(h.team_left, "ref");
  std::size_t drained = t.drain();
  while (drained < 3 && !t.receive_frame(frame, milliseconds(1000))) ++drained;
  EXPECT_EQ(drained, 3u);
  const std::vector<TrainerCommand> cmds{
      AgentMoveCommand{1, TeamWord::Left, Eigen::Vector3d(-3, 2, 0.4), std::numbers::pi / 4}};
  ASSERT_FALSE(t.send(cmds)) << t.last_error();
  EXPECT_EQ(t.receive_frame(frame, milliseconds(2000)), Errc::connection_closed);
  t.disconnect();
  srv.join();
  EXPECT_EQ(srv.failures(), std::vector<std::string>{});
}

}  // namespace
}  // namespace gaitswarm::simspark
