#pragma once
/// Error reporting of the SimSpark codec and connection (no exceptions on the hot and network paths).
///
/// API overview
///   - `Errc`            : protocol error codes, usable as `std::error_code` (category "simspark").
///   - `Status`          : an error code plus the byte offset in the input where it was detected;
///                         default-constructed = success, `explicit operator bool` = "is an error".
///   - `Expected<T>`     : a value or a Status (a minimal C++20 stand-in for std::expected).
/// Network errors coming from Asio are passed on as the `std::error_code` Asio reports.

#include <cstddef>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <variant>

namespace gaitswarm::simspark {

/// Protocol error codes.
enum class Errc {
  ok = 0,
  frame_too_large = 1,     ///< declared frame length above the decoder's cap
  unbalanced_close = 2,    ///< ')' without a matching '('
  unterminated_list = 3,   ///< input ended inside a list
  too_deep = 4,            ///< nesting deeper than the parser's limit
  too_many_nodes = 5,      ///< more atoms/lists than the parser's limit
  bad_number = 6,          ///< an atom that should be a finite number is not
  missing_field = 7,       ///< a required sub-element is absent
  bad_value = 8,           ///< a value outside its allowed set/range (unknown joint, team word, ...)
  bad_structure = 9,       ///< an atom where a list was expected or the other way round
  too_many_items = 10,     ///< more entries than a fixed-capacity field holds
  timeout = 20,            ///< no frame arrived before the deadline
  connection_closed = 21,  ///< the peer closed the connection
  not_connected = 22,      ///< operation needs an open connection
  init_rejected = 23,      ///< the server did not assign a uniform/team after init
  not_training_profile = 24,  ///< the server lacks ground truth or sync mode (server_check.hpp)
};

/// The "simspark" error category.
const std::error_category& error_category() noexcept;
/// Makes `std::error_code` from an Errc (found by ADL).
inline std::error_code make_error_code(Errc e) noexcept {
  return {static_cast<int>(e), error_category()};
}

/// An error code plus where in the input it was found. Default = success.
struct Status {
  std::error_code code{};   ///< empty on success
  std::size_t offset = 0;   ///< byte offset into the parsed text (0 if not applicable)

  Status() = default;
  Status(Errc e, std::size_t off = 0) : code(make_error_code(e)), offset(off) {}  // NOLINT
  Status(std::error_code ec, std::size_t off = 0) : code(ec), offset(off) {}       // NOLINT
  /// True if this is an error.
  explicit operator bool() const noexcept { return static_cast<bool>(code); }
  bool ok() const noexcept { return !code; }
  /// "message (at byte N)".
  std::string to_string() const;
};

/// A value of type T or an error Status.
template <class T>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}    // NOLINT(google-explicit-constructor)
  Expected(Status error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
  bool has_value() const noexcept { return v_.index() == 0; }
  explicit operator bool() const noexcept { return has_value(); }
  /// The value; undefined behaviour-free: throws std::bad_variant_access if this holds an error.
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  /// The error; a default (success) Status if this holds a value.
  Status error() const { return has_value() ? Status{} : std::get<1>(v_); }

 private:
  std::variant<T, Status> v_;
};

}  // namespace gaitswarm::simspark

template <>
struct std::is_error_code_enum<gaitswarm::simspark::Errc> : std::true_type {};
