#pragma once
// Internal helpers shared by the SimSpark codec sources (not installed, not public API).

#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

#include "gaitswarm/nao/robot_model.hpp"
#include "gaitswarm/simspark/sexp.hpp"
#include "gaitswarm/simspark/status.hpp"

namespace gaitswarm::simspark::detail {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

/// Appends `v` with to_chars' fixed 2-decimal notation (printf "%.2f": "-0.00" for negative zero
/// and tiny negatives, exact ties to even), the server's float format. `append_fixed2` gives the
/// same bytes faster.
inline void append_fixed2_exact(std::string& out, double v) {
  char buf[400];  // fixed notation of the largest double needs 309 digits + sign + ".dd"
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  if (r.ec != std::errc{}) {
    out += "nan";
    return;
  }
  out.append(buf, r.ptr);
}

/// Appends `v` as fixed-point with 2 decimals, byte for byte as append_fixed2_exact. Sense
/// messages carry about 70 numbers per cycle and general fixed-precision formatting was a tenth of
/// the simulator's per-cycle work, so moderate magnitudes take an integer path: t = |v| * 100 is
/// within half an ulp (< 2^-20) of the exact product, so rounding t to the nearest integer is the
/// correctly rounded result except within 2^-19 of a tie, which (like large or non-finite values)
/// goes to to_chars.
inline void append_fixed2(std::string& out, double v) {
  const double a = std::fabs(v);
  const double t = a * 100.0;
  if (!(t < 4294967296.0)) {  // 2^32; also NaN
    append_fixed2_exact(out, v);
    return;
  }
  const double n = std::floor(t);
  const double f = t - n;  // exact: t < 2^32
  if (std::fabs(f - 0.5) < 0x1p-19) {
    append_fixed2_exact(out, v);
    return;
  }
  auto r = static_cast<unsigned long long>(n) + (f > 0.5 ? 1 : 0);
  char buf[24];
  char* e = buf + sizeof buf;
  char* p = e;
  *--p = static_cast<char>('0' + r % 10);
  r /= 10;
  *--p = static_cast<char>('0' + r % 10);
  r /= 10;
  *--p = '.';
  do {
    *--p = static_cast<char>('0' + r % 10);
    r /= 10;
  } while (r != 0);
  if (std::signbit(v)) *--p = '-';
  out.append(p, e);
}

inline void append_int(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

/// Joint from an HJ perceptor name ("hj1", "raj3", "llj7", ...) without string compares.
inline std::optional<nao::Joint> joint_from_hj(std::string_view n) noexcept {
  using J = nao::Joint;
  if (n.size() == 3 && n[0] == 'h' && n[1] == 'j') {
    if (n[2] == '1') return J::HeadYaw;
    if (n[2] == '2') return J::HeadPitch;
    return std::nullopt;
  }
  if (n.size() != 4 || n[2] != 'j' || (n[0] != 'l' && n[0] != 'r')) return std::nullopt;
  const int d = n[3] - '0';
  const bool left = n[0] == 'l';
  if (n[1] == 'a') {
    if (d < 1 || d > 4) return std::nullopt;
    return static_cast<J>(nao::index(left ? J::LShoulderPitch : J::RShoulderPitch) + d - 1);
  }
  if (n[1] == 'l') {
    if (d >= 1 && d <= 6)
      return static_cast<J>(nao::index(left ? J::LHipYawPitch : J::RHipYawPitch) + d - 1);
    if (d == 7) return left ? J::LToePitch : J::RToePitch;
  }
  return std::nullopt;
}

/// Joint from an effector name ("he1", "rae3", "lle7", ...).
inline std::optional<nao::Joint> joint_from_effector_name(std::string_view n) noexcept {
  if (n.size() == 3 && n[0] == 'h' && n[1] == 'e') {
    const char hj[3] = {'h', 'j', n[2]};
    return joint_from_hj(std::string_view(hj, 3));
  }
  if (n.size() != 4 || n[2] != 'e') return std::nullopt;
  const char hj[4] = {n[0], n[1], 'j', n[3]};
  return joint_from_hj(std::string_view(hj, 4));
}

/// The loop of decode_<x>_message: `text` parsed into `doc`, then `handle(pred, head)` for each
/// top-level predicate; one that is no list, has no head or that `handle` does not know (it
/// returns false) goes to out.unknown with its offset.
template <class Message, class Handle>
Status decode_each(std::string_view text, Message& out, SexpDocument& doc, Handle handle) {
  out.clear();
  if (Status s = doc.parse(text)) return s;
  for (SexpNode pred : doc) {
    const std::string_view h = pred.head();
    if (pred.is_list() && !h.empty() && handle(pred, h)) continue;
    out.unknown.push_back({std::string(h), pred.offset()});
  }
  return {};
}

/// parse_<x>_message on top of its decode_<x>_message(text, message, document): a fresh
/// document, the message or the decoder's Status.
template <class Message, class Decode>
Expected<Message> parse_with(std::string_view text, Decode decode) {
  SexpDocument doc;
  Message m;
  if (Status s = decode(text, m, doc)) return s;
  return m;
}

}  // namespace gaitswarm::simspark::detail
