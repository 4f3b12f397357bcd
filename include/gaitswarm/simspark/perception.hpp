#pragma once
/// Typed server sense messages (agent port), both directions.
///
/// API overview
///   - `Perception` : everything a NAO senses in one frame, SI units (angles rad, angular rates
///     rad/s, lengths m, forces N; the wire uses degrees). Optional parts are std::optional;
///     which joints were present is kept.
///   - `decode_perception(text, out, doc)` : parses a server frame into `out` (reusing its
///     storage and the SexpDocument `doc`); unknown predicates are skipped. Returns a Status.
///     `parse_perception(text)` is the allocating convenience form.
///   - `format_perception(p)` / `append_perception(out, p)` : the server's exact text for `p`
///     (rcssserver3d 0.7.3 predicate order, spec 3.1; FRP rf between rlj5 and rlj6; 2-decimal
///     fixed numbers, "-0.00" for negative zero and tiny negatives; integers as integers;
///     `) (` inside predicates, `)(` between them). See objects are written in the order they
///     are stored. decode then format reproduces every recorded rcssserver3d frame byte-exact.
///   - `PlayMode` names (spec 7.1) and `TeamSide`.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "gaitswarm/nao/robot_model.hpp"
#include "gaitswarm/simspark/sexp.hpp"
#include "gaitswarm/simspark/status.hpp"

namespace gaitswarm::simspark {

/// Field side of a team, as the GS perceptor writes it ("left" / "right").
enum class TeamSide { Left, Right };
std::string_view team_side_name(TeamSide s) noexcept;  ///< "left" / "right"

/// Play modes of rcssserver3d 0.7.3 (index = monitor play_mode number).
enum class PlayMode {
  BeforeKickOff, KickOff_Left, KickOff_Right, PlayOn, KickIn_Left, KickIn_Right,
  corner_kick_left, corner_kick_right, goal_kick_left, goal_kick_right, offside_left,
  offside_right, GameOver, Goal_Left, Goal_Right, free_kick_left, free_kick_right,
  direct_free_kick_left, direct_free_kick_right, pass_left, pass_right,
};
inline constexpr int kPlayModeCount = 21;
std::string_view play_mode_name(PlayMode m) noexcept;
std::optional<PlayMode> parse_play_mode(std::string_view name) noexcept;

/// GS perceptor: `(GS [(unum N) (team left|right)] (sl L) (sr R) (t T) (pm MODE))`.
struct GameState {
  std::optional<int> unum;          ///< only in the one frame after team assignment
  std::optional<TeamSide> team;     ///< idem
  std::optional<int> score_left;    ///< sl
  std::optional<int> score_right;   ///< sr
  std::optional<double> game_time;  ///< t, s
  std::string play_mode;            ///< pm, verbatim (see parse_play_mode)
};

/// hear perceptor: `(hear [TEAM] TIME self|DIR MSG)`.
struct Heard {
  std::optional<std::string> team;  ///< speaker's team name (absent without message labels)
  double game_time = 0.0;           ///< s
  bool self = false;                ///< the listener itself spoke
  double direction = 0.0;           ///< rad, listener->speaker in the listener's team frame (0 if self)
  std::string message;
};

/// Foot force resistance perceptor names (type 4 adds the toes).
enum class FootSensor { RightFoot, LeftFoot, RightToe, LeftToe };  // rf lf rf1 lf1
inline constexpr int kFootSensorCount = 4;
std::string_view foot_sensor_name(FootSensor f) noexcept;

/// FRP: `(FRP (n rf) (c X Y Z) (f FX FY FZ))`, both in the foot body frame.
struct ForceResistance {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< c, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< f, N
};

/// Polar coordinates of a seen point (head frame).
struct Polar {
  double distance = 0.0;   ///< m
  double azimuth = 0.0;    ///< rad, 0 straight ahead, positive to the left
  double elevation = 0.0;  ///< rad, positive up
};

/// Static objects of the field (and the ball).
enum class Landmark { F1L, F2L, F1R, F2R, G1L, G2L, G1R, G2R, Ball };  // Ball is "B"
inline constexpr int kLandmarkCount = 9;
std::string_view landmark_name(Landmark l) noexcept;

struct SeenLandmark {
  Landmark id = Landmark::Ball;
  Polar pol;
};

/// Named parts of a seen robot.
enum class BodyPart { Head, RLowerArm, LLowerArm, RFoot, LFoot };
inline constexpr int kBodyPartCount = 5;
std::string_view body_part_name(BodyPart b) noexcept;

struct SeenPart {
  BodyPart part = BodyPart::Head;
  Polar pol;
};

/// `(P (team T) (id N) (head (pol ..)) ...)`; parts in wire order.
struct SeenPlayer {
  std::string team;
  int id = 0;
  std::array<SeenPart, kBodyPartCount> parts{};
  int part_count = 0;
  /// The part `b` if seen.
  const Polar* find(BodyPart b) const noexcept;
};

using SeenObject = std::variant<SeenLandmark, SeenPlayer>;

/// `(L (pol ..) (pol ..))`.
struct SeenLine {
  Polar begin;
  Polar end;
};

/// See perceptor (every 3rd frame). `objects` keep the wire order (landmarks and players are
/// grouped by owner in an order the server does not fix, spec 12.3).
struct Vision {
  std::vector<SeenObject> objects;
  std::optional<Eigen::Vector3d> mypos;    ///< head centre, team frame, m (training config only)
  std::optional<double> myorien;           ///< head heading, team frame, rad
  std::optional<Eigen::Vector3d> ballpos;  ///< ball centre, team frame, m
  std::vector<SeenLine> lines;
  /// The landmark `l` if seen.
  const Polar* find(Landmark l) const noexcept;
  void clear();
};

/// One decoded server sense message.
struct Perception {
  std::optional<double> time;                       ///< (time (now T)), s
  GameState game;                                   ///< GS (play_mode empty if absent)
  bool has_game = false;
  std::vector<Heard> heard;                         ///< 0..3 hear entries, wire order
  std::optional<Eigen::Vector3d> gyro;              ///< GYR torso, rad/s (wire deg/s)
  std::optional<Eigen::Vector3d> acc;               ///< ACC torso, m/s^2 (standing: 0 0 9.81)
  std::array<double, nao::kJointCount> joint_angle{};   ///< HJ, rad, by nao::Joint index
  std::array<bool, nao::kJointCount> joint_present{};  ///< which HJ were in the frame
  std::array<std::optional<ForceResistance>, kFootSensorCount> frp;  ///< by FootSensor
  std::optional<Vision> see;
  /// Elements dropped because they held a non-finite or unusable value: See objects, lines and
  /// ground-truth entries, hear entries, GS fields. The rest of the frame is kept.
  int dropped = 0;
  Status first_dropped;  ///< the first dropped element's error (code and byte offset)
  void note_dropped(Status s) noexcept {
    if (dropped++ == 0) first_dropped = s;
  }

  bool has_joint(nao::Joint j) const noexcept { return joint_present[static_cast<std::size_t>(j)]; }
  double angle(nao::Joint j) const noexcept { return joint_angle[static_cast<std::size_t>(j)]; }
  void set_angle(nao::Joint j, double rad) noexcept {
    joint_angle[static_cast<std::size_t>(j)] = rad;
    joint_present[static_cast<std::size_t>(j)] = true;
  }
  int joint_count() const noexcept;
  const std::optional<ForceResistance>& foot(FootSensor f) const noexcept {
    return frp[static_cast<std::size_t>(f)];
  }
  /// Resets to "nothing sensed" (keeps vector capacity).
  void clear();
};

/// Decodes a server sense frame into `out`, reusing `out`'s storage and `doc`.
/// Errors: sexp syntax errors, Errc::bad_number / bad_value / missing_field / bad_structure
/// with the offset of the offending element in the time, GYR, ACC, HJ and FRP perceptors, which
/// a controller cannot do without. An unusable See element, hear entry or GS field is dropped
/// alone and counted in `out.dropped` (see Perception::dropped). Unknown predicates and unknown
/// sub-elements are skipped. On error `out` holds what was decoded before the error.
Status decode_perception(std::string_view text, Perception& out, SexpDocument& doc);
/// Convenience form (allocates a document).
Expected<Perception> parse_perception(std::string_view text);

/// Appends the server's text for `p` to `out` (no framing).
void append_perception(std::string& out, const Perception& p);
/// The server's text for `p`.
std::string format_perception(const Perception& p);

/// Torso tilt from the accelerometer: angle between the measured specific force and the torso's
/// up axis, rad, in [0, pi]. Meaningful only when the robot is not accelerating much.
double tilt_from_acc(const Eigen::Vector3d& acc) noexcept;

}  // namespace gaitswarm::simspark
