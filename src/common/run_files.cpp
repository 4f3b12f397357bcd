#include "gaitswarm/common/run_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace gaitswarm {

namespace {
[[noreturn]] void sys_fail(const std::string& what, const std::filesystem::path& f) {
  throw std::runtime_error(what + " " + f.string() + ": " + std::strerror(errno));
}
void write_all(int fd, const std::string& s, const std::filesystem::path& f) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      sys_fail("write", f);
    }
    done += static_cast<std::size_t>(n);
  }
}
}  // namespace

void atomic_write_file(const std::filesystem::path& file, const std::string& content) {
  const auto tmp = file.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) sys_fail("open", tmp);
  try {
    write_all(fd, content, tmp);
  } catch (...) {
    ::close(fd);
    throw;
  }
  // No fsync: the guarantee is against a killed process (kill -9), for which the page cache is
  // enough; rename() makes the switch atomic. Power loss may lose the last checkpoint.
  if (::close(fd) != 0) sys_fail("close", tmp);
  if (::rename(tmp.c_str(), file.c_str()) != 0) sys_fail("rename", tmp);
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

Journal::Journal(const std::filesystem::path& file) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) sys_fail("open", file);
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const nlohmann::json& line) {
  const std::string s = line.dump() + "\n";
  write_all(fd_, s, "journal");  // one write() per line: complete in the page cache on return
}

std::vector<nlohmann::json> Journal::read(const std::filesystem::path& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  if (!in) return out;
  std::string line;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no trailing newline: a torn last line from a crash
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) out.push_back(std::move(j));
  }
  return out;
}

}  // namespace gaitswarm
