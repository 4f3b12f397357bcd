#pragma once
/// COM planning over many steps in one frame, Tao et al. 2021 Eqs. (14)-(15): the trajectory is
/// the concatenation (the sum of time-windowed terms) of single-support pieces (Eqs. 2-8, in the
/// support foot's frame) and double-support pieces (Eqs. 9-13), all mapped to the plan frame.
/// Consecutive pieces share position and velocity at their joints by construction.

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "gaitswarm/walk_engine/footstep_planner.hpp"
#include "gaitswarm/walk_engine/lipm.hpp"
#include "gaitswarm/walk_engine/parameters.hpp"

namespace gaitswarm::walk_engine {

/// Planned COM at one instant, plan frame (x forward, y left), SI.
struct ComSample {
  Eigen::Vector2d pos{0, 0};
  Eigen::Vector2d vel{0, 0};
  Eigen::Vector2d acc{0, 0};
  Eigen::Vector2d zmp{0, 0};  ///< Eq. (2) in single support; Eq. (1) of the planned COM otherwise
};

/// Position and velocity of the COM, plan frame.
struct ComState {
  Eigen::Vector2d pos{0, 0};
  Eigen::Vector2d vel{0, 0};
};

/// One single-support piece: x and y of Eq. (3) in the frame of the support foot.
struct SingleSupportPiece {
  Pose2 frame;
  SingleSupportAxis x, y;
  ComState state(double t) const;
};

/// Boundary design of single support (docs/walk_engine.md): on support foot `support`, coming from
/// `previous` (the swing foot's lift-off pose) and going to `next` (its touch-down pose).
/// x: ZMP heel to toe (zmp_heel..zmp_toe, scaled down for short steps), x(0) = com_next * x_prev,
/// x(T_s) = com_next * x_next (support-foot frame). y: ZMP zmp_offset inward of the foot centre,
/// COM peak com_max from the midline, x(0), x(T_s) from the cosh solution of Eq. (3).
SingleSupportPiece plan_single_support(const WalkParameters& p, const Pose2& previous, const Pose2& support,
                                       const Pose2& next);

class ComTrajectory {
 public:
  explicit ComTrajectory(double height) : height_(height) {}
  /// LIPM height z_c for the ZMP of Eq. (1) from now on (a parameter switch), m.
  void set_height(double height) { height_ = height; }

  /// Appends a single-support piece starting at the current end time. Its start state must be
  /// the current end state (throws std::logic_error if position differs by > 1 mm) unless the
  /// trajectory is empty.
  void append_single_support(const SingleSupportPiece& piece);
  /// Appends a double support (Eqs. 9-13, DoubleSupportAxis::connect per axis, in `frame`) from the
  /// current end state to `end` in `duration` s.
  void append_double_support(const Pose2& frame, const ComState& end, double duration);
  /// Appends a rest at `pos` (velocity 0) lasting `duration`; used before the first step.
  void append_rest(const Eigen::Vector2d& pos, double duration);

  /// Sample at absolute time `t` (s); clamps to the covered interval.
  ComSample sample(double t) const;
  double start_time() const;
  double end_time() const { return end_time_; }
  ComState end_state() const;
  bool empty() const { return pieces_.empty(); }
  /// Forgets pieces that end before `t`.
  void drop_before(double t);
  /// Removes everything and restarts the clock at `t`.
  void reset(double t);

 private:
  struct Piece {
    enum class Kind { Single, Double, Rest } kind;
    double t0, duration;
    Pose2 frame;
    std::optional<SingleSupportPiece> single;   // Kind::Single
    std::optional<DoubleSupportAxis> dx, dy;    // Kind::Double
    Eigen::Vector2d rest{0, 0};                 // Kind::Rest
  };
  ComSample sample_piece(const Piece& p, double t) const;
  double height_;
  double end_time_ = 0;
  std::deque<Piece> pieces_;
};

}  // namespace gaitswarm::walk_engine
