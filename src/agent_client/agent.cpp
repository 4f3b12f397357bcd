#include "gaitswarm/agent_client/agent.hpp"

#include <cmath>
#include <limits>
#include <thread>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/fitness/backend.hpp"

namespace gaitswarm::agent_client {

namespace asio = net::asio;
using Clock = std::chrono::steady_clock;

namespace {
std::vector<pso::PbestEntry> to_entries(const net::Pool& p) {
  std::vector<pso::PbestEntry> out;
  out.reserve(p.members.size());
  for (const auto& m : p.members) out.push_back({m.position, m.cost, m.origin});
  return out;
}

// What a lying or broken swap may not make the particle adopt: a pool member or a resumed
// state of the wrong dimension or outside the search box. Returns why, or nothing.
std::optional<std::string> check_pool(const std::vector<pso::PbestEntry>& pool, std::size_t k, const pso::SearchBox& box) {
  if (pool.size() != k) return std::to_string(pool.size()) + " members, the group has " + std::to_string(k);
  for (std::size_t i = 0; i < pool.size(); ++i) {
    if (pool[i].position.empty()) continue;  // a slot without an evaluated point yet (cost null)
    if (pool[i].position.size() != box.dimension())
      return "member " + std::to_string(i) + " has " + std::to_string(pool[i].position.size()) +
             " values, the search space " + std::to_string(box.dimension());
    if (!box.contains(pool[i].position)) return "member " + std::to_string(i) + " is outside the search box";
  }
  return std::nullopt;
}
std::optional<std::string> check_state(const pso::Particle& p, std::size_t slot, const pso::SearchBox& box) {
  if (p.slot != slot) return "it is the state of slot " + std::to_string(p.slot) + ", not " + std::to_string(slot);
  if (p.position.size() != box.dimension())
    return "it has " + std::to_string(p.position.size()) + " dimensions, the search space " +
           std::to_string(box.dimension());
  if (p.pbest_cost < pso::kUnevaluated && !box.contains(p.pbest)) return "its pbest is outside the search box";
  return std::nullopt;
}
/// The report of an evaluated particle (its position is the one evaluated); non-finite metrics
/// are left out.
net::Report evaluated_report(std::uint64_t iteration, int slot, const pso::Particle& p, const Evaluation& e, double seconds) {
  net::Report r;
  r.iteration = iteration;
  r.particle = slot;
  r.position = p.position;
  r.cost = e.cost;
  r.evaluated = true;
  for (auto& [k, v] : e.metrics)
    if (std::isfinite(v)) r.metrics.emplace(k, v);
  r.eval_seconds = seconds;
  r.state = p;
  return r;
}

}  // namespace

Agent::Agent(asio::io_context& io, AgentOptions options, net::Token token)
    : io_(io), opt_(std::move(options)), token_(std::move(token)), retry_(io, std::chrono::milliseconds(1000)),
      alive_(std::make_shared<bool>(true)) {
  if (!opt_.inline_evaluation) worker_ = std::make_unique<asio::thread_pool>(1);
}

Agent::~Agent() {
  *alive_ = false;
  if (worker_) worker_->join();
}

void Agent::start(std::function<void(int)> on_finished) {
  on_finished_ = std::move(on_finished);
  retry_.open_window(opt_.retry_s);
  connect();
}

void Agent::stop() { finish(0); }

void Agent::finish(int code) {
  if (finished_) return;
  finished_ = true;
  retry_.cancel();
  if (session_) session_->close_after_flush();
  session_.reset();
  if (on_finished_) on_finished_(code);
}

void Agent::connect() {
  if (finished_) return;
  auto alive = alive_;
  net::async_connect_tcp(io_.get_executor(), opt_.swap_host, opt_.swap_port,
                         [this, alive](std::error_code ec, net::tcp::socket sock) {
    if (!*alive || finished_) return;
    if (ec) return schedule_reconnect();
    auto s = net::Session::make_client(std::move(sock), token_, "agent", -1, "", opt_.session);
    session_ = s;
    s->start(
        [this, alive] {
          if (!*alive) return;
          retry_.connected();
          logger("agent")->debug("connected to swap {}:{}", opt_.swap_host, opt_.swap_port);
        },
        [this, alive](const net::Envelope& e) { return *alive ? on_message(e) : std::error_code{}; },
        [this, alive, raw = s.get()](std::error_code ec2, const std::string& detail) {
          if (!*alive || finished_) return;
          if (session_.get() == raw) session_.reset();
          logger("agent")->info("swap connection closed: {} {}", ec2.message(), detail);
          // A fresh retry window starts when an established session is lost.
          retry_.open_window(config_ ? config_->distributed.retry_s : opt_.retry_s);
          schedule_reconnect();
        });
  });
}

void Agent::schedule_reconnect() {
  if (finished_) return;
  auto alive = alive_;
  if (!retry_.schedule([this, alive] {
        if (*alive) connect();
      })) {
    logger("agent")->error("swap {}:{} unreachable, giving up", opt_.swap_host, opt_.swap_port);
    finish(1);
  }
}

std::error_code Agent::on_message(const net::Envelope& e) {
  std::string detail;
  if (e.type == net::Params::kType) {
    net::Params p;
    if (auto ec = net::decode(e, p, &detail)) return ec;
    return on_params(p);
  }
  if (e.type == net::Pool::kType) {
    net::Pool p;
    if (auto ec = net::decode(e, p, &detail)) return ec;
    return on_pool(p);
  }
  if (e.type == net::Takeover::kType) {
    net::Takeover t;
    if (auto ec = net::decode(e, t, &detail)) return ec;
    return on_takeover(t);
  }
  if (e.type == net::Stop::kType) {
    logger("agent")->info("stop from swap");
    finish(0);
    return {};
  }
  logger("agent")->error("unexpected \"{}\" from the swap; dropped", e.type);
  return net::Errc::unexpected_message;
}

std::error_code Agent::on_params(const net::Params& p) {
  try {
    if (!config_) {
      config_ = problem::parse_train_config(p.config, "params.config");
      backend_ = opt_.make_backend ? opt_.make_backend(*config_) : make_backend(*config_, opt_.sim);
    }
    if (p.particle < 0 || p.particle >= config_->agents_per_group() || p.group < 0) {
      logger("agent")->error("params with particle {} outside the group", p.particle);
      return net::Errc::bad_field;
    }
    if (pending_ && (pending_->particle != p.particle || group_ != p.group)) pending_.reset();
    group_ = p.group;
    slot_ = p.particle;
    seed_ = p.seed;
    if (p.state.is_null() && pending_ && pending_->iteration == 0) {
      send_report(*pending_);  // the swap restarted before it got our first report
    } else if (p.state.is_null()) {
      particle_ = initial_particle(slot_, seed_);
      if (!evaluating_) evaluate(0);
    } else {
      auto state = p.state.get<pso::Particle>();
      if (auto why = check_state(state, static_cast<std::size_t>(slot_), backend_->box())) {
        logger("agent")->error("particle state from the swap refused: {}; dropped", *why);
        return net::Errc::bad_field;
      }
      // The swap's state of our particle wins (a reconnect, or another agent continued it while
      // we were late): an evaluation still in flight for the old state is dropped.
      particle_ = std::move(state);
      ++epoch_;
    }
  } catch (const std::exception& ex) {
    logger("agent")->error("cannot use the run parameters: {}", ex.what());
    return net::Errc::bad_field;
  }
  return {};
}

std::error_code Agent::on_pool(const net::Pool& p) {
  if (!particle_ || !config_) return net::Errc::unexpected_message;
  if (pending_ && pending_->iteration == p.iteration) {
    send_report(*pending_);  // the swap lost it (restart): re-send, do not recompute
    return {};
  }
  if (evaluating_) {
    deferred_pool_ = p;  // run once the evaluation in flight is finished or dropped
    return {};
  }

  const auto entries = to_entries(p);
  if (auto why = check_pool(entries, static_cast<std::size_t>(config_->agents_per_group()), backend_->box())) {
    logger("agent")->error("pool of iteration {} refused: {}; dropped", p.iteration, *why);
    return net::Errc::bad_field;
  }
  try {
    pso::adopt_pool(*particle_, entries);
    const double w = pso::inertia_weight(config_->run.clpso, static_cast<std::int64_t>(p.iteration),
                                         config_->max_iterations());
    Rng rng(derive_seed(seed_, p.iteration));
    if (pso::step(*particle_, entries, backend_->box(), config_->run.clpso, w, rng)) {
      evaluate(p.iteration);
    } else {
      report_skipped(p.iteration);  // outside the search box: not evaluated (boundary rule)
    }
  } catch (const std::exception& ex) {
    logger("agent")->error("particle update failed: {}", ex.what());
    return net::Errc::bad_field;
  }
  return {};
}

pso::Particle Agent::initial_particle(int slot, std::uint64_t seed) const {
  const auto k = static_cast<std::size_t>(config_->agents_per_group());
  Rng rng(derive_seed(seed, 0));
  auto p = pso::make_particle(static_cast<std::size_t>(slot), k, backend_->box(), backend_->init_box(),
                              config_->run.clpso, rng, std::int64_t{group_} * static_cast<std::int64_t>(k) + slot);
  if (group_ == 0 && slot == 0) {
    if (auto start = backend_->start_point(); start && start->size() == p.position.size() &&
                                              backend_->box().contains(*start))
      p.position = *start;
  }
  return p;
}

std::error_code Agent::on_takeover(const net::Takeover& t) {
  if (!config_ || !backend_ || !particle_) return net::Errc::unexpected_message;
  const auto k = static_cast<std::size_t>(config_->agents_per_group());
  if (t.particle >= config_->agents_per_group() || t.particle == slot_) return net::Errc::bad_field;
  auto p = std::make_shared<pso::Particle>();
  try {
    if (t.state.is_null()) {
      *p = initial_particle(t.particle, t.seed);
    } else {
      *p = t.state.get<pso::Particle>();
      const auto entries = to_entries(net::Pool{t.iteration, t.pool});
      // The same checks as for our own particle's state and pool (a lying swap is refused).
      if (auto why = check_state(*p, static_cast<std::size_t>(t.particle), backend_->box())) {
        logger("agent")->error("takeover of particle {} refused: {}; dropped", t.particle, *why);
        return net::Errc::bad_field;
      }
      if (auto why = check_pool(entries, k, backend_->box())) {
        logger("agent")->error("takeover pool of iteration {} refused: {}; dropped", t.iteration, *why);
        return net::Errc::bad_field;
      }
      // Exactly what the owner does on pool{iteration} (on_pool): same pool, same seed.
      pso::adopt_pool(*p, entries);
      const double w = pso::inertia_weight(config_->run.clpso, static_cast<std::int64_t>(t.iteration),
                                           config_->max_iterations());
      Rng rng(derive_seed(t.seed, t.iteration));
      if (!pso::step(*p, entries, backend_->box(), config_->run.clpso, w, rng)) {
        pso::skip_evaluation(*p);
        net::Report r;
        r.iteration = t.iteration;
        r.particle = t.particle;
        r.position = p->position;
        r.cost = p->pbest_cost;
        r.evaluated = false;
        r.state = *p;
        send_report(r);
        return {};
      }
    }
  } catch (const std::exception& ex) {
    logger("agent")->error("cannot continue particle {}: {}", t.particle, ex.what());
    return net::Errc::bad_field;
  }
  logger("agent")->warn("group {}: evaluating particle {} of iteration {} for its overdue agent (own particle {})",
                        group_, t.particle, t.iteration, slot_);
  evaluate_borrowed(std::move(p), t.iteration, t.seed);
  return {};
}

Evaluation Agent::timed_evaluate(const pso::Point& x, std::uint64_t seed, double& seconds) {
  const auto t0 = Clock::now();
  Evaluation e = backend_->evaluate(x, seed);
  if (opt_.slowdown > 1.0) {
    const auto took = Clock::now() - t0;
    std::this_thread::sleep_for(std::chrono::duration_cast<Clock::duration>(took * (opt_.slowdown - 1.0)));
  }
  seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return e;
}

void Agent::evaluate_borrowed(std::shared_ptr<pso::Particle> p, std::uint64_t iteration, std::uint64_t seed) {
  auto job = [this, p, iteration, eval_seed = derive_seed(seed, iteration, 1), alive = alive_] {
    try {
      double secs = 0.0;
      Evaluation e = timed_evaluate(p->position, eval_seed, secs);
      asio::post(io_, [this, alive, p, iteration, e = std::move(e), secs]() mutable {
        if (!*alive || finished_) return;
        if (!std::isfinite(e.cost)) e.cost = std::numeric_limits<double>::max();
        pso::report_cost(*p, e.cost);
        ++evaluations_;
        send_report(evaluated_report(iteration, static_cast<int>(p->slot), *p, e, secs));
      });
    } catch (const std::exception& ex) {
      const std::string what = ex.what();
      asio::post(io_, [alive, p, what] {
        // Not retried here: the swap hands the particle on again after its deadline.
        if (*alive) logger("agent")->error("evaluation of borrowed particle {} failed: {}", p->slot, what);
      });
    }
  };
  if (worker_) {
    asio::post(*worker_, std::move(job));
  } else {
    job();
  }
}

void Agent::run_deferred_pool() {
  if (!deferred_pool_ || evaluating_ || finished_) return;
  const net::Pool p = std::move(*deferred_pool_);
  deferred_pool_.reset();
  if (pending_ && p.iteration < pending_->iteration) return;  // older than what we reported
  if (auto ec = on_pool(p)) logger("agent")->error("pool {} not usable: {}", p.iteration, ec.message());
}

void Agent::evaluate(std::uint64_t iteration) {
  evaluating_ = true;
  const pso::Point x = particle_->position;
  const std::uint64_t seed = derive_seed(seed_, iteration, 1);
  const std::uint64_t epoch = epoch_;
  auto job = [this, x, seed, iteration, epoch, alive = alive_] {
    try {
      double secs = 0.0;
      Evaluation e = timed_evaluate(x, seed, secs);
      asio::post(io_, [this, alive, iteration, epoch, x, e = std::move(e), secs]() mutable {
        if (*alive) finish_evaluation(iteration, epoch, x, std::move(e), secs);
      });
    } catch (const std::exception& ex) {
      const std::string what = ex.what();
      if (const auto* ee = dynamic_cast<const fitness::EvaluationError*>(&ex);
          ee != nullptr && ee->kind() == fitness::EpisodeErrorKind::ServerProfile) {
        // The simulator cannot train (no ground truth or no sync mode): every evaluation would
        // fail alike, so the agent stops with the reason instead of retrying.
        asio::post(io_, [this, alive, what] {
          if (!*alive) return;
          logger("agent")->error("{}; stopping (exit code {})", what, kExitServerProfile);
          finish(kExitServerProfile);
        });
        return;
      }
      asio::post(io_, [this, alive, iteration, epoch, what] {
        if (!*alive) return;
        if (epoch != epoch_) {  // the particle was replaced meanwhile: this evaluation is moot
          evaluating_ = false;
          eval_failures_ = 0;
          return run_deferred_pool();
        }
        // An evaluation that keeps failing (a reset that never takes, a simulator that stays
        // away) is given up after kMaxEvalAttempts: the particle keeps its pbest, the report
        // says "not evaluated", and the run goes on instead of waiting forever.
        constexpr int kMaxEvalAttempts = 5;
        if (++eval_failures_ >= kMaxEvalAttempts) {
          logger("agent")->error("evaluation failed {} times ({}); skipping it, the particle keeps its pbest",
                                 eval_failures_, what);
          eval_failures_ = 0;
          evaluating_ = false;
          if (!finished_ && particle_) report_skipped(iteration);
          return;
        }
        logger("agent")->error("evaluation failed ({}); retrying in 1 s", what);
        auto t = std::make_shared<asio::steady_timer>(io_, std::chrono::seconds(1));
        t->async_wait([this, alive, t, iteration, epoch](boost::system::error_code ec) {
          if (ec || !*alive || finished_) return;
          if (epoch != epoch_) {
            evaluating_ = false;
            eval_failures_ = 0;
            return run_deferred_pool();
          }
          evaluate(iteration);
        });
      });
    }
  };
  if (worker_) {
    asio::post(*worker_, std::move(job));
  } else {
    job();
  }
}

void Agent::finish_evaluation(std::uint64_t iteration, std::uint64_t epoch, const pso::Point& x, Evaluation e,
                              double seconds) {
  evaluating_ = false;
  eval_failures_ = 0;
  if (finished_ || !particle_ || epoch != epoch_ || particle_->position != x) {
    logger("agent")->info("particle {}: result of iteration {} dropped (the swap sent a newer state)", slot_, iteration);
    return run_deferred_pool();  // replaced meanwhile
  }
  if (!std::isfinite(e.cost)) {
    logger("agent")->warn("backend returned a non-finite cost; counted as the worst cost");
    e.cost = std::numeric_limits<double>::max();
  }
  pso::report_cost(*particle_, e.cost);
  ++evaluations_;
  const net::Report r = evaluated_report(iteration, slot_, *particle_, e, seconds);
  pending_ = r;
  send_report(r);
  run_deferred_pool();
}

void Agent::report_skipped(std::uint64_t iteration) {
  pso::skip_evaluation(*particle_);
  net::Report r;
  r.iteration = iteration;
  r.particle = slot_;
  r.position = particle_->position;
  r.cost = particle_->pbest_cost;
  r.evaluated = false;
  r.state = *particle_;
  pending_ = r;
  send_report(r);
  run_deferred_pool();
}

void Agent::send_report(const net::Report& r) {
  if (session_ && session_->ready()) session_->send(r);
}

}  // namespace gaitswarm::agent_client
