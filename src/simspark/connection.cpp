// Agent-port and monitor-port client connections (spec 1.3, fixtures README 2 and 6.3).
#include "gaitswarm/simspark/connection.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "gaitswarm/common/log.hpp"
#include "simspark/detail/channel.hpp"

namespace gaitswarm::simspark {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

struct Connection::Impl {
  explicit Impl(std::size_t max_frame) : channel(max_frame) {}
  detail::Channel channel;
  SexpDocument doc;
  std::string out;
};

Connection::Connection(ConnectionOptions options) : opt_(std::move(options)) {
  (void)nao::robot_type(opt_.robot_type);  // throws std::out_of_range
  if (opt_.unum < 0 || opt_.unum > 11) throw std::invalid_argument("unum must be 0..11");
  if (opt_.team_name.empty() || opt_.team_name.find_first_of(" ()\t\n\r") != std::string::npos)
    throw std::invalid_argument("team name must be non-empty without spaces or parentheses");
  if (opt_.reconnect.attempts < 0 || opt_.reconnect.factor < 1.0)
    throw std::invalid_argument("reconnect: attempts >= 0 and factor >= 1 required");
  if (opt_.placement_frames < 1) throw std::invalid_argument("placement_frames must be >= 1");
  if (opt_.max_bad_frames < 0) throw std::invalid_argument("max_bad_frames must be >= 0");
  impl_ = std::make_unique<Impl>(opt_.max_frame_size);
}

Connection::~Connection() { disconnect(); }

bool Connection::connected() const noexcept { return impl_->channel.is_open(); }

void Connection::disconnect() { impl_->channel.close(); }

std::error_code Connection::fail(std::error_code ec, std::string_view context) {
  last_error_ = std::string(context) + ": " + ec.message();
  return ec;
}

std::error_code Connection::connect() {
  auto log = logger("simspark");
  milliseconds backoff = opt_.reconnect.initial_backoff;
  std::error_code ec;
  for (int attempt = 0; attempt <= opt_.reconnect.attempts; ++attempt) {
    if (attempt > 0) {
      log->warn("connect to {}:{} failed ({}), retry {}/{} in {} ms", opt_.host, opt_.port,
                last_error_, attempt, opt_.reconnect.attempts, backoff.count());
      std::this_thread::sleep_for(backoff);  // backoff between attempts, not synchronisation
      backoff = std::min(opt_.reconnect.max_backoff,
                         milliseconds(static_cast<long long>(backoff.count() * opt_.reconnect.factor)));
    }
    ec = connect_once();
    if (!ec) return ec;
    disconnect();
  }
  return ec;
}

std::error_code Connection::connect_once() {
  auto& ch = impl_->channel;
  frames_ = 0;
  unum_ = 0;
  side_.reset();
  if (auto ec = ch.connect(opt_.host, opt_.port, opt_.connect_timeout))
    return fail(ec, "connecting to " + opt_.host + ":" + std::to_string(opt_.port));

  // 1. scene at once (sync mode: must be processed within the first ~5 cycles, spec 2.2).
  std::string msg;
  append_command(msg, SceneCommand::for_type(opt_.robot_type), opt_.robot_type);
  if (auto ec = ch.write_frame(msg, opt_.connect_timeout)) return fail(ec, "sending scene");

  // 2. First sense frame. In sync mode rcssserver3d only runs a cycle once the built robot's
  //    (syn) arrived, so re-send (syn) every poke_interval until the frame comes. The first poke
  //    waits one interval: a server that sends the first frame unasked (`gaitswarm sim`) takes a
  //    poke that crosses that frame as the reply to it and runs one more cycle, which would leave
  //    a frame queued for the whole session (two cycles of command delay instead of one).
  const auto deadline = Clock::now() + opt_.read_timeout;
  std::string_view frame;
  int pokes = 0;
  for (;;) {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return fail(make_error_code(Errc::timeout), "waiting for the first sense frame");
    const milliseconds wait = opt_.sync_mode ? std::min(left, opt_.poke_interval) : left;
    const std::error_code ec = ch.read_frame(frame, wait);
    if (!ec) break;
    if (ec != Errc::timeout) return fail(ec, "waiting for the first sense frame");
    if (opt_.sync_mode) {
      if (auto ec2 = ch.write_frame("(syn)", opt_.connect_timeout)) return fail(ec2, "poking (syn)");
      ++pokes;
    }
  }
  if (auto ec = receive_frame_text(frame, last_perception_)) return ec;
  //    A poke may still have crossed the frame: the frame it makes comes within a server cycle.
  //    Read such frames now, unanswered, so that the reply below answers the newest one.
  if (pokes > 0) {
    while (!ch.read_frame(frame, opt_.poke_grace))
      if (auto ec = receive_frame_text(frame, last_perception_)) return ec;
  }

  // 3. init, then wait until the GS reports the uniform (the robot is placed in that frame).
  msg.clear();
  append_command(msg, InitCommand{opt_.unum, opt_.team_name});
  if (opt_.sync_mode) msg += "(syn)";
  if (auto ec = ch.write_frame(msg, opt_.connect_timeout)) return fail(ec, "sending init");
  for (int i = 0; i < opt_.placement_frames && !unum_; ++i) {
    if (auto ec = receive(last_perception_)) return ec;
    if (last_perception_.game.unum && last_perception_.game.team) {
      unum_ = *last_perception_.game.unum;
      side_ = *last_perception_.game.team;
      break;
    }
    if (opt_.sync_mode) {
      if (auto ec = ch.write_frame("(syn)", opt_.connect_timeout)) return fail(ec, "sending (syn)");
    }
  }
  if (!unum_) {
    return fail(make_error_code(Errc::init_rejected),
                "init (unum " + std::to_string(opt_.unum) + ")(teamname " + opt_.team_name + ")");
  }

  // 4. Reply to the placement frame: optional beam (+ syn).
  msg.clear();
  if (opt_.beam) append_command(msg, *opt_.beam);
  if (opt_.sync_mode) msg += "(syn)";
  if (!msg.empty()) {
    if (auto ec = ch.write_frame(msg, opt_.connect_timeout)) return fail(ec, "sending beam");
  }
  logger("simspark")->debug("connected to {}:{} as unum {} ({}), type {}", opt_.host, opt_.port, unum_,
                            team_side_name(*side_), opt_.robot_type);
  return {};
}

std::error_code Connection::receive_frame_text(std::string_view frame, Perception& out) {
  last_frame_.assign(frame);
  ++frames_;
  if (Status s = decode_perception(last_frame_, out, impl_->doc))
    return fail(s.code, "decoding sense frame at byte " + std::to_string(s.offset));
  if (out.dropped > 0) {
    dropped_ += static_cast<std::uint64_t>(out.dropped);
    logger("simspark")->debug("frame {}: dropped {} unusable element(s), the first: {}", frames_,
                              out.dropped, out.first_dropped.to_string());
  }
  return {};
}

std::error_code Connection::receive(Perception& out) { return receive(out, opt_.read_timeout); }

std::error_code Connection::receive(Perception& out, milliseconds timeout) {
  for (int bad = 0;;) {
    std::string_view frame;
    if (auto ec = impl_->channel.read_frame(frame, timeout)) return fail(ec, "receiving sense frame");
    const std::error_code ec = receive_frame_text(frame, out);
    if (!ec) return ec;
    ++skipped_;
    if (++bad > opt_.max_bad_frames) {
      return fail(ec, std::to_string(bad) + " sense frame(s) in a row could not be decoded, the last: " +
                          last_error_);
    }
    logger("simspark")->warn("skipping sense frame {} ({}; {} in a row, at most {}): {:.200}", frames_,
                             last_error_, bad, opt_.max_bad_frames, last_frame_);
    //  The server waits for this frame's reply in sync mode: a bare (syn) keeps the cycle going.
    if (opt_.sync_mode) {
      if (auto wec = impl_->channel.write_frame("(syn)", timeout)) return fail(wec, "sending (syn)");
    }
  }
}

std::error_code Connection::send(std::span<const AgentCommand> cmds) {
  std::string& msg = impl_->out;
  msg.clear();
  for (const auto& c : cmds) append_command(msg, c, opt_.robot_type);
  if (opt_.sync_mode) msg += "(syn)";
  if (msg.empty()) return {};
  if (auto ec = impl_->channel.write_frame(msg, opt_.read_timeout)) return fail(ec, "sending commands");
  return {};
}

std::error_code Connection::send_raw(std::string_view payload) {
  if (auto ec = impl_->channel.write_frame(payload, opt_.read_timeout)) return fail(ec, "sending");
  return {};
}

// ---------------------------------------------------------------- TrainerConnection

struct TrainerConnection::Impl {
  explicit Impl(std::size_t max_frame) : channel(max_frame) {}
  detail::Channel channel;
  std::string out;
};

TrainerConnection::TrainerConnection(TrainerOptions options)
    : opt_(std::move(options)), impl_(std::make_unique<Impl>(opt_.max_frame_size)) {}

TrainerConnection::~TrainerConnection() { disconnect(); }

std::error_code TrainerConnection::connect() {
  if (auto ec = impl_->channel.connect(opt_.host, opt_.port, opt_.connect_timeout)) {
    last_error_ = "connecting to monitor port " + opt_.host + ":" + std::to_string(opt_.port) + ": " +
                  ec.message();
    return ec;
  }
  return {};
}

std::error_code TrainerConnection::send(std::span<const TrainerCommand> cmds) {
  impl_->out = encode_trainer_commands(cmds);
  return send_raw(impl_->out);
}

std::error_code TrainerConnection::send_raw(std::string_view payload) {
  if (auto ec = impl_->channel.write_frame(payload, opt_.read_timeout)) {
    last_error_ = "sending trainer command: " + ec.message();
    return ec;
  }
  return {};
}

std::error_code TrainerConnection::receive_frame(std::string& out) {
  return receive_frame(out, opt_.read_timeout);
}

std::error_code TrainerConnection::receive_frame(std::string& out, milliseconds timeout) {
  std::string_view frame;
  if (auto ec = impl_->channel.read_frame(frame, timeout)) {
    last_error_ = "receiving monitor frame: " + ec.message();
    return ec;
  }
  out.assign(frame);
  return {};
}

std::size_t TrainerConnection::drain() { return impl_->channel.discard_available(); }

void TrainerConnection::disconnect() { impl_->channel.close(); }

bool TrainerConnection::connected() const noexcept { return impl_->channel.is_open(); }

}  // namespace gaitswarm::simspark
