#pragma once
/// Messages of the gaitswarm wire protocol (docs/protocol.md).
///
/// Every frame payload is one JSON envelope {"v": 1, "run": "<run id>", "type": "<type>",
/// "body": {...}} with exactly those keys. Each type has a typed body struct with to_json and a
/// strict decoder: missing or extra fields, wrong types, wrong vector lengths, out-of-range
/// integers and NaN/inf numbers are errors (Errc), never defaults.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "gaitswarm/net/errors.hpp"

namespace gaitswarm::net {

/// Version carried by every envelope; a peer with another version is dropped.
inline constexpr int kProtocolVersion = 1;

struct Envelope {
  int version = kProtocolVersion;
  std::string run;   ///< run id; "" only in a client's hello before it knows the run
  std::string type;  ///< one of the message types below
  nlohmann::json body = nlohmann::json::object();
};

/// Serialises `e` as compact JSON.
std::string encode_envelope(const Envelope& e);

/// Parses and checks a payload. `expected_run` empty accepts any run id (handshake only).
/// Returns bad_json, bad_envelope, wrong_version, wrong_run_id or unknown_type; `detail`
/// (optional) receives a human-readable explanation.
std::error_code decode_envelope(std::string_view payload, std::string_view expected_run,
                                Envelope& out, std::string* detail = nullptr);

/// True for every type string of the protocol.
bool is_known_type(std::string_view type);

// ---- handshake (unsealed frames) -------------------------------------------------------------

/// Client -> server. `role` is "swap" or "agent"; `group` is the swap's group (-1 for agents).
struct Hello {
  static constexpr std::string_view kType = "hello";
  std::string role;
  int group = -1;
  std::string nonce;  ///< hex, kNonceSize bytes
};
/// Server -> client: its nonce and its proof of the token.
struct Challenge {
  static constexpr std::string_view kType = "challenge";
  std::string nonce;  ///< hex
  std::string proof;  ///< hex HMAC
};
/// Client -> server: the client's proof.
struct AuthProof {
  static constexpr std::string_view kType = "auth";
  std::string proof;  ///< hex HMAC
};
/// Server -> client, first sealed frame: the session is authenticated.
struct Welcome {
  static constexpr std::string_view kType = "welcome";
};

// ---- session ---------------------------------------------------------------------------------

/// Either direction, sent when the connection is otherwise idle (keeps the read deadline).
struct Heartbeat {
  static constexpr std::string_view kType = "heartbeat";
};
/// Downwards: stop; the receiver finishes and exits cleanly.
struct Stop {
  static constexpr std::string_view kType = "stop";
  std::string reason;
};

// ---- PCLPSO ----------------------------------------------------------------------------------

/// Master -> swap and swap -> agent: the run parameters (Algorithm 2 line 6, Algorithm 3 line 4).
/// `config` is the run configuration object (validated by the daemons' loader); `particle` and
/// `state` are set for an agent: its slot and, on resume, the particle state to continue from.
struct Params {
  static constexpr std::string_view kType = "params";
  nlohmann::json config = nlohmann::json::object();
  int group = -1;
  int particle = -1;
  std::uint64_t seed = 0;
  nlohmann::json state = nullptr;  ///< object or null
};

/// Agent -> swap after each evaluation: the evaluated position and the whole particle state
/// after the pbest update (Algorithm 4 lines 8-10).
struct Report {
  static constexpr std::string_view kType = "report";
  std::uint64_t iteration = 0;
  int particle = 0;
  std::vector<double> position;
  /// Lower is better (pso convention). Finite when `evaluated`; otherwise the pbest's cost,
  /// which is +infinity (null on the wire) while the particle has none yet (a first
  /// evaluation given up after repeated failures).
  double cost = 0.0;
  bool evaluated = true;   ///< false: not evaluated (left the box, or failed repeatedly); cost = pbest's
  std::map<std::string, double> metrics;
  double eval_seconds = 0.0;
  nlohmann::json state = nlohmann::json::object();
};

/// One entry of a pool (LP or EP): a pbest/lbest/gbest point. An empty entry (a slot that
/// holds no evaluated point yet) is {"position": [], "cost": null}; every other entry has a
/// point and a finite cost.
struct PoolEntry {
  std::vector<double> position;
  double cost = 0.0;         ///< lower is better; +infinity (null) exactly for an empty entry
  std::int64_t origin = -1;  ///< global particle id that found it, -1 unknown
};

/// Swap -> an agent that has reported the iteration in progress: evaluate another agent's
/// particle whose report is overdue (straggler deadline, docs/training.md). The receiver steps
/// the particle exactly as its owner would (same `seed`, same pool), evaluates it, answers with
/// a `report` whose `particle` is the borrowed one, and leaves its own particle untouched.
/// `state` is the particle's last reported state and `pool` the members of pool{iteration};
/// both are empty (null, []) exactly at iteration 0, where the particle is initialised from
/// `seed` instead.
struct Takeover {
  static constexpr std::string_view kType = "takeover";
  std::uint64_t iteration = 0;
  int particle = 0;
  std::uint64_t seed = 0;
  nlohmann::json state = nullptr;  ///< object, or null at iteration 0
  std::vector<PoolEntry> pool;     ///< empty at iteration 0
};

/// Swap -> agents: the local pool for the next iteration (Algorithm 3 line 15).
struct Pool {
  static constexpr std::string_view kType = "pool";
  std::uint64_t iteration = 0;
  std::vector<PoolEntry> members;
};

/// Swap -> master every P iterations (Algorithm 3 line 11).
struct Lbest {
  static constexpr std::string_view kType = "lbest";
  std::uint64_t exchange = 0;
  int group = 0;
  PoolEntry best;
  std::uint64_t evaluations = 0;  ///< total evaluations completed by this group so far
};

/// Master -> swaps (Algorithm 2 line 11).
struct Gbest {
  static constexpr std::string_view kType = "gbest";
  std::uint64_t exchange = 0;
  int source_group = 0;
  PoolEntry best;
};

void to_json(nlohmann::json& j, const Hello& m);
void to_json(nlohmann::json& j, const Challenge& m);
void to_json(nlohmann::json& j, const AuthProof& m);
void to_json(nlohmann::json& j, const Welcome& m);
void to_json(nlohmann::json& j, const Heartbeat& m);
void to_json(nlohmann::json& j, const Stop& m);
void to_json(nlohmann::json& j, const Params& m);
void to_json(nlohmann::json& j, const Report& m);
void to_json(nlohmann::json& j, const PoolEntry& m);
void to_json(nlohmann::json& j, const Pool& m);
void to_json(nlohmann::json& j, const Lbest& m);
void to_json(nlohmann::json& j, const Gbest& m);
void to_json(nlohmann::json& j, const Takeover& m);

/// Strict body decoders; return bad_field / non_finite with `detail`.
std::error_code from_body(const nlohmann::json& b, Hello& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Challenge& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, AuthProof& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Welcome& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Heartbeat& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Stop& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Params& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Report& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, PoolEntry& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Pool& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Lbest& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Gbest& m, std::string* detail);
std::error_code from_body(const nlohmann::json& b, Takeover& m, std::string* detail);

/// Wraps a typed message into an envelope of run `run`.
template <class M>
Envelope make_envelope(std::string run, const M& m) {
  Envelope e;
  e.run = std::move(run);
  e.type = std::string(M::kType);
  to_json(e.body, m);
  return e;
}

/// Decodes `e` as M; unexpected_message if the type differs.
template <class M>
std::error_code decode(const Envelope& e, M& m, std::string* detail = nullptr) {
  if (e.type != M::kType) {
    if (detail) {
      // Appended piece by piece: GCC 12 reports a bogus -Warray-bounds for "..." + std::string.
      detail->assign("expected \"");
      detail->append(M::kType).append("\", got \"").append(e.type).append("\"");
    }
    return Errc::unexpected_message;
  }
  return from_body(e.body, m, detail);
}

}  // namespace gaitswarm::net
