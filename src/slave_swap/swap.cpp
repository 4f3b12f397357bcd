#include "gaitswarm/slave_swap/swap.hpp"

#include <algorithm>
#include <chrono>

#include "gaitswarm/common/error.hpp"
#include "gaitswarm/common/log.hpp"
#include "gaitswarm/common/rng.hpp"
#include "gaitswarm/pso/particle.hpp"

namespace gaitswarm::slave_swap {

namespace asio = net::asio;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {
auto log() { return logger("swap"); }
double unix_time() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
net::PoolEntry to_wire(const pso::PbestEntry& e) { return {e.position, e.cost, e.origin}; }
pso::PbestEntry from_wire(const net::PoolEntry& e) { return {e.position, e.cost, e.origin}; }
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Straggler deadline (docs/training.md, "Stragglers").
constexpr double kVacantGrace = 0.1;          ///< s a slot without an agent waits before it is handed on
constexpr double kAutoFactor = 4.0;           ///< automatic deadline = kAutoFactor x median evaluation time
constexpr double kAutoMinimum = 1.0;          ///< ... but at least this many seconds
constexpr double kAutoBeforeMeasured = 30.0;  ///< ... and this until the group has measured K evaluations
constexpr std::size_t kEvalTimesKept = 64;
constexpr auto kStragglerTick = std::chrono::milliseconds(20);
}  // namespace

SwapDaemon::SwapDaemon(asio::io_context& io, SwapOptions options, net::Token token)
    : io_(io), opt_(std::move(options)), token_(std::move(token)), retry_(io, std::chrono::milliseconds(500)), straggler_timer_(io),
      alive_(std::make_shared<bool>(true)) {
  const std::string g = std::to_string(opt_.group);
  checkpoint_file_ = opt_.state_dir / ("swap_g" + g + ".json");
  journal_file_ = opt_.state_dir / ("evaluations_g" + g + ".jsonl");
}

SwapDaemon::~SwapDaemon() { *alive_ = false; }

std::uint16_t SwapDaemon::agent_port() const { return listener_ ? listener_->local_endpoint().port() : 0; }

void SwapDaemon::start(std::function<void(int)> on_finished) {
  on_finished_ = std::move(on_finished);
  std::filesystem::create_directories(opt_.state_dir);
  if (opt_.resume && std::filesystem::exists(checkpoint_file_)) load_checkpoint();
  if (!run_id_.empty()) listen(run_id_);
  retry_.open_window(opt_.retry_s);
  connect_master();
  schedule_straggler_check();
}

void SwapDaemon::stop() { finish(0); }

void SwapDaemon::finish(int code) {
  if (finished_) return;
  finished_ = true;
  retry_.cancel();
  straggler_timer_.cancel();
  if (listener_) listener_->close();
  auto stop_session = [](const std::shared_ptr<net::Session>& s) {
    if (s && !s->closed()) {
      s->send(net::Stop{"run finished"});
      s->close_after_flush();
    }
  };
  for (auto& slot : slots_) stop_session(slot.agent);
  for (auto& s : waiting_) stop_session(s);
  if (master_) master_->close_after_flush();
  log()->info("group {}: finished after {} iterations, {} evaluations, {} particles continued by another agent",
              opt_.group, iteration_, evaluations_, takeovers_);
  if (on_finished_) on_finished_(code);
}

// ---- master side -----------------------------------------------------------------------------

void SwapDaemon::connect_master() {
  if (finished_) return;
  auto alive = alive_;
  net::async_connect_tcp(io_.get_executor(), opt_.master_host, opt_.master_port,
                         [this, alive](std::error_code ec, net::tcp::socket sock) {
    if (!*alive || finished_) return;
    if (ec) return schedule_reconnect();
    auto s = net::Session::make_client(std::move(sock), token_, "swap", opt_.group, run_id_, opt_.session);
    master_ = s;
    s->start(
        [this, alive, raw = s.get()] {
          if (!*alive) return;
          retry_.connected();
          if (run_id_.empty()) run_id_ = raw->run_id();
          if (!listener_) listen(run_id_);
          log()->info("group {}: connected to master, run {}", opt_.group, run_id_);
          if (phase_ == Phase::awaiting_gbest) send_lbest();
        },
        [this, alive](const net::Envelope& e) { return *alive ? on_master_message(e) : std::error_code{}; },
        [this, alive, raw = s.get()](std::error_code ec2, const std::string& detail) {
          if (!*alive || finished_) return;
          if (master_.get() == raw) master_.reset();
          log()->warn("group {}: master connection closed: {} {}", opt_.group, ec2.message(), detail);
          retry_.open_window(config_ ? config_->distributed.retry_s : opt_.retry_s);
          schedule_reconnect();
        });
  });
}

void SwapDaemon::schedule_reconnect() {
  if (finished_) return;
  auto alive = alive_;
  if (!retry_.schedule([this, alive] {
        if (*alive) connect_master();
      })) {
    log()->error("group {}: master unreachable, giving up", opt_.group);
    finish(1);
  }
}

std::error_code SwapDaemon::on_master_message(const net::Envelope& e) {
  std::string detail;
  if (e.type == net::Params::kType) {
    net::Params p;
    if (auto ec = net::decode(e, p, &detail)) return ec;
    if (p.group != opt_.group) {
      log()->error("group {}: the master sent the parameters of group {}; dropped", opt_.group, p.group);
      return net::Errc::bad_field;
    }
    if (!config_) configure(p);
    return {};
  }
  if (e.type == net::Gbest::kType) {
    net::Gbest g;
    if (auto ec = net::decode(e, g, &detail)) return ec;
    if (phase_ != Phase::awaiting_gbest || !pending_lbest_ || g.exchange != pending_lbest_->exchange) {
      log()->debug("group {}: stale gbest of exchange {}", opt_.group, g.exchange);
      return {};
    }
    // An empty gbest (no group has evaluated a point yet) changes nothing; any other must fit.
    if (!g.best.position.empty() && (g.best.position.size() != dimension() || (box_ && !box_->contains(g.best.position)))) {
      log()->error("group {}: gbest of exchange {} has the wrong dimension or lies outside the search box; dropped",
                   opt_.group, g.exchange);
      return net::Errc::bad_field;
    }
    Rng rng(gaitswarm::derive_seed(seed_, 0xE7C4A1, g.exchange));
    const std::size_t slot = lp_->insert_gbest(from_wire(g.best), rng);
    log()->debug("group {}: exchange {}: gbest {} into slot {}", opt_.group, g.exchange, g.best.cost, slot);
    pending_lbest_.reset();
    begin_iteration();
    return {};
  }
  if (e.type == net::Stop::kType) {
    net::Stop s;
    if (auto ec = net::decode(e, s, &detail)) return ec;
    log()->info("group {}: stop from master ({})", opt_.group, s.reason);
    checkpoint();
    finish(0);
    return {};
  }
  log()->error("group {}: unexpected \"{}\" from the master; dropped", opt_.group, e.type);
  return net::Errc::unexpected_message;
}

void SwapDaemon::configure(const net::Params& p) {
  try {
    config_ = problem::parse_train_config(p.config, "params.config");
  } catch (const ConfigError& e) {
    log()->error("group {}: unusable run parameters: {}", opt_.group, e.what());
    return finish(1);
  }
  params_config_ = p.config;
  box_ = problem_box(*config_);
  seed_ = p.seed;
  const auto k = static_cast<std::size_t>(config_->agents_per_group());
  lp_.emplace(k);
  slots_.assign(k, Slot{});
  iteration_started_ = Clock::now();
  iteration_ = 0;
  phase_ = Phase::evaluating;
  journal_ = std::make_unique<gaitswarm::Journal>(journal_file_);
  checkpoint();
  log()->info("group {}: configured ({} agents, exchange every {} iterations)", opt_.group, k,
              config_->exchange_period());
  auto waiting = std::move(waiting_);
  waiting_.clear();
  for (auto& s : waiting)
    if (!s->closed()) assign_slot(s);
}

void SwapDaemon::send_lbest() {
  if (master_ && master_->ready() && pending_lbest_) master_->send(*pending_lbest_);
}

// ---- agent side ------------------------------------------------------------------------------

void SwapDaemon::listen(const std::string& run_id) {
  listener_ = std::make_unique<net::Listener>(
      io_.get_executor(), opt_.listen, token_, run_id, opt_.session,
      [this, alive = alive_](std::shared_ptr<net::Session> s) {
        if (!*alive || finished_) return;
        std::weak_ptr<net::Session> weak = s;
        s->start([this, alive, weak] { if (auto sp = weak.lock(); sp && *alive) on_agent_ready(sp); },
                 [this, alive, weak](const net::Envelope& e) -> std::error_code {
                   auto sp = weak.lock();
                   return (sp && *alive) ? on_agent_message(sp, e) : std::error_code{};
                 },
                 [this, alive, weak](std::error_code ec, const std::string& detail) {
                   if (!*alive) return;
                   auto sp = weak.lock();
                   for (auto& slot : slots_)
                     if (slot.agent == sp) slot.agent.reset();
                   log()->info("group {}: agent left: {} {}", opt_.group, ec.message(), detail);
                 });
        waiting_.push_back(s);  // keeps it alive until it is given a slot
      });
  if (!opt_.port_file.empty()) gaitswarm::atomic_write_file(opt_.port_file, std::to_string(agent_port()) + "\n");
  log()->info("group {}: agents connect to port {}", opt_.group, agent_port());
}

void SwapDaemon::on_agent_ready(const std::shared_ptr<net::Session>& s) {
  if (s->peer().role != "agent") {
    log()->warn("group {}: {} is a {}, not an agent", opt_.group, s->peer().address, s->peer().role);
    return s->close();
  }
  if (!config_) return;  // stays in waiting_ until configure()
  std::erase(waiting_, s);
  assign_slot(s);
}

net::Params SwapDaemon::params_for(std::size_t slot) const {
  net::Params p;
  p.config = params_config_;
  p.group = opt_.group;
  p.particle = static_cast<int>(slot);
  p.seed = gaitswarm::derive_seed(seed_, slot);
  p.state = slots_[slot].state;
  return p;
}

void SwapDaemon::assign_slot(const std::shared_ptr<net::Session>& s) {
  std::erase_if(waiting_, [](const auto& w) { return w->closed(); });
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].agent && !slots_[i].agent->closed()) continue;
    slots_[i].agent = s;
    s->send(params_for(i));
    if (!slots_[i].state.is_null() && !slots_[i].reported && phase_ == Phase::evaluating && last_pool_) s->send(*last_pool_);
    log()->info("group {}: agent {} has slot {}", opt_.group, s->peer().address, i);
    return;
  }
  log()->warn("group {}: all {} slots taken, refusing {}", opt_.group, slots_.size(), s->peer().address);
  s->send(net::Stop{"group full"});
  s->close_after_flush();
}

std::error_code SwapDaemon::on_agent_message(const std::shared_ptr<net::Session>& s, const net::Envelope& e) {
  std::string detail;
  net::Report r;
  if (auto ec = net::decode(e, r, &detail)) {
    log()->warn("group {}: bad message from {}: {}", opt_.group, s->peer().address, detail);
    return ec;
  }
  auto refuse = [&](const std::string& why, std::error_code ec = net::Errc::bad_field) {
    log()->warn("group {}: report of iteration {} from {} refused: {}; dropped", opt_.group, r.iteration,
                s->peer().address, why);
    return ec;
  };
  if (std::none_of(slots_.begin(), slots_.end(), [&](const Slot& x) { return x.agent == s; }))
    return refuse("the agent holds no slot", net::Errc::unexpected_message);
  if (r.particle < 0 || static_cast<std::size_t>(r.particle) >= slots_.size())
    return refuse("particle " + std::to_string(r.particle) + " is not in the group");
  const auto slot = static_cast<std::size_t>(r.particle);
  const bool owner = slots_[slot].agent == s;
  const bool helper = std::any_of(slots_[slot].lent_to.begin(), slots_[slot].lent_to.end(),
                                  [&](const auto& w) { return w.lock() == s; });
  if (phase_ != Phase::evaluating || r.iteration != iteration_ || slots_[slot].reported) {
    // A report for a particle that is not the sender's and was never handed to anyone in that
    // iteration is a lie, not a late helper.
    if (!owner && !helper && slots_[slot].lent_iteration != r.iteration)
      return refuse("it is for particle " + std::to_string(slot) + ", which was not handed to it",
                    net::Errc::unexpected_message);
    if (r.iteration <= iteration_) {  // a re-send after a reconnect, or the loser of a takeover
      if (slots_[slot].taken_over == r.iteration)
        log()->warn("group {}: late report of particle {} iteration {} from {} ignored (already continued)",
                    opt_.group, slot, r.iteration, s->peer().address);
      return {};
    }
    return refuse("the group is at iteration " + std::to_string(iteration_));
  }
  if (!owner && !helper)
    return refuse("particle " + std::to_string(slot) + " is neither its slot nor lent to it",
                  net::Errc::unexpected_message);
  try {
    const auto p = r.state.get<pso::Particle>();
    // The search space fixes the dimension (a first report must not choose it); the pbest the
    // state carries goes into the pool, so it must lie in the box.
    const std::size_t dim = dimension() != 0 ? dimension() : r.position.size();
    if (p.slot != slot) return refuse("its state is of slot " + std::to_string(p.slot));
    if (r.position.size() != dim || p.position.size() != dim || p.pbest.size() != dim)
      return refuse("position or state has the wrong dimension (search space: " + std::to_string(dim) + ")");
    if (box_ && r.evaluated && !box_->contains(r.position)) return refuse("evaluated position is outside the search box");
    if (box_ && p.pbest_cost < pso::kUnevaluated && !box_->contains(p.pbest))
      return refuse("pbest is outside the search box");
  } catch (const std::exception& ex) {
    log()->warn("group {}: bad particle state from {}: {}", opt_.group, s->peer().address, ex.what());
    return net::Errc::bad_field;
  }
  json line = {{"t", unix_time()},        {"group", opt_.group},    {"agent", s->peer().address},
               {"particle", slot},        {"iteration", r.iteration}, {"cost", pso::cost_to_json(r.cost)},
               {"evaluated", r.evaluated}, {"position", r.position}, {"metrics", r.metrics},
               {"eval_seconds", r.eval_seconds}, {"state", r.state}};
  if (!owner) {
    line["takeover"] = true;  // evaluated by another agent of the group in the owner's place
    log()->warn("group {}: particle {} iteration {} continued by {} (cost {})", opt_.group, slot, r.iteration,
                s->peer().address, r.cost);
  }
  apply_report(slot, line, true);
  return {};
}

void SwapDaemon::apply_report(std::size_t slot, const json& line, bool journal) {
  if (journal) journal_->append(line);  // write-ahead: the evaluation is durable before it is used
  slots_[slot].state = line.at("state");
  lp_->update(slot, slots_[slot].state.get<pso::Particle>().pbest_entry());
  slots_[slot].reported = true;
  if (line.at("evaluated").get<bool>()) {
    ++evaluations_;
    eval_times_.push_back(line.at("eval_seconds").get<double>());
    if (eval_times_.size() > kEvalTimesKept) eval_times_.pop_front();
  }
  if (line.value("takeover", false)) {
    ++takeovers_;
    slots_[slot].taken_over = line.at("iteration").get<std::uint64_t>();
    // Resynchronise the late owner before it sees the next pool: it drops its stale work and
    // continues from this state, so the particle is never advanced twice or from an old state.
    if (slots_[slot].agent && slots_[slot].agent->ready()) slots_[slot].agent->send(params_for(slot));
  }
  if (all_reported()) complete_iteration();
}

void SwapDaemon::complete_iteration() {
  ++iteration_;
  clear_iteration();
  const auto d = static_cast<std::int64_t>(iteration_);
  if (pso::is_exchange_iteration(d, config_->exchange_period())) {
    net::Lbest l;
    l.exchange = iteration_ / static_cast<std::uint64_t>(config_->exchange_period());
    l.group = opt_.group;
    // No slot evaluated yet (every first evaluation given up): an empty lbest, which the
    // master's Elite Pool ignores.
    l.best = to_wire(lp_->lbest().value_or(pso::PbestEntry{}));
    l.evaluations = evaluations_;
    pending_lbest_ = l;
    phase_ = Phase::awaiting_gbest;
    checkpoint();
    send_lbest();
  } else {
    begin_iteration();
  }
}

void SwapDaemon::begin_iteration() {
  net::Pool pool;
  pool.iteration = iteration_;
  for (const auto& e : lp_->entries()) pool.members.push_back(to_wire(e));
  last_pool_ = pool;
  phase_ = Phase::evaluating;
  iteration_started_ = Clock::now();
  checkpoint();
  for (auto& slot : slots_)
    if (slot.agent && slot.agent->ready()) slot.agent->send(pool);
}

// ---- checkpoint ------------------------------------------------------------------------------

void SwapDaemon::checkpoint() {
  if (!config_) return;
  json lp;
  pso::to_json(lp, *lp_);
  std::vector<json> states;
  std::vector<bool> reported;
  for (const auto& slot : slots_) {
    states.push_back(slot.state);
    reported.push_back(slot.reported);
  }
  json j = {{"version", 1},
            {"run_id", run_id_},
            {"group", opt_.group},
            {"iteration", iteration_},
            {"phase", phase_ == Phase::evaluating ? "evaluating" : "awaiting_gbest"},
            {"pending_lbest", pending_lbest_ ? json(*pending_lbest_) : json(nullptr)},
            {"last_pool", last_pool_ ? json(*last_pool_) : json(nullptr)},
            {"lp", lp},
            {"states", states},
            // Slots of the iteration in progress whose reports are in states, lp and
            // evaluations already (a stop from the master mid-iteration): not replayed on resume.
            {"reported", reported},
            {"evaluations", evaluations_},
            {"config", params_config_},
            {"seed", seed_}};
  gaitswarm::atomic_write_file(checkpoint_file_, j.dump());
}

void SwapDaemon::load_checkpoint() {
  const json j = json::parse(gaitswarm::read_file(checkpoint_file_));
  if (j.at("group").get<int>() != opt_.group) throw std::runtime_error(checkpoint_file_.string() + ": another group");
  run_id_ = j.at("run_id").get<std::string>();
  params_config_ = j.at("config");
  config_ = problem::parse_train_config(params_config_, checkpoint_file_.string());
  box_ = problem_box(*config_);
  seed_ = j.at("seed").get<std::uint64_t>();
  lp_ = pso::local_pool_from_json(j.at("lp"));
  const auto states = j.at("states").get<std::vector<json>>();
  iteration_ = j.at("iteration").get<std::uint64_t>();
  phase_ = j.at("phase").get<std::string>() == "evaluating" ? Phase::evaluating : Phase::awaiting_gbest;
  evaluations_ = j.at("evaluations").get<std::uint64_t>();
  std::string detail;
  if (!j.at("pending_lbest").is_null()) {
    net::Lbest l;
    if (net::from_body(j.at("pending_lbest"), l, &detail)) throw std::runtime_error("checkpoint: " + detail);
    pending_lbest_ = l;
  }
  if (!j.at("last_pool").is_null()) {
    net::Pool p;
    if (net::from_body(j.at("last_pool"), p, &detail)) throw std::runtime_error("checkpoint: " + detail);
    last_pool_ = p;
  }
  const std::size_t k = states.size();
  std::vector<bool> reported(k, false);
  if (const auto it = j.find("reported"); it != j.end()) {  // absent in checkpoints of older builds
    reported = it->get<std::vector<bool>>();
    const bool any = std::find(reported.begin(), reported.end(), true) != reported.end();
    if (reported.size() != k || (any && phase_ != Phase::evaluating))
      throw std::runtime_error(checkpoint_file_.string() + ": \"reported\" does not match the states");
  }
  const auto in_checkpoint = static_cast<std::size_t>(std::count(reported.begin(), reported.end(), true));
  slots_.assign(k, Slot{});
  for (std::size_t i = 0; i < k; ++i) {
    slots_[i].state = states[i];
    slots_[i].reported = reported[i];
  }
  iteration_started_ = Clock::now();
  // Reports journaled after the checkpoint belong to the iteration in progress: re-apply the
  // ones the checkpoint does not hold yet (each evaluation is counted exactly once).
  std::size_t replayed = 0;
  for (const auto& line : gaitswarm::Journal::read(journal_file_)) {
    if (phase_ != Phase::evaluating) break;
    const auto it = line.at("iteration").get<std::uint64_t>();
    const auto slot = line.at("particle").get<std::size_t>();
    if (it != iteration_ || slot >= k || slots_[slot].reported) continue;
    apply_report(slot, line, false);
    ++replayed;
  }
  journal_ = std::make_unique<gaitswarm::Journal>(journal_file_);
  log()->info("group {}: resumed run {} at iteration {} ({} evaluations, {} reports of this iteration in the "
              "checkpoint, {} replayed from the journal)",
              opt_.group, run_id_, iteration_, evaluations_, in_checkpoint, replayed);
}

// ---- stragglers -------------------------------------------------------------------------------

void SwapDaemon::schedule_straggler_check() {
  if (finished_) return;
  straggler_timer_.expires_after(kStragglerTick);
  straggler_timer_.async_wait([this, alive = alive_](boost::system::error_code ec) {
    if (ec || !*alive || finished_) return;
    check_stragglers();
    schedule_straggler_check();
  });
}

std::optional<pso::SearchBox> SwapDaemon::problem_box(const problem::TrainConfig& config) const {
  if (!opt_.problem) return std::nullopt;
  if (auto d = opt_.problem(config)) return d->box;
  return std::nullopt;
}

void SwapDaemon::clear_iteration() {
  for (auto& slot : slots_) {
    slot.reported = false;
    slot.lent_to.clear();
    slot.lent_at.reset();
  }
}

bool SwapDaemon::all_reported() const {
  return std::all_of(slots_.begin(), slots_.end(), [](const Slot& x) { return x.reported; });
}

std::size_t SwapDaemon::dimension() const {
  if (box_) return box_->dimension();
  for (const auto& e : lp_->entries())
    if (!e.position.empty()) return e.position.size();
  return 0;
}

double SwapDaemon::straggler_deadline_s() const {
  if (config_->distributed.straggler_deadline_s > 0.0) return config_->distributed.straggler_deadline_s;
  if (eval_times_.size() < slots_.size()) return kAutoBeforeMeasured;
  std::vector<double> t(eval_times_.begin(), eval_times_.end());
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.size() / 2), t.end());
  return std::max(kAutoMinimum, kAutoFactor * t[t.size() / 2]);
}

std::optional<std::size_t> SwapDaemon::free_helper() const {
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    if (!slots_[j].reported || !slots_[j].agent || !slots_[j].agent->ready()) continue;
    bool busy = false;  // still evaluating a particle it was handed (and that is still missing)
    for (std::size_t i = 0; i < slots_.size() && !busy; ++i)
      if (!slots_[i].reported && !slots_[i].lent_to.empty() && slots_[i].lent_to.back().lock() == slots_[j].agent) busy = true;
    if (!busy) return j;
  }
  return std::nullopt;
}

void SwapDaemon::check_stragglers() {
  if (!config_ || phase_ != Phase::evaluating || slots_.size() < 2) return;
  if (iteration_ > 0 && (!last_pool_ || last_pool_->iteration != iteration_)) return;
  const double deadline = straggler_deadline_s();
  const double waited = seconds_since(iteration_started_);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].reported) continue;
    // A slot without an agent is handed on after a short grace, except at iteration 0, where
    // agents are still starting up.
    const bool vacant = (!slots_[i].agent || !slots_[i].agent->ready()) && iteration_ > 0;
    if (waited < (vacant ? std::min(kVacantGrace, deadline) : deadline)) continue;
    // Already handed on, and that agent is alive and not overdue itself: let it finish.
    if (slots_[i].lent_at && !slots_[i].lent_to.empty() && slots_[i].lent_to.back().lock() && seconds_since(*slots_[i].lent_at) < deadline)
      continue;
    const auto j = free_helper();
    if (!j) return;  // everybody busy: next tick
    net::Takeover t;
    t.iteration = iteration_;
    t.particle = static_cast<int>(i);
    t.seed = gaitswarm::derive_seed(seed_, i);
    t.state = slots_[i].state;
    if (iteration_ > 0) t.pool = last_pool_->members;
    slots_[*j].agent->send(t);
    slots_[i].lent_to.push_back(slots_[*j].agent);
    slots_[i].lent_at = Clock::now();
    slots_[i].lent_iteration = iteration_;
    log()->warn("group {}: particle {} overdue in iteration {} ({:.2f} s, deadline {:.2f} s, agent {}); "
                "handed to {} (particle {})",
                opt_.group, i, iteration_, waited, vacant ? std::min(kVacantGrace, deadline) : deadline,
                slots_[i].agent && slots_[i].agent->ready() ? slots_[i].agent->peer().address : "gone", slots_[*j].agent->peer().address, *j);
  }
}

}  // namespace gaitswarm::slave_swap
