#pragma once
// Test support shared by the integration tests that start child processes and render pages in
// headless Chromium (report page, master status page). Running the child processes:
// process.hpp.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace gaitswarm::test {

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
