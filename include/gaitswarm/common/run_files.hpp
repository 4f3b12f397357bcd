#pragma once
/// Small, crash-safe file helpers for checkpoints and journals of the daemons.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gaitswarm {

/// Writes `content` to `file` atomically: temp file in the same directory, then rename.
/// A reader (or a restarted process after kill -9) sees the old or the new content, never a
/// torn one. No fsync: power loss is outside the guarantee. Throws std::runtime_error.
void atomic_write_file(const std::filesystem::path& file, const std::string& content);

/// Reads a whole file; throws std::runtime_error if it cannot be opened.
std::string read_file(const std::filesystem::path& file);

/// An append-only journal of JSON lines, one write() per line, so a line that was appended
/// survives kill -9 of the process (not power loss).
class Journal {
 public:
  /// Opens (creates) `file` for appending. Throws std::runtime_error.
  explicit Journal(const std::filesystem::path& file);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  void append(const nlohmann::json& line);

  /// All complete lines of a journal (a torn last line from a crash is skipped); empty if the
  /// file does not exist.
  static std::vector<nlohmann::json> read(const std::filesystem::path& file);

 private:
  int fd_ = -1;
};

}  // namespace gaitswarm
