// sim::Simulation: connections, sync bookkeeping and the order of one cycle (spec 2.2).
#include "gaitswarm/sim/simulation.hpp"

#include <algorithm>
#include <stdexcept>

#include "gaitswarm/common/log.hpp"
#include "sim/simulation_impl.hpp"

namespace gaitswarm::sim {

Simulation::Impl::Impl(const SimulationParams& p)
    : params(p), time(p.start_time), rng(p.seed ^ 0x6265616d6e6f6973ULL) {
  Rng seeds(p.seed);
  vision_seed_base = seeds.split();
}

AgentSlot* Simulation::Impl::find(AgentId id) {
  for (auto& a : agents)
    if (a->id == id) return a.get();
  return nullptr;
}
const AgentSlot* Simulation::Impl::find(AgentId id) const {
  for (const auto& a : agents)
    if (a->id == id) return a.get();
  return nullptr;
}
AgentSlot* Simulation::Impl::find_player(Side side, int unum) {
  for (auto& a : agents)
    if (a->alive && a->robot >= 0 && a->side == side && a->unum == unum) return a.get();
  return nullptr;
}

// Whether the cycle has to wait for this agent's (syn). An agent that has not been sent a frame
// yet has nothing to answer; one without a robot is waited for (for its scene) only after the
// exemption window, and one whose robot was killed by the trainer is not waited for at all.
bool Simulation::Impl::must_sync(const AgentSlot& a) const {
  if (!params.sync_mode || !a.alive) return false;
  if (a.robot >= 0) return a.frames_sent > 0;
  if (a.ever_had_robot || a.pending_scene) return false;
  return a.generations >= kSyncExemptCycles;
}

Simulation::Simulation(const SimulationParams& params) {
  if (params.max_agents < 1 || params.max_agents > 1000) {
    throw std::invalid_argument("simulation: max_agents must be in [1, 1000]");
  }
  impl_ = std::make_unique<Impl>(params);
}
Simulation::~Simulation() = default;

std::optional<AgentId> Simulation::connect_agent() {
  auto& s = *impl_;
  const auto live = std::count_if(s.agents.begin(), s.agents.end(),
                                  [](const auto& a) { return a->alive; });
  if (live >= s.params.max_agents) return std::nullopt;
  auto a = std::make_unique<AgentSlot>();
  a->id = s.next_id++;
  VisionParams vp;
  vp.noise = s.params.vision_noise;
  if (s.params.full_view) vp.cone_h_deg = vp.cone_v_deg = 360.0;
  vp.sense_mypos = vp.sense_myorien = vp.sense_ballpos = s.params.training;
  a->vision = std::make_unique<Vision>(vp, s.vision_seed_base + static_cast<std::uint64_t>(a->id));
  const AgentId id = a->id;
  s.agents.push_back(std::move(a));
  logger("sim")->debug("agent {} connected", id);
  return id;
}

void Simulation::disconnect_agent(AgentId agent) {
  if (auto* a = impl_->find(agent)) a->alive = false;
}

bool Simulation::on_agent_bytes(AgentId agent, std::string_view payload) {
  auto& s = *impl_;
  AgentSlot* a = s.find(agent);
  if (a == nullptr || !a->alive) return false;
  const simspark::Status st = simspark::decode_agent_message(payload, a->message, a->doc);
  if (st) {
    logger("sim")->warn("agent {}: malformed frame ({}); dropping the agent", agent,
                        st.to_string());
    a->alive = false;
    s.dropped.push_back(agent);
    return false;
  }
  for (const auto& u : a->message.unknown) {
    logger("sim")->debug("agent {}: unknown predicate '{}' ignored", agent, u.name);
  }
  for (const auto& bad : a->message.invalid) {
    logger("sim")->debug("agent {}: invalid '{}' ignored: {}", agent, bad.name, bad.reason);
  }
  for (const auto& cmd : a->message.commands) s.realise(*a, cmd);
  return true;
}

void Simulation::on_trainer_bytes(std::string_view payload) {
  impl_->trainer_inbox.emplace_back(payload);
}

bool Simulation::ready() const {
  const auto& s = *impl_;
  if (!s.params.sync_mode) return true;
  bool any = false;
  for (const auto& a : s.agents) {
    if (!a->alive) continue;
    any = true;
    if (!a->synced && s.must_sync(*a)) return false;
  }
  return any;
}

void Simulation::begin_cycle() {
  auto& s = *impl_;
  // (1) agent commands were realised as they arrived; trainer commands every second cycle,
  // the one after a monitor frame (fixtures README 6.3).
  if (s.cycle % 2 == 1) s.run_trainer();
  // (2) sense: the frames built at the end of the previous cycle.
  for (auto& a : s.agents) {
    a->sent_frame.clear();
    if (a->alive && a->has_next) {
      std::swap(a->sent_frame, a->next_frame);
      a->has_next = false;
      ++a->frames_sent;
    }
  }
}

void Simulation::end_cycle() {
  auto& s = *impl_;
  // (4a) stored effector actions (scene, init, beam) in connection order.
  for (auto& a : s.agents)
    if (a->alive) s.pre_physics(*a);
  // (4b-d) physics.
  for (auto& f : s.fields)
    if (f.world && f.robots > 0) f.world->step();
  for (auto& a : s.agents)
    if (a->robot >= 0) ++a->steps_with_robot;
  s.time += nao::kCycle;
  // (4e) game control, then remove the dead (their robots go, their numbers are returned).
  s.game_control();
  for (auto& a : s.agents)
    if (!a->alive) s.remove_robot(*a);
  std::erase_if(s.agents, [](const auto& a) { return !a->alive; });
  // (5) sense frames for the next cycle; agents become unsynced.
  for (auto& a : s.agents) {
    ++a->generations;
    s.build_frame(*a);
    a->synced = false;
  }
  s.monitor_ready = false;
  if (s.cycle % 2 == 0 && s.monitor_enabled) s.build_monitor();
  ++s.cycle;
}

void Simulation::run_cycle() {
  begin_cycle();
  end_cycle();
}

std::string_view Simulation::sense_frame(AgentId agent) const {
  const AgentSlot* a = impl_->find(agent);
  return a ? std::string_view(a->sent_frame) : std::string_view();
}

bool Simulation::has_monitor_frame() const { return impl_->monitor_ready; }
std::string_view Simulation::monitor_frame() const { return impl_->monitor_text; }
void Simulation::set_monitor_enabled(bool enabled) { impl_->monitor_enabled = enabled; }

std::vector<AgentId> Simulation::take_dropped() {
  std::vector<AgentId> out;
  out.swap(impl_->dropped);
  return out;
}
bool Simulation::kill_requested() const { return impl_->kill; }

std::vector<AgentId> Simulation::agents() const {
  std::vector<AgentId> ids;
  for (const auto& a : impl_->agents)
    if (a->alive) ids.push_back(a->id);
  return ids;
}

std::optional<AgentInfo> Simulation::agent_info(AgentId agent) const {
  const AgentSlot* a = impl_->find(agent);
  if (a == nullptr) return std::nullopt;
  AgentInfo info;
  info.id = a->id;
  info.has_robot = a->robot >= 0;
  info.robot_type = a->robot_type;
  info.side = a->side;
  info.unum = a->unum;
  info.fallen = a->fall.fallen();
  info.on_ground = a->fall.on_ground();
  info.not_standing_cycles = a->fall.not_standing_cycles();
  info.on_ground_cycles = a->fall.on_ground_cycles();
  info.frames_built = a->frames_built;
  if (info.has_robot) info.torso = impl_->world_of(*a).torso_pose(a->robot);
  return info;
}

const GameState& Simulation::game() const { return impl_->game; }
double Simulation::time() const { return impl_->time; }
long Simulation::cycle() const { return impl_->cycle; }
const SimulationParams& Simulation::params() const { return impl_->params; }

}  // namespace gaitswarm::sim
