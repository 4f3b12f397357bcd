#include "gaitswarm/net/message.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <set>

#include "gaitswarm/net/auth.hpp"

namespace gaitswarm::net {

using nlohmann::json;

namespace {

constexpr std::array<std::string_view, 12> kTypes = {
    Hello::kType,     Challenge::kType, AuthProof::kType, Welcome::kType,
    Heartbeat::kType, Stop::kType,      Params::kType,    Report::kType,
    Pool::kType,      Lbest::kType,     Gbest::kType,     Takeover::kType};

/// Reads the fields of one JSON object strictly. The first error wins; finish() also reports
/// keys that were never read.
class Fields {
 public:
  Fields(const json& obj, std::string where) : obj_(obj), where_(std::move(where)) {
    if (!obj_.is_object()) fail(Errc::bad_field, "must be an object");
  }

  const json* field(std::string_view key) {
    if (err_) return nullptr;
    auto it = obj_.find(std::string(key));
    if (it == obj_.end()) {
      fail(Errc::bad_field, "missing field \"" + std::string(key) + "\"");
      return nullptr;
    }
    seen_.emplace(key);
    return &*it;
  }

  void get(std::string_view key, std::string& v, std::size_t max_len = 4096) {
    const json* j = field(key);
    if (!j) return;
    if (!j->is_string()) return bad(key, "must be a string");
    const auto& s = j->get_ref<const std::string&>();
    if (s.size() > max_len) return bad(key, "is longer than " + std::to_string(max_len));
    v = s;
  }
  void get(std::string_view key, int& v, int lo, int hi) {
    const json* j = field(key);
    if (!j) return;
    if (!j->is_number_integer()) return bad(key, "must be an integer");
    if (j->is_number_unsigned() && j->get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      return bad(key, "is out of range");
    const auto x = j->get<std::int64_t>();
    if (x < lo || x > hi)
      return bad(key, "is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    v = static_cast<int>(x);
  }
  void get(std::string_view key, bool& v) {
    const json* j = field(key);
    if (!j) return;
    if (!j->is_boolean()) return bad(key, "must be true or false");
    v = j->get<bool>();
  }
  void get(std::string_view key, std::int64_t& v, std::int64_t lo, std::int64_t hi) {
    const json* j = field(key);
    if (!j) return;
    if (!j->is_number_integer() || (j->is_number_unsigned() && j->get<std::uint64_t>() > static_cast<std::uint64_t>(hi)))
      return bad(key, "must be an integer in range");
    const auto x = j->get<std::int64_t>();
    if (x < lo || x > hi) return bad(key, "is out of range");
    v = x;
  }
  void get(std::string_view key, std::uint64_t& v) {
    const json* j = field(key);
    if (!j) return;
    // Parsed non-negative literals are unsigned; values built in memory may be signed.
    if (!j->is_number_integer() || (!j->is_number_unsigned() && j->get<std::int64_t>() < 0))
      return bad(key, "must be a non-negative integer");
    v = j->get<std::uint64_t>();
  }
  void get(std::string_view key, double& v) {
    if (const json* j = field(key)) finite_number(key, *j, "must be a number", v);
  }
  /// A cost: a finite number, or null for "no cost" (read as +infinity, the pso convention for
  /// an unevaluated point). NaN and infinite numbers stay errors; the callers decide where a
  /// null cost is allowed.
  void get_cost(std::string_view key, double& v) {
    const json* j = field(key);
    if (!j) return;
    if (j->is_null()) {
      v = std::numeric_limits<double>::infinity();
      return;
    }
    finite_number(key, *j, "must be a number or null", v);
  }
  void get(std::string_view key, std::vector<double>& v, std::size_t max_len = 4096) {
    const json* j = field(key);
    if (!j) return;
    if (!j->is_array()) return bad(key, "must be an array of numbers");
    if (j->size() > max_len) return bad(key, "has more than " + std::to_string(max_len) + " entries");
    std::vector<double> out;
    out.reserve(j->size());
    for (const auto& e : *j) {
      if (!e.is_number()) return bad(key, "must be an array of numbers");
      const double x = e.get<double>();
      if (!std::isfinite(x)) {
        fail(Errc::non_finite, "field \"" + std::string(key) + "\" holds a non-finite number");
        return;
      }
      out.push_back(x);
    }
    v = std::move(out);
  }
  void get(std::string_view key, std::map<std::string, double>& v) {
    const json* j = field(key);
    if (!j) return;
    if (!j->is_object()) return bad(key, "must be an object of numbers");
    std::map<std::string, double> out;
    for (auto it = j->begin(); it != j->end(); ++it) {
      if (!it.value().is_number()) return bad(key, "must be an object of numbers");
      const double x = it.value().get<double>();
      if (!std::isfinite(x)) {
        fail(Errc::non_finite, "field \"" + std::string(key) + "." + it.key() + "\" is not finite");
        return;
      }
      out.emplace(it.key(), x);
    }
    v = std::move(out);
  }
  /// A JSON object (or null when `nullable`), copied verbatim.
  void get_object(std::string_view key, json& v, bool nullable) {
    const json* j = field(key);
    if (!j) return;
    if (!(j->is_object() || (nullable && j->is_null())))
      return bad(key, nullable ? "must be an object or null" : "must be an object");
    v = *j;
  }
  void get_hex(std::string_view key, std::string& v, std::size_t bytes) {
    std::string s;
    get(key, s, 2 * bytes);
    if (err_) return;
    if (s.size() != 2 * bytes || !from_hex(s)) return bad(key, "must be " + std::to_string(bytes) + " hex-encoded bytes");
    v = s;
  }
  void get(std::string_view key, PoolEntry& v) {
    const json* j = field(key);
    if (!j) return;
    std::string d;
    if (auto ec = from_body(*j, v, &d)) fail(ec, "field \"" + std::string(key) + "\": " + d);
  }

  std::error_code finish(std::string* detail) {
    if (!err_) {
      for (auto it = obj_.begin(); it != obj_.end(); ++it) {
        if (!seen_.count(it.key())) {
          fail(Errc::bad_field, "unexpected field \"" + it.key() + "\"");
          break;
        }
      }
    }
    if (err_ && detail) *detail = detail_;
    return err_;
  }
  bool ok() const { return !err_; }
  void fail(std::error_code e, const std::string& what) {
    if (err_) return;
    err_ = e;
    detail_ = where_ + ": " + what;
  }

 private:
  void bad(std::string_view key, const std::string& what) {
    fail(Errc::bad_field, "field \"" + std::string(key) + "\" " + what);
  }
  void finite_number(std::string_view key, const json& j, const std::string& type_error, double& v) {
    if (!j.is_number()) return bad(key, type_error);
    const double x = j.get<double>();
    if (!std::isfinite(x)) return fail(Errc::non_finite, "field \"" + std::string(key) + "\" is not finite");
    v = x;
  }
  const json& obj_;
  std::string where_;
  std::set<std::string, std::less<>> seen_;
  std::error_code err_;
  std::string detail_;
};

constexpr int kMaxIndex = 1 << 20;

/// A cost on the wire: the number, or null when there is none (+infinity in memory).
json cost_json(double cost) { return std::isfinite(cost) ? json(cost) : json(nullptr); }

}  // namespace

bool is_known_type(std::string_view type) {
  for (auto t : kTypes)
    if (t == type) return true;
  return false;
}

std::string encode_envelope(const Envelope& e) {
  json j = {{"v", e.version}, {"run", e.run}, {"type", e.type}, {"body", e.body}};
  // Non-finite numbers would be written as null and rejected by the peer; they never reach
  // here because every typed body is built from validated values.
  return j.dump(-1, ' ', false, json::error_handler_t::strict);
}

std::error_code decode_envelope(std::string_view payload, std::string_view expected_run,
                                Envelope& out, std::string* detail) {
  json j = json::parse(payload.begin(), payload.end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    if (detail) *detail = "payload is not valid JSON";
    return Errc::bad_json;
  }
  Fields f(j, "envelope");
  int version = 0;
  f.get("v", version, 0, 1 << 30);
  Envelope e;
  f.get("run", e.run, 128);
  f.get("type", e.type, 64);
  f.get_object("body", e.body, false);
  if (auto ec = f.finish(detail)) return Errc::bad_envelope;
  e.version = version;
  if (e.version != kProtocolVersion) {
    if (detail)
      *detail = "protocol version " + std::to_string(e.version) + ", this build speaks " +
                std::to_string(kProtocolVersion);
    return Errc::wrong_version;
  }
  if (!expected_run.empty() && e.run != expected_run) {
    if (detail) *detail = "run id \"" + e.run + "\" is not this run \"" + std::string(expected_run) + "\"";
    return Errc::wrong_run_id;
  }
  if (!is_known_type(e.type)) {
    if (detail) *detail = "unknown message type \"" + e.type + "\"";
    return Errc::unknown_type;
  }
  out = std::move(e);
  return {};
}

// ---- to_json ---------------------------------------------------------------------------------

void to_json(json& j, const Hello& m) { j = {{"role", m.role}, {"group", m.group}, {"nonce", m.nonce}}; }
void to_json(json& j, const Challenge& m) { j = {{"nonce", m.nonce}, {"proof", m.proof}}; }
void to_json(json& j, const AuthProof& m) { j = {{"proof", m.proof}}; }
void to_json(json& j, const Welcome&) { j = json::object(); }
void to_json(json& j, const Heartbeat&) { j = json::object(); }
void to_json(json& j, const Stop& m) { j = {{"reason", m.reason}}; }
void to_json(json& j, const Params& m) {
  j = {{"config", m.config}, {"group", m.group}, {"particle", m.particle}, {"seed", m.seed},
       {"state", m.state}};
}
void to_json(json& j, const Report& m) {
  j = {{"iteration", m.iteration}, {"particle", m.particle}, {"position", m.position},
       {"cost", cost_json(m.cost)}, {"evaluated", m.evaluated}, {"metrics", m.metrics},   {"eval_seconds", m.eval_seconds},
       {"state", m.state}};
}
void to_json(json& j, const PoolEntry& m) {
  j = {{"position", m.position}, {"cost", cost_json(m.cost)}, {"origin", m.origin}};
}
void to_json(json& j, const Pool& m) { j = {{"iteration", m.iteration}, {"members", m.members}}; }
void to_json(json& j, const Lbest& m) {
  j = {{"exchange", m.exchange}, {"group", m.group}, {"best", m.best}, {"evaluations", m.evaluations}};
}
void to_json(json& j, const Gbest& m) {
  j = {{"exchange", m.exchange}, {"source_group", m.source_group}, {"best", m.best}};
}
void to_json(json& j, const Takeover& m) {
  j = {{"iteration", m.iteration}, {"particle", m.particle}, {"seed", m.seed}, {"state", m.state},
       {"pool", m.pool}};
}

// ---- from_body -------------------------------------------------------------------------------

std::error_code from_body(const json& b, Hello& m, std::string* detail) {
  Fields f(b, "hello");
  Hello r;
  f.get("role", r.role, 16);
  f.get("group", r.group, -1, kMaxIndex);
  f.get_hex("nonce", r.nonce, kNonceSize);
  if (f.ok() && r.role != "swap" && r.role != "agent")
    f.fail(Errc::bad_field, "field \"role\" must be \"swap\" or \"agent\"");
  if (f.ok() && (r.role == "swap") != (r.group >= 0))
    f.fail(Errc::bad_field, "field \"group\" must be >= 0 for a swap and -1 for an agent");
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}
std::error_code from_body(const json& b, Challenge& m, std::string* detail) {
  Fields f(b, "challenge");
  Challenge r;
  f.get_hex("nonce", r.nonce, kNonceSize);
  f.get_hex("proof", r.proof, kMacSize);
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}
std::error_code from_body(const json& b, AuthProof& m, std::string* detail) {
  Fields f(b, "auth");
  AuthProof r;
  f.get_hex("proof", r.proof, kMacSize);
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}
std::error_code from_body(const json& b, Welcome&, std::string* detail) {
  return Fields(b, "welcome").finish(detail);
}
std::error_code from_body(const json& b, Heartbeat&, std::string* detail) {
  return Fields(b, "heartbeat").finish(detail);
}
std::error_code from_body(const json& b, Stop& m, std::string* detail) {
  Fields f(b, "stop");
  Stop r;
  f.get("reason", r.reason, 1024);
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}
std::error_code from_body(const json& b, Params& m, std::string* detail) {
  Fields f(b, "params");
  Params r;
  f.get_object("config", r.config, false);
  f.get("group", r.group, -1, kMaxIndex);
  f.get("particle", r.particle, -1, kMaxIndex);
  f.get("seed", r.seed);
  f.get_object("state", r.state, true);
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}
std::error_code from_body(const json& b, Report& m, std::string* detail) {
  Fields f(b, "report");
  Report r;
  f.get("iteration", r.iteration);
  f.get("particle", r.particle, 0, kMaxIndex);
  f.get("position", r.position);
  f.get_cost("cost", r.cost);
  f.get("evaluated", r.evaluated);
  f.get("metrics", r.metrics);
  f.get("eval_seconds", r.eval_seconds);
  f.get_object("state", r.state, false);
  if (f.ok() && r.position.empty()) f.fail(Errc::bad_field, "field \"position\" is empty");
  // null = no cost: only a report that says "not evaluated" before the particle had any.
  if (f.ok() && r.evaluated && !std::isfinite(r.cost))
    f.fail(Errc::bad_field, "field \"cost\" must be a number in an evaluated report");
  if (f.ok() && r.eval_seconds < 0.0) f.fail(Errc::bad_field, "field \"eval_seconds\" is negative");
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}
std::error_code from_body(const json& b, PoolEntry& m, std::string* detail) {
  Fields f(b, "pool entry");
  PoolEntry r;
  f.get("position", r.position);
  f.get_cost("cost", r.cost);
  f.get("origin", r.origin, -1, std::int64_t{1} << 40);
  // An empty entry (a slot no evaluated point reached yet) is {"position": [], "cost": null};
  // every other entry has a point and a finite cost.
  if (f.ok() && r.position.empty() && std::isfinite(r.cost)) f.fail(Errc::bad_field, "field \"position\" is empty");
  if (f.ok() && !r.position.empty() && !std::isfinite(r.cost))
    f.fail(Errc::bad_field, "field \"cost\" is null but the entry has a position");
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}

namespace {

/// Reads `key` as an array of pool entries of one dimension (empty allowed when `allow_empty`).
void get_members(Fields& f, std::string_view key, std::vector<PoolEntry>& out, bool allow_empty) {
  const json* members = f.field(key);
  if (members && !members->is_array()) f.fail(Errc::bad_field, "field \"" + std::string(key) + "\" must be an array");
  if (!members || !f.ok()) return;
  if (members->size() > static_cast<std::size_t>(kMaxIndex)) {
    f.fail(Errc::bad_field, "field \"" + std::string(key) + "\" is too long");
    return;
  }
  std::size_t dim = 0;
  for (const auto& e : *members) {
    PoolEntry pe;
    std::string d;
    if (auto ec = from_body(e, pe, &d)) {
      f.fail(ec, std::string(key) + ": " + d);
      return;
    }
    // Empty entries (no point yet) have no dimension; every other one has the same.
    if (!pe.position.empty() && dim != 0 && pe.position.size() != dim) {
      f.fail(Errc::bad_field, std::string(key) + " have different dimensions");
      return;
    }
    if (dim == 0) dim = pe.position.size();
    out.push_back(std::move(pe));
  }
  if (!allow_empty && out.empty()) f.fail(Errc::bad_field, "field \"" + std::string(key) + "\" is empty");
}

}  // namespace

std::error_code from_body(const json& b, Pool& m, std::string* detail) {
  Fields f(b, "pool");
  Pool r;
  f.get("iteration", r.iteration);
  get_members(f, "members", r.members, false);
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}
std::error_code from_body(const json& b, Lbest& m, std::string* detail) {
  Fields f(b, "lbest");
  Lbest r;
  f.get("exchange", r.exchange);
  f.get("group", r.group, 0, kMaxIndex);
  f.get("best", r.best);
  f.get("evaluations", r.evaluations);
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}
std::error_code from_body(const json& b, Gbest& m, std::string* detail) {
  Fields f(b, "gbest");
  Gbest r;
  f.get("exchange", r.exchange);
  f.get("source_group", r.source_group, 0, kMaxIndex);
  f.get("best", r.best);
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}

std::error_code from_body(const json& b, Takeover& m, std::string* detail) {
  Fields f(b, "takeover");
  Takeover r;
  f.get("iteration", r.iteration);
  f.get("particle", r.particle, 0, kMaxIndex);
  f.get("seed", r.seed);
  f.get_object("state", r.state, true);
  get_members(f, "pool", r.pool, true);
  if (f.ok() && (r.iteration == 0) != r.state.is_null())
    f.fail(Errc::bad_field, "field \"state\" must be null exactly at iteration 0");
  if (f.ok() && (r.iteration == 0) != r.pool.empty())
    f.fail(Errc::bad_field, "field \"pool\" must be empty exactly at iteration 0");
  if (auto ec = f.finish(detail)) return ec;
  m = std::move(r);
  return {};
}

}  // namespace gaitswarm::net
