// Training-profile check of a connected server (server_check.hpp).
#include "gaitswarm/simspark/server_check.hpp"

#include <span>

namespace gaitswarm::simspark {

namespace {

bool has_ground_truth(const Perception& p) { return p.see && p.see->mypos && p.see->myorien; }

std::string where(const Connection& c) { return c.options().host + ":" + std::to_string(c.options().port); }

}  // namespace

std::error_code check_training_server(Connection& c, ServerCheckResult& r, const ServerCheckOptions& o) {
  r = {};
  r.ground_truth = has_ground_truth(c.last_perception());
  const bool probe_sync = o.sync_mode && c.options().sync_mode;
  Perception p;
  const std::span<const AgentCommand> none;
  while (r.frames < o.max_frames) {
    if (auto ec = c.receive(p)) return ec;
    ++r.frames;
    r.ground_truth = r.ground_truth || has_ground_truth(p);
    if (probe_sync && !r.sync_mode) {
      // In sync mode the next frame needs our reply: nothing may come while we keep quiet.
      Perception extra;
      const std::error_code ec = c.receive(extra, o.sync_probe);
      if (ec && ec != Errc::timeout) return ec;
      r.sync_mode = ec == Errc::timeout;
      if (!ec) {
        ++r.frames;
        r.ground_truth = r.ground_truth || has_ground_truth(extra);
      }
    }
    if (auto ec = c.send(none)) return ec;
    if ((r.ground_truth || !o.ground_truth) && (r.sync_mode.has_value() || !probe_sync)) break;
  }
  if (o.ground_truth && !r.ground_truth) {
    r.problem = "the server at " + where(c) + " sends no ground truth (no mypos/myorien in See in " +
                std::to_string(r.frames) +
                " frames); start rcssserver3d in the training profile with scripts/rcssserver3d/launch "
                "(docs/rcssserver3d.md), or gaitswarm sim with --training";
  }
  if (probe_sync && r.sync_mode == false) {
    if (!r.problem.empty()) r.problem += "; and ";
    r.problem += "the server at " + where(c) +
                 " does not run in agent sync mode (a frame came without our (syn)); set $agentSyncMode = true "
                 "in its spark.rb or start it with scripts/rcssserver3d/launch (docs/rcssserver3d.md)";
  }
  return r.ok() ? std::error_code{} : make_error_code(Errc::not_training_profile);
}

}  // namespace gaitswarm::simspark
