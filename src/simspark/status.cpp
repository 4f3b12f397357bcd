#include "gaitswarm/simspark/status.hpp"

namespace gaitswarm::simspark {
namespace {

class Category final : public std::error_category {
 public:
  const char* name() const noexcept override { return "simspark"; }
  std::string message(int ev) const override {
    switch (static_cast<Errc>(ev)) {
      case Errc::ok: return "success";
      case Errc::frame_too_large: return "frame length above the configured maximum";
      case Errc::unbalanced_close: return "')' without matching '('";
      case Errc::unterminated_list: return "input ends inside a list";
      case Errc::too_deep: return "S-expression nesting too deep";
      case Errc::too_many_nodes: return "S-expression has too many elements";
      case Errc::bad_number: return "expected a finite number";
      case Errc::missing_field: return "required element missing";
      case Errc::bad_value: return "value not allowed";
      case Errc::bad_structure: return "unexpected element structure";
      case Errc::too_many_items: return "too many entries";
      case Errc::timeout: return "no message before the deadline";
      case Errc::connection_closed: return "connection closed by peer";
      case Errc::not_connected: return "not connected";
      case Errc::init_rejected: return "server did not assign a uniform and team";
      case Errc::not_training_profile: return "server not in the training profile";
    }
    return "unknown simspark error";
  }
};

}  // namespace

const std::error_category& error_category() noexcept {
  static const Category category;
  return category;
}

std::string Status::to_string() const {
  if (!code) return "success";
  return code.message() + " (at byte " + std::to_string(offset) + ")";
}

}  // namespace gaitswarm::simspark
