// Replays every rcssserver3d trace of a fixture directory against sim::World in both physics
// modes, prints the per-trace errors (the tables of docs/simulator.md "Fidelity") and, with
// --csv DIR, writes one CSV per trace and mode for bench/sim/plot_fidelity.sh.
//
// usage: gaitswarm_sim_fidelity_report [FIXTURES_DIR] [--csv DIR] [--exact | --fast]
//                                      [--no-contact-drift] [--no-exact-falls] [--no-leg-compliance]
// --no-contact-drift turns off Fast mode's contact drift correction, --no-exact-falls its hand-off
// of falling robots to dWorldStep, --no-leg-compliance the legs' soft hinge rows within the step
// (to measure what each does).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sim/trace_replay.hpp"

namespace fs = std::filesystem;
using namespace gaitswarm::sim;
using namespace gaitswarm::sim::testing;

namespace {

void write_csv(const ReplayResult& r, const fs::path& file) {
  std::ofstream out(file);
  out << "frame rec_knee sim_knee rec_tilt sim_tilt rec_fz_rf sim_fz_rf rec_fz_lf sim_fz_lf rec_z sim_z "
         "rec_ankle sim_ankle rec_accz sim_accz\n";
  for (std::size_t k = 0; k < r.sim.size(); ++k) {
    const auto& rec = *r.records[k + 1].recv;
    const auto& sim = r.sim[k];
    auto fz = [](const FrameValues& v, const char* f) {
      auto it = v.frp.find(f);
      return it == v.frp.end() ? std::string("nan") : std::to_string(it->second.f[2]);
    };
    auto hj = [](const FrameValues& v, const char* j) {
      auto it = v.hj_deg.find(j);
      return it == v.hj_deg.end() ? 0.0 : it->second;
    };
    out << k << ' ' << hj(rec, "llj4") << ' ' << hj(sim, "llj4") << ' ' << tilt_deg(rec.acc) << ' '
        << tilt_deg(sim.acc) << ' ' << fz(rec, "rf") << ' ' << fz(sim, "rf") << ' ' << fz(rec, "lf") << ' '
        << fz(sim, "lf") << ' ' << (rec.mypos ? std::to_string((*rec.mypos)[2]) : std::string("nan")) << ' '
        << (*sim.mypos)[2] << ' ' << hj(rec, "llj5") << ' ' << hj(sim, "llj5") << ' ' << rec.acc[2] << ' '
        << sim.acc[2] << '\n';
  }
}

std::string opt(const std::optional<double>& v) {
  char b[32];
  if (!v) return "-";
  std::snprintf(b, sizeof b, "%.2f", *v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path dir = GAITSWARM_FIXTURES_DIR;
  std::optional<fs::path> csv;
  std::vector<PhysicsMode> modes{PhysicsMode::Exact, PhysicsMode::Fast};
  bool contact_drift = true, exact_falls = true, leg_compliance = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--csv" && i + 1 < argc)
      csv = argv[++i];
    else if (a == "--exact")
      modes = {PhysicsMode::Exact};
    else if (a == "--fast")
      modes = {PhysicsMode::Fast};
    else if (a == "--no-contact-drift")
      contact_drift = false;
    else if (a == "--no-exact-falls")
      exact_falls = false;
    else if (a == "--no-leg-compliance")
      leg_compliance = false;
    else
      dir = a;
  }
  std::vector<fs::path> traces;
  for (const auto& e : fs::directory_iterator(dir / "traces"))
    if (e.path().extension() == ".jsonl") traces.push_back(e.path());
  std::sort(traces.begin(), traces.end());
  if (csv) fs::create_directories(*csv);
  std::printf("| trace | mode | joint max / mean deg | first >1deg frame | tilt max deg | ACC max | FRP fz max N | FRP out of tol | FRP presence mismatch | mypos max m | myorien max deg | fall rec / sim s | final pos err m |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& t : traces) {
    for (PhysicsMode mode : modes) {
      WorldParams params;
      params.physics = mode;
      params.fast_contact_drift = contact_drift;
      params.fast_exact_falls = exact_falls;
      params.fast_leg_compliance = leg_compliance;
      const auto r = replay_trace(t.string(), params);
      const auto e = compare(r);
      const char* m = mode == PhysicsMode::Exact ? "exact" : "fast";
      std::printf("| %s | %s | %.2f / %.3f | %d | %.2f | %.2f | %.2f | %d | %d | %.3f | %.2f | %s / %s | %.3f |\n",
                  t.stem().c_str(), m, e.joint_max_deg, e.joint_mean_deg, e.first_joint_divergence, e.tilt_max_deg,
                  e.acc_max, e.frp_max_abs, e.frp_out_of_tol, e.frp_presence_mismatch, e.mypos_max,
                  e.myorien_max_deg, opt(e.fall_rec_s).c_str(), opt(e.fall_sim_s).c_str(), e.final_pos_err);
      if (csv) write_csv(r, *csv / (t.stem().string() + "_" + m + ".csv"));
    }
  }
  return 0;
}
