// sim::Server: Boost.Asio front end of sim::Simulation (agent and monitor ports).
#include "gaitswarm/sim/server.hpp"

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange without it

// GCC 12 -Wnull-dereference false positive inside Asio's scheduler after inlining (Boost 1.74).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <boost/asio.hpp>
#pragma GCC diagnostic pop
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "gaitswarm/common/log.hpp"
#include "gaitswarm/simspark/framing.hpp"

namespace gaitswarm::sim {
namespace asio = boost::asio;
using asio::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

struct Client {
  explicit Client(tcp::socket s, std::size_t max_frame)
      : socket(std::move(s)), decoder(max_frame) {}
  tcp::socket socket;
  simspark::FrameDecoder decoder;
  std::array<char, 64 * 1024> buf{};
  std::string pending;  // unsent remainder of the last frame
  std::size_t pending_off = 0;
  AgentId agent = -1;      // -1 for monitor clients
  bool needs_full = true;  // monitor: next frame is a full state
  bool closed = false;
  bool read_after_cycle = false;  // agent: next read is started after the cycle's frames went out
  std::string peer;
};

}  // namespace

struct Server::Impl {
  Impl(Simulation& s, const ServerParams& p)
      : sim(s), params(p), agent_acceptor(io), monitor_acceptor(io), signals(io) {}

  Simulation& sim;
  ServerParams params;
  asio::io_context io;
  tcp::acceptor agent_acceptor;
  tcp::acceptor monitor_acceptor;
  asio::signal_set signals;
  std::vector<std::shared_ptr<Client>> agents;    // handlers hold a shared_ptr: closed clients
  std::vector<std::shared_ptr<Client>> monitors;  // are erased while a read may still complete
  std::atomic<bool> stopping{false};
  long cycles = 0;

  void bind(tcp::acceptor& acc, std::uint16_t port) {
    const tcp::endpoint ep(asio::ip::make_address(params.host), port);
    acc.open(ep.protocol());
    acc.set_option(tcp::acceptor::reuse_address(true));
    acc.bind(ep);
    acc.listen(asio::socket_base::max_listen_connections);
  }

  void accept(tcp::acceptor& acc, bool monitor) {
    acc.async_accept([this, &acc, monitor](boost::system::error_code ec, tcp::socket s) {
      if (ec) {
        if (ec != asio::error::operation_aborted) {
          logger("sim")->warn("accept failed: {}", ec.message());
          accept(acc, monitor);
        }
        return;
      }
      on_accept(std::move(s), monitor);
      accept(acc, monitor);
    });
  }

  void on_accept(tcp::socket s, bool monitor) {
    boost::system::error_code ec;
    s.set_option(tcp::no_delay(true), ec);
    s.non_blocking(true, ec);
    const auto remote = s.remote_endpoint(ec);
    auto& list = monitor ? monitors : agents;
    auto client = std::make_shared<Client>(std::move(s), params.max_frame);
    list.push_back(client);
    Client& c = *client;
    c.peer = ec ? "?" : remote.address().to_string() + ":" + std::to_string(remote.port());
    if (monitor) {
      sim.set_monitor_enabled(true);
      logger("sim")->info("monitor {} connected", c.peer);
    } else {
      const auto id = sim.connect_agent();
      if (!id) {
        logger("sim")->warn("agent {} refused: maximum number of agents reached", c.peer);
        close(c);
        return;
      }
      c.agent = *id;
      logger("sim")->info("agent {} connected from {}", c.agent, c.peer);
    }
    read(client);
  }

  void read(const std::shared_ptr<Client>& cp) {
    cp->socket.async_read_some(
        asio::buffer(cp->buf),
        [this, cp](boost::system::error_code ec, std::size_t n) { on_read(cp, ec, n); });
  }

  // In sync mode the reply to a cycle's frame has usually arrived by the time the cycle is done
  // (frames sent, physics stepped): read it right away, without an epoll_wait.
  void read_now(const std::shared_ptr<Client>& cp) {
    boost::system::error_code ec;
    const std::size_t n = cp->socket.read_some(asio::buffer(cp->buf), ec);
    if (ec == asio::error::would_block || ec == asio::error::try_again) return read(cp);
    on_read(cp, ec, n);
  }

  void on_read(const std::shared_ptr<Client>& cp, boost::system::error_code ec, std::size_t n) {
    Client& c = *cp;
    if (c.closed) return;
    if (ec) {
      if (ec != asio::error::eof && ec != asio::error::operation_aborted)
        logger("sim")->info("{} {}: {}", c.agent >= 0 ? "agent" : "monitor", c.peer, ec.message());
      else if (ec == asio::error::eof && c.decoder.buffered() > 0)
        logger("sim")->warn("{} {}: connection closed in the middle of a frame ({} bytes unread)",
                            c.agent >= 0 ? "agent" : "monitor", c.peer, c.decoder.buffered());
      close(c);
      return;
    }
    c.decoder.feed(std::string_view(c.buf.data(), n));
    while (auto frame = c.decoder.next_frame()) {
      if (c.agent >= 0) {
        if (!sim.on_agent_bytes(c.agent, *frame)) {
          close(c);
          return;
        }
      } else {
        sim.on_trainer_bytes(*frame);
      }
    }
    if (c.decoder.failed()) {
      logger("sim")->warn("{} {}: frame of {} bytes exceeds the {} byte cap; dropping it",
                          c.agent >= 0 ? "agent" : "monitor", c.peer, c.decoder.rejected_length(),
                          c.decoder.max_payload());
      close(c);
      return;
    }
    // Sync mode: this message completed the cycle's (syn)s, so the agent's next message can
    // only answer the frame the cycle is about to send; it is read after the cycle.
    if (c.agent >= 0 && !params.real_time && sim.ready()) {
      c.read_after_cycle = true;
      return;
    }
    read(cp);
  }

  void close(Client& c) {
    if (c.closed) return;
    c.closed = true;
    boost::system::error_code ec;
    c.socket.shutdown(tcp::socket::shutdown_both, ec);
    c.socket.close(ec);
    if (c.agent >= 0) {
      sim.disconnect_agent(c.agent);
      logger("sim")->info("agent {} disconnected", c.agent);
    }
  }

  // Non-blocking framed write; at most one unsent frame per client (slow readers lose frames).
  void send(Client& c, std::string_view payload) {
    if (c.closed) return;
    boost::system::error_code ec;
    if (c.pending_off < c.pending.size()) {
      const std::size_t n = c.socket.write_some(
          asio::buffer(c.pending.data() + c.pending_off, c.pending.size() - c.pending_off), ec);
      if (ec && ec != asio::error::would_block) return close(c);
      c.pending_off += ec ? 0 : n;
      if (c.pending_off < c.pending.size()) return;  // still backed up: drop this frame
    }
    const auto len = static_cast<std::uint32_t>(payload.size());
    const std::array<unsigned char, 4> header = {
        static_cast<unsigned char>(len >> 24), static_cast<unsigned char>(len >> 16),
        static_cast<unsigned char>(len >> 8), static_cast<unsigned char>(len)};
    const std::array<asio::const_buffer, 2> bufs = {asio::buffer(header),
                                                    asio::buffer(payload.data(), payload.size())};
    std::size_t n = c.socket.write_some(bufs, ec);
    if (ec == asio::error::would_block)
      n = 0;
    else if (ec)
      return close(c);
    const std::size_t total = header.size() + payload.size();
    if (n < total) {  // keep the remainder
      c.pending.clear();
      c.pending_off = 0;
      if (n < header.size()) {
        c.pending.append(reinterpret_cast<const char*>(header.data()) + n, header.size() - n);
        c.pending.append(payload);
      } else {
        c.pending.append(payload.substr(n - header.size()));
      }
    } else {
      c.pending.clear();
      c.pending_off = 0;
    }
  }

  void cycle() {
    sim.begin_cycle();
    for (auto& c : agents) {
      if (c->closed) continue;
      const std::string_view frame = sim.sense_frame(c->agent);
      if (!frame.empty()) send(*c, frame);
    }
    sim.end_cycle();
    ++cycles;
    if (sim.has_monitor_frame()) {
      for (auto& m : monitors) {
        if (m->closed) continue;
        if (m->needs_full) {
          send(*m, sim.monitor_full_state());
          m->needs_full = false;
        } else {
          send(*m, sim.monitor_frame());
        }
      }
    }
    // After the physics step, so that an agent on another core has had the step's time to reply.
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const auto c = agents[i];
      if (!c->read_after_cycle || c->closed) continue;
      c->read_after_cycle = false;
      read_now(c);
    }
    for (AgentId id : sim.take_dropped()) {
      for (auto& c : agents)
        if (c->agent == id) close(*c);
    }
    std::erase_if(agents, [](const auto& c) { return c->closed; });
    const auto before = monitors.size();
    std::erase_if(monitors, [](const auto& c) { return c->closed; });
    if (before != monitors.size() && monitors.empty()) sim.set_monitor_enabled(false);
    if (sim.kill_requested()) {
      logger("sim")->info("killsim received; stopping");
      stopping = true;
    }
  }
};

Server::Server(Simulation& sim, const ServerParams& params)
    : impl_(std::make_unique<Impl>(sim, params)) {
  auto& s = *impl_;
  s.bind(s.agent_acceptor, params.agent_port);
  s.bind(s.monitor_acceptor, params.monitor_port);
  if (!params.port_file.empty()) {
    // Written to a temporary name and renamed, so a reader never sees a partial file.
    const std::string tmp = params.port_file + ".tmp";
    {
      std::ofstream f(tmp);
      f << nlohmann::json{{"agent_port", agent_port()}, {"monitor_port", monitor_port()}}.dump()
        << "\n";
      if (!f) throw std::runtime_error("cannot write port file " + params.port_file);
    }
    if (std::rename(tmp.c_str(), params.port_file.c_str()) != 0)
      throw std::runtime_error("cannot write port file " + params.port_file);
  }
  logger("sim")->info("listening on {}: agents {}, monitor {}", params.host, agent_port(),
                      monitor_port());
}

Server::~Server() = default;

std::uint16_t Server::agent_port() const {
  return impl_->agent_acceptor.local_endpoint().port();
}
std::uint16_t Server::monitor_port() const {
  return impl_->monitor_acceptor.local_endpoint().port();
}

void Server::stop() {
  impl_->stopping = true;
  asio::post(impl_->io, [] {});  // wake run_one()
}

long Server::run() {
  auto& s = *impl_;
  s.accept(s.agent_acceptor, false);
  s.accept(s.monitor_acceptor, true);
  if (s.params.handle_signals) {
    s.signals.add(SIGINT);
    s.signals.add(SIGTERM);
    s.signals.async_wait([&s](boost::system::error_code ec, int sig) {
      if (!ec) {
        logger("sim")->info("signal {}; stopping", sig);
        s.stopping = true;
      }
    });
  }
  const auto step = std::chrono::microseconds(20000);
  auto next_tick = Clock::now();
  while (!s.stopping) {
    if (s.sim.ready() && (!s.params.real_time || Clock::now() >= next_tick)) {
      s.cycle();
      if (s.params.real_time) {
        next_tick += step;
        const auto now = Clock::now();
        if (next_tick < now) next_tick = now;  // behind: drop the missed time
      }
      // Sync mode: no agent can be ready again before it has read this cycle's frame, so the
      // next event is waited for below; a free-running server polls between cycles.
      if (s.sim.ready()) s.io.poll();
      continue;
    }
    // Ready but early (real time): wait for the tick or any event. Not ready (no agent yet, or a
    // (syn) missing): wait for the next event; the tick is then in the past and the cycle runs
    // as soon as the agents are ready. (run_one_until() with a past time runs nothing.)
    if (s.params.real_time && s.sim.ready())
      s.io.run_one_until(next_tick);
    else
      s.io.run_one();
  }
  boost::system::error_code ec;
  s.agent_acceptor.close(ec);
  s.monitor_acceptor.close(ec);
  for (auto& c : s.agents) s.close(*c);
  for (auto& c : s.monitors) s.close(*c);
  s.signals.cancel(ec);
  s.io.poll();
  return s.cycles;
}

}  // namespace gaitswarm::sim
