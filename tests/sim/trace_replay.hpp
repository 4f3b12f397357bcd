#pragma once
/// Replays an rcssserver3d trace (fixtures traces/NAME.jsonl) directly against sim::World with the
/// server's timing, and measures how far the World's perceptor values are from the recording.
///
/// Timing (fixtures README 6.2): frame k is the state after physics step k; frame 0 comes after
/// two steps of the freshly built robot; the reply to frame k (and a trainer command sent with it)
/// is applied before the step that produces frame k+2. init places the torso at the left team's
/// first slot (-14.2, 9.2, 0.4) yawed -90 deg; beam at (x, y, 0.4) with world yaw deg - 90 deg
/// (executed after the accelerometer sample, as the server does); trainer `move` puts the torso
/// centre at (x, y, z), upright, with the given world yaw.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitswarm/sim/world.hpp"

namespace gaitswarm::sim::testing {

/// A tiny S-expression tree: atoms have no children, lists have no atom text.
struct Sexp {
  std::string atom;
  std::vector<Sexp> items;
  bool is_atom() const { return items.empty() && !atom.empty(); }
  /// First item's atom of a list ("" otherwise).
  const std::string& head() const;
};

/// Parses a concatenation of S-expressions "(a b)(c (d e))". Throws std::runtime_error on
/// unbalanced parentheses.
std::vector<Sexp> parse_sexps(std::string_view text);

/// The perceptor values the fidelity comparison looks at, in SI-free wire units (degrees, m/s^2,
/// deg/s, N, m) so both sides are compared the way an agent sees them.
struct FrameValues {
  std::map<std::string, double> hj_deg;   ///< HJ name -> angle, deg
  std::array<double, 3> acc{};            ///< m/s^2, torso frame
  std::array<double, 3> gyr{};            ///< deg/s
  struct Frp {
    std::array<double, 3> c{};
    std::array<double, 3> f{};
  };
  std::map<std::string, Frp> frp;         ///< present feet only: rf lf rf1 lf1
  std::optional<std::array<double, 3>> mypos;  ///< head centre, team frame (vision frames only)
  std::optional<double> myorien_deg;
};

struct TraceRecord {
  int cycle = 0;
  std::string phase;
  std::optional<FrameValues> recv;  ///< null for the connect record
  std::string sent;
  std::string trainer;
};

/// Loads traces/NAME.jsonl. Throws std::runtime_error naming the file on a bad record.
std::vector<TraceRecord> load_trace(const std::string& path);

/// Extracts the perceptor values of one received frame.
FrameValues parse_frame(std::string_view frame);

/// The World's values at frame k, converted as rcssserver3d would print them (mypos / myorien
/// present on every frame; the comparison uses them where the recording has them).
FrameValues sense_values(const World& world, int robot);

struct ReplayResult {
  std::vector<TraceRecord> records;
  std::vector<FrameValues> sim;  ///< sim[i] pairs with records[i + 1] (records[0] is "connect")
  int robot_type = 0;
};

/// Replays a trace closed-loop-free: the recorded `sent` strings are what is applied.
ReplayResult replay_trace(const std::string& path, const WorldParams& params);
inline ReplayResult replay_trace(const std::string& path, PhysicsMode mode) {
  WorldParams params;
  params.physics = mode;
  return replay_trace(path, params);
}

/// Per-trace error summary (see docs/simulator.md "Fidelity").
struct TraceErrors {
  int frames = 0;
  double joint_max_deg = 0;        ///< max over frames and joints of |sim - rec|
  double joint_mean_deg = 0;
  double tilt_max_deg = 0;         ///< ACC-derived tilt, quasi-static frames (|a| in 0.8g..1.2g)
  double acc_max = 0;              ///< max |sim - rec| over ACC components, m/s^2
  double frp_max_abs = 0;          ///< max |fz sim - fz rec| where both present, N
  int frp_out_of_tol = 0;          ///< frames*feet with |dfz| > max(1 N, 10 %)
  int frp_out_of_twice_tol = 0;    ///< frames*feet with |dfz| > max(2 N, 20 %) (Fast mode's goal)
  bool finite = true;              ///< every simulated value finite
  int frp_presence_mismatch = 0;   ///< frames*feet present in one and not the other
  double mypos_max = 0;            ///< max |sim - rec| of mypos (vision frames), m
  double myorien_max_deg = 0;
  std::optional<double> fall_rec_s;  ///< first time head z < 0.35 (vision frames), s from frame 0
  std::optional<double> fall_sim_s;
  double final_pos_err = 0;        ///< |mypos sim - rec| at the last vision frame, m
  /// Index of the first frame where a joint error exceeded 1 deg (-1: never).
  int first_joint_divergence = -1;
};

/// Compares a replay with its recording; frames [from, to) (to < 0: all).
TraceErrors compare(const ReplayResult& r, int from = 0, int to = -1);

/// ACC-derived tilt of the torso z axis from vertical, deg.
double tilt_deg(const std::array<double, 3>& acc);

}  // namespace gaitswarm::sim::testing
