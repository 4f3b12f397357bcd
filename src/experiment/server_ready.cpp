#include "gaitswarm/experiment/server_ready.hpp"

#include <sys/wait.h>

#include <stdexcept>
#include <thread>

#include "gaitswarm/simspark/connection.hpp"
#include "gaitswarm/simspark/server_check.hpp"

namespace gaitswarm::experiment {

void wait_training_server(const std::string& name, pid_t pid, int agent_port, std::chrono::seconds timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  simspark::ConnectionOptions o;
  o.port = static_cast<std::uint16_t>(agent_port);
  o.read_timeout = std::chrono::milliseconds(5000);  // rcssserver3d builds the robot first
  // Team "gaitswarm" like the training agent: a second team name would take the left side and
  // put the agents on the right.
  std::string last;
  while (Clock::now() < deadline) {
    int status = 0;
    if (pid > 0 && ::waitpid(pid, &status, WNOHANG) == pid)
      throw std::runtime_error(name + " exited during start-up (" + last + ")");
    simspark::Connection c(o);
    if (const auto ec = c.connect(); !ec) {
      simspark::ServerCheckResult r;
      const auto cec = simspark::check_training_server(c, r);
      c.disconnect();
      if (cec == simspark::Errc::not_training_profile) throw std::runtime_error(name + ": " + r.problem);
      if (!cec) return;
      last = c.last_error();
    } else {
      last = c.last_error();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the server is still starting
  }
  throw std::runtime_error(name + " did not accept a NAO on port " + std::to_string(agent_port) + " within " +
                           std::to_string(timeout.count()) + " s (" + last + ")");
}

}  // namespace gaitswarm::experiment
