#include "gaitswarm/experiment/supervisor.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "gaitswarm/common/run_files.hpp"

namespace gaitswarm::experiment {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Supervisor::Supervisor(fs::path dir, std::vector<std::string> token_args, const std::atomic<int>& interrupted,
                       const fs::path& executable)
    : dir_(std::move(dir)),
      token_args_(std::move(token_args)),
      exe_(executable.empty() ? fs::read_symlink("/proc/self/exe") : executable),
      interrupted_(interrupted) {
  fs::create_directories(dir_ / "logs");
}

void Supervisor::spawn(Proc& p, bool resume) {
  std::vector<std::string> argv{p.exe.empty() ? exe_.string() : p.exe};
  argv.insert(argv.end(), p.args.begin(), p.args.end());
  if (p.daemon) {
    if (!p.listen.empty()) argv.insert(argv.end(), {"--listen", p.listen});
    if (resume) argv.emplace_back("--resume");
    argv.insert(argv.end(), token_args_.begin(), token_args_.end());
  }
  const std::string log = log_of(p).string();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::setpgid(0, 0);  // Ctrl-C reaches the supervisor only; it stops the children in order
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    std::vector<char*> cargv;
    for (auto& s : argv) cargv.push_back(s.data());
    cargv.push_back(nullptr);
    ::execvp(cargv[0], cargv.data());
    ::_exit(127);
  }
  p.pid = pid;
  p.done = false;
  write_pids();
}

void Supervisor::check_alive(Proc& p) {
  int status = 0;
  if (::waitpid(p.pid, &status, WNOHANG) == p.pid)
    throw std::runtime_error(p.name + " exited during start-up; see " + log_of(p).string());
  if (interrupted_) throw std::runtime_error("interrupted during start-up");
}

std::string Supervisor::wait_port(const fs::path& file, Proc& p, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < deadline) {
    std::ifstream in(file);
    int port = 0;
    if (in >> port && port > 0) return "127.0.0.1:" + std::to_string(port);
    check_alive(p);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling a file: no event to wait on
  }
  throw std::runtime_error(p.name + " did not report its port within " + std::to_string(timeout_s) + " s");
}

std::pair<int, int> Supervisor::wait_sim_ports(const fs::path& file, Proc& p, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < deadline) {
    try {
      const auto j = nlohmann::json::parse(read_file(file));
      return {j.at("agent_port").get<int>(), j.at("monitor_port").get<int>()};
    } catch (const std::exception&) {
      // not written yet, or partially
    }
    check_alive(p);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling a file: no event to wait on
  }
  throw std::runtime_error(p.name + " did not report its ports within " + std::to_string(timeout_s) + " s");
}

void Supervisor::write_pids() {
  nlohmann::json j = nlohmann::json::object();
  for (const auto* p : all_) j[p->name] = {{"pid", p->pid}, {"restarts", p->restarts}, {"done", p->done}};
  atomic_write_file(dir_ / "processes.json", j.dump(2) + "\n");
}

int free_tcp_port() {
  namespace asio = boost::asio;
  asio::io_context io;
  asio::ip::tcp::acceptor acc(io, asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return acc.local_endpoint().port();
}

}  // namespace gaitswarm::experiment
