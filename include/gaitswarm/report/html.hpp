#pragma once
/// HTML text helpers. Everything that comes from a run directory (names, agents, stop reasons,
/// config text, file names) goes through `escape` before it reaches the page.

#include <string>
#include <string_view>

namespace gaitswarm::report {

/// Escapes `& < > " '` as entities, so the result is safe as element text and as a quoted
/// attribute value. Invalid UTF-8 bytes become U+FFFD and control characters other than tab,
/// newline and carriage return become '?', so a damaged file cannot break the page.
std::string escape(std::string_view text);

/// Percent-encodes one path segment of a relative URL (everything except A-Z a-z 0-9 - . _ ~).
std::string url_segment(std::string_view segment);

/// A number for display: up to 6 significant digits ("%.6g"); "inf", "-inf", "nan" as such.
std::string format_number(double v);

/// A duration in seconds as "1 h 02 min", "3 min 07 s" or "12.3 s".
std::string format_duration(double seconds);

}  // namespace gaitswarm::report
