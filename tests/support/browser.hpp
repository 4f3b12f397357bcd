#pragma once
// Test support shared by the integration tests that start child processes and render pages in
// headless Chromium (report page, master status page).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace gaitswarm::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs argv with stdout/stderr to files, in its own process group; returns the exit status,
/// or -1 after killing the group when `timeout` passes first.
inline int run(const std::vector<std::string>& argv, const std::filesystem::path& out,
               const std::filesystem::path& err, std::chrono::seconds timeout) {
  using Clock = std::chrono::steady_clock;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::unsetenv("GAITSWARM_TOKEN");
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) ::_exit(126);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    ::execvp(a[0], a.data());
    ::_exit(127);
  }
  const auto deadline = Clock::now() + timeout;
  int status = 0;
  while (Clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // no event to wait on for a child's exit
  }
  ::kill(-pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ::kill(-pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

/// Chromium for rendering: $GAITSWARM_CHROMIUM, else chromium / chromium-browser in PATH; empty
/// when there is none.
inline std::string find_chromium() {
  if (const char* env = std::getenv("GAITSWARM_CHROMIUM"); env && *env) return env;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':'))
    for (const char* name : {"chromium", "chromium-browser"})
      if (!d.empty() && ::access((std::filesystem::path(d) / name).c_str(), X_OK) == 0)
        return (std::filesystem::path(d) / name).string();
  return {};
}

/// Chromium's command line for a headless run that makes no connection of its own (closed
/// network): `--dump-dom` or `--screenshot` and the URL are added by the caller.
inline std::vector<std::string> chromium_headless(const std::string& chromium, const std::filesystem::path& profile) {
  return {chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
          "--disable-background-networking", "--disable-component-update", "--disable-sync",
          "--user-data-dir=" + profile.string()};
}

}  // namespace gaitswarm::test
