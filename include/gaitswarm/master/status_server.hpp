#pragma once
/// The master's status page for trainings on remote machines: a small read-only HTTP/1.1 server
/// (Boost.Beast over the master's io_context).
///
///   GET /             an HTML page that polls /status.json every 2 s and draws the groups table
///                     and the best-so-far curve (no external scripts: works on a closed network)
///   GET /status.json  the master's status (Master::status(): groups, agents, evaluations, best
///                     fitness, rate, ETA, curve)
///
/// Anything else is answered 404 (unknown path), 405 (not GET/HEAD) or 400 (not HTTP), and the
/// connection is closed; a request header over 8 KiB, a body, or a client slower than 10 s is
/// dropped; at most 32 connections at once. The page shows no secrets (no token, no config
/// paths), so it needs no authentication; bind it to 127.0.0.1 (the default) and use an SSH
/// tunnel, or to a LAN address behind the cluster's firewall (docs/cluster.md).

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "gaitswarm/net/asio.hpp"

namespace gaitswarm::net {
namespace asio = boost::asio;
using tcp = asio::ip::tcp;
}  // namespace gaitswarm::net

namespace gaitswarm::master {

class StatusServer {
 public:
  using Provider = std::function<nlohmann::json()>;

  /// Binds `listen` (port 0 = any) and starts accepting. Throws std::system_error when the
  /// address cannot be bound.
  StatusServer(net::asio::any_io_executor executor, const net::tcp::endpoint& listen, Provider provider);
  ~StatusServer();
  StatusServer(const StatusServer&) = delete;
  StatusServer& operator=(const StatusServer&) = delete;

  std::uint16_t port() const;
  /// Stops accepting; connections in flight finish on their own deadline.
  void close();

  /// The HTML page served at "/" (exposed for tests).
  static const std::string& page();

  struct State;  ///< implementation (status_server.cpp)

 private:
  std::shared_ptr<State> state_;
};

}  // namespace gaitswarm::master
