#pragma once
/// Client connections to an rcssserver3d-compatible server (real rcssserver3d or `gaitswarm sim`),
/// on Boost.Asio TCP, blocking calls with deadlines, `std::error_code` results.
///
/// API overview
///   - `Connection` (agent port 3100, one NAO):
///       connect()   TCP connect, `(scene ...)` at once; wait for the first sense frame (sync mode:
///                   re-send `(syn)` every `poke_interval` until it comes, as recorded from
///                   rcssserver3d, the first one after one interval, and read the frames that
///                   come within `poke_grace` after it, so the reply answers the newest);
///                   `(init (unum N)(teamname T))`; wait until the GS reports the assigned
///                   uniform/team (robot placed); optional `(beam x y deg)`.
///                   With `reconnect.attempts > 0` a failed attempt is retried with exponential
///                   backoff. After connect() the next call is receive().
///       receive()   next sense frame decoded into a Perception, or Errc::timeout after the
///                   read deadline, Errc::connection_closed, a decode error, or an Asio error.
///                   A frame that cannot be decoded is skipped with a warning (in sync mode
///                   answered with a bare `(syn)`, so joints keep their velocities for that cycle)
///                   and the next one is read; more than `max_bad_frames` in a row is an error.
///                   Elements dropped inside decodable frames (Perception::dropped) are counted
///                   and logged at debug level.
///       send()      effector commands of one reply; in sync mode `(syn)` is appended.
///       disconnect() closes the socket (the server removes the robot).
///   - `TrainerConnection` (monitor port 3200): sends trainer commands, reads monitor frames
///     (`receive_frame`, `wait_frame`) or discards what has arrived (`drain`).
/// Neither class is thread-safe; use one per thread.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>

#include "gaitswarm/simspark/command.hpp"
#include "gaitswarm/simspark/framing.hpp"
#include "gaitswarm/simspark/perception.hpp"
#include "gaitswarm/simspark/trainer.hpp"

namespace gaitswarm::simspark {

/// Retry policy for connect(): attempts after the first one, exponential backoff.
struct ReconnectPolicy {
  int attempts = 0;                                      ///< 0 = no retry
  std::chrono::milliseconds initial_backoff{100};
  std::chrono::milliseconds max_backoff{2000};
  double factor = 2.0;                                   ///< backoff multiplier per attempt, >= 1
};

/// Agent connection parameters.
struct ConnectionOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 3100;
  int robot_type = 0;                     ///< 0..4
  int unum = 0;                           ///< requested uniform, 0 = lowest free, 1..11
  std::string team_name = "gaitswarm";    ///< no spaces or parentheses
  bool sync_mode = true;                  ///< server runs in agent sync mode: append (syn)
  std::optional<BeamCommand> beam;        ///< beam after placement (team frame, rad)
  std::chrono::milliseconds connect_timeout{3000};
  std::chrono::milliseconds read_timeout{3000};   ///< default deadline of receive()
  std::chrono::milliseconds poke_interval{10};    ///< sync mode: (syn) re-send period before frame 1
  /// Sync mode, after pokes: how long to read further frames (made by a poke that crossed the
  /// first frame) before replying to the newest.
  std::chrono::milliseconds poke_grace{50};
  int placement_frames = 10;              ///< frames to wait for the GS uniform after init
  /// receive(): undecodable frames skipped in a row before it fails (0 = fail on the first).
  int max_bad_frames = 10;
  std::size_t max_frame_size = kDefaultMaxFrameSize;
  ReconnectPolicy reconnect;
};

/// One NAO's connection to the agent port.
class Connection {
 public:
  /// Throws std::invalid_argument for a bad robot type, unum, team name or reconnect policy.
  explicit Connection(ConnectionOptions options);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// Full connect sequence (see file comment). On success the robot has a uniform and a team.
  std::error_code connect();
  /// Next sense frame into `out` (read deadline: options.read_timeout).
  std::error_code receive(Perception& out);
  /// Next sense frame with an explicit deadline.
  std::error_code receive(Perception& out, std::chrono::milliseconds timeout);
  /// Sends `cmds` as one frame; appends (syn) in sync mode.
  std::error_code send(std::span<const AgentCommand> cmds);
  /// Sends a raw payload as one frame (nothing appended).
  std::error_code send_raw(std::string_view payload);
  /// Closes the connection (idempotent).
  void disconnect();

  bool connected() const noexcept;
  /// Uniform / side assigned by the server (after connect()).
  int unum() const noexcept { return unum_; }
  std::optional<TeamSide> side() const noexcept { return side_; }
  /// The frame in which connect() saw the placement (GS with uniform and team).
  const Perception& last_perception() const noexcept { return last_perception_; }
  /// The raw text of the last received frame (valid until the next receive()).
  std::string_view last_frame() const noexcept { return last_frame_; }
  /// Frames received since connect().
  std::uint64_t frames_received() const noexcept { return frames_; }
  /// Frames receive() skipped because they could not be decoded, since construction.
  std::uint64_t frames_skipped() const noexcept { return skipped_; }
  /// Elements dropped inside decoded frames (Perception::dropped summed), since construction.
  std::uint64_t elements_dropped() const noexcept { return dropped_; }
  /// Human-readable description of the last error (with context such as "waiting for first frame").
  const std::string& last_error() const noexcept { return last_error_; }
  const ConnectionOptions& options() const noexcept { return opt_; }

 private:
  struct Impl;
  std::error_code connect_once();
  std::error_code receive_frame_text(std::string_view frame, Perception& out);
  std::error_code fail(std::error_code ec, std::string_view context);
  ConnectionOptions opt_;
  std::unique_ptr<Impl> impl_;
  int unum_ = 0;
  std::optional<TeamSide> side_;
  std::string last_frame_;
  Perception last_perception_;
  std::uint64_t frames_ = 0;
  std::uint64_t skipped_ = 0;
  std::uint64_t dropped_ = 0;
  std::string last_error_;
};

/// Trainer connection parameters.
struct TrainerOptions {
  std::string host = "127.0.0.1";
  std::uint16_t port = 3200;
  std::chrono::milliseconds connect_timeout{3000};
  std::chrono::milliseconds read_timeout{3000};
  std::size_t max_frame_size = 16 * kDefaultMaxFrameSize;  ///< full states can be large
};

/// Connection to the monitor port.
class TrainerConnection {
 public:
  explicit TrainerConnection(TrainerOptions options);
  ~TrainerConnection();
  TrainerConnection(const TrainerConnection&) = delete;
  TrainerConnection& operator=(const TrainerConnection&) = delete;

  std::error_code connect();
  /// Sends `cmds` as one frame.
  std::error_code send(std::span<const TrainerCommand> cmds);
  std::error_code send_raw(std::string_view payload);
  /// Next monitor frame into `out` (deadline options.read_timeout), or Errc::timeout.
  std::error_code receive_frame(std::string& out);
  std::error_code receive_frame(std::string& out, std::chrono::milliseconds timeout);
  /// Discards every complete frame already received without blocking; returns how many.
  std::size_t drain();
  void disconnect();
  bool connected() const noexcept;
  const std::string& last_error() const noexcept { return last_error_; }

 private:
  struct Impl;
  TrainerOptions opt_;
  std::unique_ptr<Impl> impl_;
  std::string last_error_;
};

}  // namespace gaitswarm::simspark
