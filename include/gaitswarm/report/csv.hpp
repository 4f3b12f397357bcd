#pragma once
/// Tolerant CSV reading for run files that may still be written to (or were cut by a crash):
/// a last line without a newline is a torn write and is dropped, rows with the wrong number of
/// fields are skipped and counted. RFC 4180 quoting ("a,b", "say ""hi""") is understood.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gaitswarm::report {

/// The run directory or one of its files cannot be used (missing, not a run, malformed header,
/// invalid JSON). `gaitswarm report` turns it into exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parsed CSV file: the header and the complete rows (each with header.size() fields).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t skipped_rows = 0;  ///< rows with a field count other than the header's
  bool torn_last_line = false;   ///< the text did not end with a newline: its last line was dropped

  /// Index of column `name` in the header, or nullopt.
  [[nodiscard]] std::optional<std::size_t> column(std::string_view name) const;
};

/// Parses CSV text. The first complete record is the header; an empty text gives an empty table.
/// Never throws for malformed content (see the counters); `\r\n` line ends are accepted.
CsvTable parse_csv(std::string_view text);

/// Reads and parses `file`. Throws InputError if it cannot be opened.
CsvTable read_csv(const std::filesystem::path& file);

/// Parses a whole field as a double (decimal or scientific, "inf", "nan"); nullopt if any
/// character is left over or the field is empty.
std::optional<double> parse_number(std::string_view field);

}  // namespace gaitswarm::report
