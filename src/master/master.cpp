#include "gaitswarm/master/master.hpp"

#include <ctime>
#include <numeric>

#include "gaitswarm/common/log.hpp"
#include "gaitswarm/pso/pools.hpp"

namespace gaitswarm::master {

namespace asio = net::asio;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {
auto log() { return logger("master"); }
double unix_time() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
std::string utc_stamp(const char* fmt) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, fmt, &tm);
  return buf;
}
}  // namespace

std::optional<std::string> stop_reason(const problem::TrainConfig& config, std::uint64_t evaluations,
                                       double best_cost, double elapsed_s) {
  const auto& d = config.distributed;
  if (evaluations >= static_cast<std::uint64_t>(config.run.max_evaluations)) return "evaluation budget";
  if (d.target_cost && best_cost <= *d.target_cost) return "target cost";
  if (d.wall_time_s > 0 && elapsed_s >= d.wall_time_s) return "wall time";
  return std::nullopt;
}

std::optional<std::string> finished_run(const problem::TrainConfig& config, const std::filesystem::path& out_dir) {
  const auto file = out_dir / "master.json";
  if (!std::filesystem::exists(file)) return std::nullopt;
  const json j = json::parse(gaitswarm::read_file(file));
  const auto evals = j.at("group_evals").get<std::vector<std::uint64_t>>();
  pso::PbestEntry best;
  pso::from_json(j.at("best"), best);
  return stop_reason(config, std::accumulate(evals.begin(), evals.end(), std::uint64_t{0}), best.cost,
                     j.at("elapsed_s").get<double>());
}

Master::Master(asio::io_context& io, MasterOptions options, net::Token token)
    : io_(io), opt_(std::move(options)), token_(std::move(token)), timer_(io),
      alive_(std::make_shared<bool>(true)) {
  const auto g = static_cast<std::size_t>(opt_.config.groups());
  swaps_.assign(g, nullptr);
  group_evals_.assign(g, 0);
  group_lbest_cost_.assign(g, pso::kUnevaluated);
  run_id_ = "run-" + utc_stamp("%Y%m%dT%H%M%SZ") + "-" + net::to_hex(net::random_bytes(3));
  if (opt_.problem) {
    if (auto d = opt_.problem(opt_.config)) box_ = d->box;
  }
}

Master::~Master() { *alive_ = false; }

std::uint64_t Master::evaluations() const {
  return std::accumulate(group_evals_.begin(), group_evals_.end(), std::uint64_t{0});
}

void Master::start(std::function<void(int)> on_finished) {
  on_finished_ = std::move(on_finished);
  std::filesystem::create_directories(opt_.out_dir);
  if (opt_.resume && std::filesystem::exists(opt_.out_dir / "master.json")) load_checkpoint();
  started_at_ = Clock::now();
  const auto finished_before = started_ ? stop_reason() : std::nullopt;  // started_: resumed
  evaluations_at_start_ = evaluations();
  exchange_log_ = std::make_unique<gaitswarm::Journal>(opt_.out_dir / "exchanges.jsonl");
  if (opt_.status_listen) {
    status_ = std::make_unique<StatusServer>(io_.get_executor(), *opt_.status_listen, [this] { return status(); });
    gaitswarm::atomic_write_file(opt_.out_dir / "status.port", std::to_string(status_->port()) + "\n");
    log()->info("status page at http://{}:{}/ (JSON at /status.json)", opt_.status_listen->address().to_string(),
                status_->port());
  }
  auto alive = alive_;
  listener_ = std::make_unique<net::Listener>(
      io_.get_executor(), opt_.listen, token_, run_id_, opt_.session, [this, alive](std::shared_ptr<net::Session> s) {
        if (!*alive || finished_) return;
        std::weak_ptr<net::Session> weak = s;
        s->start([this, alive, weak] { if (auto sp = weak.lock(); sp && *alive) on_swap_ready(sp); },
                 [this, alive, weak](const net::Envelope& e) -> std::error_code {
                   auto sp = weak.lock();
                   return (sp && *alive) ? on_swap_message(sp, e) : std::error_code{};
                 },
                 [this, alive, weak](std::error_code ec, const std::string& detail) {
                   if (!*alive) return;
                   auto sp = weak.lock();
                   bool was_swap = false;
                   for (std::size_t g = 0; g < swaps_.size(); ++g) {
                     if (swaps_[g] == sp) {
                       swaps_[g].reset();
                       was_swap = true;
                       if (!finished_) log()->warn("swap of group {} left: {} {}", g, ec.message(), detail);
                     }
                   }
                   // A peer that never became a swap of this run (bad handshake, garbage): say why.
                   if (sp && !was_swap && !finished_ && ec != net::Errc::closed)
                     log()->warn("connection from {} dropped: {} {}", sp->peer().address, ec.message(), detail);
                   std::erase(pending_, sp);
                 });
        pending_.push_back(s);
      });
  if (!opt_.port_file.empty()) gaitswarm::atomic_write_file(opt_.port_file, std::to_string(port()) + "\n");
  if (finished_before) {
    // A resume of a run that had stopped on its budget (target, wall time): nothing to do, and
    // the results stay as they are (no exchange, best.json not rewritten).
    stopping_ = *finished_before;
    log()->info("run {} already finished ({}): {} evaluations, {} exchanges, best cost {}; nothing to do",
                run_id_, *finished_before, evaluations(), exchange_, best_.cost);
    return finish();
  }
  log()->info("run {}: listening on port {}, waiting for {} swap groups", run_id_, port(), swaps_.size());
  tick();
}

void Master::tick() {
  timer_.expires_after(std::chrono::milliseconds(200));
  auto alive = alive_;
  timer_.async_wait([this, alive](boost::system::error_code ec) {
    if (ec || !*alive || finished_) return;
    if (started_ && opt_.config.distributed.wall_time_s > 0 && elapsed_s() >= opt_.config.distributed.wall_time_s)
      return request_stop("wall time");
    tick();
  });
}

void Master::on_swap_ready(const std::shared_ptr<net::Session>& s) {
  std::erase(pending_, s);
  const int g = s->peer().group;
  if (s->peer().role != "swap" || g < 0 || g >= static_cast<int>(swaps_.size())) {
    log()->warn("{} ({} of group {}) is not a swap of this run; dropped", s->peer().address, s->peer().role, g);
    return s->close();
  }
  auto& slot = swaps_[static_cast<std::size_t>(g)];
  if (slot && !slot->closed()) {
    log()->warn("group {} joined again from {}; replacing the old connection", g, s->peer().address);
    slot->close();
  }
  slot = s;
  log()->info("swap of group {} joined from {}", g, s->peer().address);
  if (stopping_) {
    s->send(net::Stop{*stopping_});
    s->close_after_flush();
    return;
  }
  if (started_) return send_params(s, g);
  if (std::all_of(swaps_.begin(), swaps_.end(), [](const auto& x) { return x && x->ready(); })) {
    started_ = true;
    started_at_ = Clock::now();
    log()->info("all {} groups joined: sending the run parameters", swaps_.size());
    for (std::size_t i = 0; i < swaps_.size(); ++i) send_params(swaps_[i], static_cast<int>(i));
  }
}

void Master::send_params(const std::shared_ptr<net::Session>& s, int group) {
  net::Params p;
  p.config = opt_.config.raw;
  p.group = group;
  p.particle = -1;
  p.seed = gaitswarm::derive_seed(opt_.config.run.seed, static_cast<std::uint64_t>(group));
  s->send(p);
}

std::error_code Master::on_swap_message(const std::shared_ptr<net::Session>& s, const net::Envelope& e) {
  std::string detail;
  const int g = s->peer().group;
  if (e.type != net::Lbest::kType) {
    log()->warn("unexpected \"{}\" from the swap of group {} at {}; dropped", e.type, g, s->peer().address);
    return net::Errc::unexpected_message;
  }
  net::Lbest l;
  if (auto ec = net::decode(e, l, &detail)) {
    log()->warn("bad lbest from {}: {}", s->peer().address, detail);
    return ec;
  }
  auto refuse = [&](const std::string& why) {
    log()->warn("lbest of exchange {} from the swap of group {} at {} refused: {}; dropped", l.exchange, g,
                s->peer().address, why);
    return net::Errc::bad_field;
  };
  if (swaps_[static_cast<std::size_t>(g)] != s) return refuse("this connection no longer holds the group");
  if (l.group != g) return refuse("it names group " + std::to_string(l.group));
  if (l.exchange >= 1 && l.exchange <= exchange_) {
    s->send(gbests_[l.exchange - 1]);  // a restarted swap missed this gbest
    return {};
  }
  if (stopping_) return {};
  if (l.exchange != exchange_ + 1)
    return refuse("the next exchange is " + std::to_string(exchange_ + 1));
  // A lying or broken swap must not make a wrong-sized or out-of-box point the gbest, nor end
  // the run with an evaluation count its group cannot have reached.
  std::size_t dim = box_ ? box_->dimension() : 0;
  for (const auto& gb : gbests_)  // without a box: the first gbest with a point fixed it
    if (dim == 0) dim = gb.best.position.size();
  if (dim == 0) dim = l.best.position.size();
  // An empty lbest (the group has no evaluated point yet) carries no point to check.
  if (!l.best.position.empty() && l.best.position.size() != dim)
    return refuse("position has " + std::to_string(l.best.position.size()) + " values, the search space " +
                  std::to_string(dim));
  if (box_ && !l.best.position.empty() && !box_->contains(l.best.position))
    return refuse("position is outside the search box");
  const auto most = l.exchange * static_cast<std::uint64_t>(opt_.config.exchange_period()) *
                    static_cast<std::uint64_t>(opt_.config.agents_per_group());
  if (l.evaluations > most)
    return refuse(std::to_string(l.evaluations) + " evaluations, at most " + std::to_string(most) +
                  " are possible by this exchange");
  if (lbests_.empty()) first_lbest_at_ = Clock::now();
  lbests_[g] = l;
  group_evals_[static_cast<std::size_t>(g)] = l.evaluations;
  group_lbest_cost_[static_cast<std::size_t>(g)] = l.best.cost;
  if (lbests_.size() == swaps_.size()) complete_exchange();
  return {};
}

void Master::complete_exchange() {
  pso::ElitePool ep;
  int source = 0;
  double source_cost = pso::kUnevaluated;
  json lbest_costs = json::array();
  for (const auto& [g, l] : lbests_) {
    ep.add({l.best.position, l.best.cost, l.best.origin});
    lbest_costs.push_back(l.best.cost);
    if (l.best.cost < source_cost) {
      source_cost = l.best.cost;
      source = g;
    }
  }
  const pso::PbestEntry gbest = ep.take_gbest();  // Algorithm 2 line 10 (and EP emptied)
  exchange_ += 1;
  if (gbest.cost < best_.cost) {
    best_ = gbest;
    best_exchange_ = exchange_;
  }
  curve_.emplace_back(evaluations(), best_.cost);
  net::Gbest msg{exchange_, source, {gbest.position, gbest.cost, gbest.origin}};
  gbests_.push_back(msg);
  lbests_.clear();
  last_collect_ = Clock::now() - first_lbest_at_;
  exchange_log_->append({{"t", unix_time()},        {"exchange", exchange_},       {"elapsed_s", elapsed_s()},
                         {"evaluations", evaluations()}, {"gbest_cost", gbest.cost}, {"source_group", source},
                         {"lbest_costs", lbest_costs}, {"collect_s", last_collect_.count()}});
  checkpoint();
  write_results();
  log()->debug("exchange {}: gbest {} from group {}, {} evaluations", exchange_, gbest.cost, source, evaluations());
  if (auto reason = stop_reason()) return request_stop(*reason);
  for (auto& s : swaps_)
    if (s && s->ready()) s->send(msg);
}

std::optional<std::string> Master::stop_reason() const {
  return master::stop_reason(opt_.config, evaluations(), best_.cost, elapsed_s());
}

double Master::elapsed_s() const {
  return elapsed_before_ + std::chrono::duration<double>(Clock::now() - started_at_).count();
}

void Master::request_stop(const std::string& reason) {
  if (stopping_ || finished_) return;
  stopping_ = reason;
  log()->info("stopping ({}): {} evaluations, {} exchanges, best cost {}", reason, evaluations(), exchange_, best_.cost);
  checkpoint();
  write_results();
  for (auto& s : swaps_) {
    if (s && !s->closed()) {
      s->send(net::Stop{reason});
      s->close_after_flush();
    }
  }
  finish();
}

void Master::finish() {
  finished_ = true;
  timer_.cancel();
  if (status_) status_->close();
  if (listener_) listener_->close();
  for (auto& s : pending_) s->close();
  if (on_finished_) on_finished_(0);
}

void Master::checkpoint() {
  json best;
  pso::to_json(best, best_);
  json j = {{"version", 1},          {"run_id", run_id_},   {"exchange", exchange_},
            {"gbests", gbests_},     {"group_evals", group_evals_}, {"best", best},
            {"best_exchange", best_exchange_}, {"elapsed_s", elapsed_s()},
            {"stopped", stopping_ ? json(*stopping_) : json(nullptr)}};
  gaitswarm::atomic_write_file(opt_.out_dir / "master.json", j.dump());
}

void Master::load_checkpoint() {
  const auto file = opt_.out_dir / "master.json";
  const json j = json::parse(gaitswarm::read_file(file));
  run_id_ = j.at("run_id").get<std::string>();
  exchange_ = j.at("exchange").get<std::uint64_t>();
  std::string detail;
  for (const auto& g : j.at("gbests")) {
    net::Gbest m;
    if (net::from_body(g, m, &detail)) throw std::runtime_error(file.string() + ": " + detail);
    gbests_.push_back(m);
  }
  const auto evals = j.at("group_evals").get<std::vector<std::uint64_t>>();
  if (evals.size() != group_evals_.size()) throw std::runtime_error(file.string() + ": group count differs from the config");
  group_evals_ = evals;
  pso::from_json(j.at("best"), best_);
  best_exchange_ = j.at("best_exchange").get<std::uint64_t>();
  elapsed_before_ = j.at("elapsed_s").get<double>();
  started_ = true;  // groups get their parameters as soon as they (re)join
  // The status curve from the exchange log (best so far at each logged exchange).
  double best_so_far = pso::kUnevaluated;
  if (std::filesystem::exists(opt_.out_dir / "exchanges.jsonl")) {
    for (const auto& line : gaitswarm::Journal::read(opt_.out_dir / "exchanges.jsonl")) {
      if (!line.contains("evaluations") || !line.contains("gbest_cost") || !line["gbest_cost"].is_number()) continue;
      best_so_far = std::min(best_so_far, line["gbest_cost"].get<double>());
      curve_.emplace_back(line["evaluations"].get<std::uint64_t>(), best_so_far);
    }
  }
  log()->info("resumed run {} after exchange {} ({} evaluations)", run_id_, exchange_, evaluations());
}

void Master::write_results() {
  const auto& run = opt_.config.run;
  const std::size_t dim = best_.position.size();
  json params = json::object();
  for (std::size_t d = 0; d < dim; ++d) {
    const std::string name = d < opt_.parameter_names.size() ? opt_.parameter_names[d] : std::string("x").append(std::to_string(d));
    params[name] = best_.position[d];
  }
  json seeds = {{"run", run.seed}, {"groups", json::array()}};
  for (std::size_t g = 0; g < swaps_.size(); ++g) seeds["groups"].push_back(gaitswarm::derive_seed(run.seed, g));
  const bool valid = best_.valid();
  json best = {{"run_id", run_id_},
               {"algorithm", optim::to_string(run.algorithm)},
               {"objective", run.objective.function},
               {"parameters", params},
               {"position", best_.position},
               {"cost", valid ? json(best_.cost) : json(nullptr)},
               {"fitness", valid ? json(pso::from_cost(run.objective.sense(), best_.cost)) : json(nullptr)},
               {"evaluations", evaluations()},
               {"exchanges", exchange_},
               {"best_exchange", best_exchange_},
               {"stop_reason", stopping_ ? json(*stopping_) : json(nullptr)},
               {"elapsed_s", elapsed_s()},
               {"seeds", seeds},
               {"date", utc_stamp("%Y-%m-%dT%H:%M:%SZ")},
               {"config", opt_.config.raw}};
  if (opt_.describe && valid) {
    try {
      if (json d = opt_.describe(best_.position); !d.is_null()) best["describe"] = std::move(d);
    } catch (const std::exception& e) {
      log()->warn("best.json: cannot describe the best position: {}", e.what());
    }
  }
  gaitswarm::atomic_write_file(opt_.out_dir / "best.json", best.dump(2) + "\n");
  json progress = {{"run_id", run_id_},
                   {"evaluations", evaluations()},
                   {"max_evaluations", run.max_evaluations},
                   {"best_cost", valid ? json(best_.cost) : json(nullptr)},
                   {"exchanges", exchange_},
                   {"elapsed_s", elapsed_s()},
                   {"finished", stopping_.has_value()},
                   {"stop_reason", stopping_ ? json(*stopping_) : json(nullptr)}};
  gaitswarm::atomic_write_file(opt_.out_dir / "progress.json", progress.dump() + "\n");
}

}  // namespace gaitswarm::master
