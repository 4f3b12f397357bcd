#pragma once
/// Box-constrained mixed LCP of the Fast-mode stepper, in ODE's convention (ode/src/lcp.h):
/// find x and w = A x - b with lo <= x <= hi and, per row, x = lo and w >= 0, or x = hi and
/// w <= 0, or lo < x < hi and w = 0. A must be symmetric positive definite (every row carries a
/// CFM > 0), so the solution is unique; it is found by block principal pivoting on the free set
/// (Judice-Pires safeguard, then single pivots), which for these problems takes 1-3 dense solves.

#include <Eigen/Core>
#include <vector>

namespace gaitswarm::sim::detail {

/// Sparsity of a row matrix J: rows come in groups of consecutive rows that share their nonzero
/// columns (a contact's normal and friction rows; a hinge row alone, with one column). Group g
/// holds rows [row_begin[g], row_begin[g + 1]) and columns cols[col_begin[g] .. col_begin[g + 1])
/// in ascending order.
struct RowPattern {
  std::vector<int> cols;
  std::vector<int> col_begin{0};
  std::vector<int> row_begin{0};
  void clear() {
    cols.clear();
    col_begin.assign(1, 0);
    row_begin.assign(1, 0);
  }
  /// Closes a group of `rows` rows whose columns were appended to `cols` (sorted here).
  void close_group(int rows);
  int groups() const { return static_cast<int>(row_begin.size()) - 1; }
  /// One group per row, from J's nonzero entries.
  static RowPattern of(const Eigen::MatrixXd& j);
};

/// Series compliance between contact rows and the body they act on (Fast mode's lumped leg
/// compliance, world_fast.cpp): the rows of sole s act on a massless point that a soft tie of
/// CFM cfm[s] (isotropic) and right-hand side c[s] holds to the body, u_s = c[s] - cfm[s] x_tie,
/// so row i's velocity is J_i v + dir[i] . u_s, and the tie carries the rows' force:
/// u_s = c[s] + cfm[s] sum_i dir[i] x_i. All rows of a group share one sole (or none).
struct Soles {
  std::vector<int> of_row;           ///< per row: its sole, or -1
  std::vector<Eigen::Vector3d> dir;  ///< per row: its direction, world frame
  std::vector<double> cfm;           ///< per sole: the tie's CFM, m/s per N
  std::vector<Eigen::Vector3d> c;    ///< per sole: the tie's right-hand side, m/s
  void reset(int rows) {
    of_row.assign(static_cast<std::size_t>(rows), -1);
    dir.assign(static_cast<std::size_t>(rows), Eigen::Vector3d::Zero());
    cfm.clear();
    c.clear();
  }
  int count() const { return static_cast<int>(cfm.size()); }
};

/// Factorises the small SPD systems of the stepper (n ~ 28) as A = L^T L in place (Featherstone's
/// LTL: L lower triangular, eliminated from the last row up): reads the lower triangle of the
/// column-major `a` and leaves L there (the strict upper triangle is not touched). A joint-space
/// mass matrix with parents numbered before children, plus rows that couple a body with its
/// ancestors (motors, contacts), has no fill-in in this order, and the zero entries are skipped,
/// so the cost is sum over rows of (nonzeros)^2 instead of n^3 / 6; Eigen's dense LLT was a tenth
/// of a moving-NAO step. Any sparsity is allowed (fill-in is then just computed). Returns false
/// (a partly overwritten) if A is not positive definite.
bool ltl_in_place(Eigen::MatrixXd& a);
/// Solves L^T L x = b in place (b becomes x) with L from ltl_in_place.
void ltl_solve(const Eigen::MatrixXd& l, Eigen::VectorXd& b);

/// Solves the LCP; `x` holds the result (its input value is ignored). Returns the number of pivoting
/// iterations used, or -1 when the iteration limit was hit (x is then the last, clamped iterate).
int solve_box_lcp(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                  const Eigen::VectorXd& hi, Eigen::VectorXd& x);

/// The same LCP posed in velocity space, for rows that all have CFM > 0. With the joint-space
/// mass matrix H (n x n, SPD), p = H v_free (v_free: the velocity without constraint forces), rows
/// J (m x n) with right-hand sides c, CFM cfm and bounds lo, hi, and the step h, it finds the
/// new velocity v and the row forces x with
///   H v = p + h J^T x,   w = (J v - c) / h + (cfm / h) x,   box complementarity on (x, w).
/// That is solve_box_lcp's problem for A = J H^-1 J^T + cfm/h and b = (c - J v_free)/h (a free row
/// has w = 0, so x = (c - J v) / cfm, and H v = p + h J^T x is then the n x n SPD system
/// (H + h J^T diag(1/cfm) J) v = p + h J^T diag(1/cfm) c + h J_clamped^T x_clamped). Each pivot
/// therefore factors an n x n matrix (28 for a NAO) instead of an m x m one (m ~ 46 rows standing),
/// no H^-1 is formed, and a row costs only its nonzero columns (a hinge row has one). Returns the
/// iterations used, or -1 at the iteration limit (v, x from the last, clamped iterate).
///
/// With `soles`, each sole adds three massless coordinates u_s (its rows' velocity J_i v + dir_i .
/// u_s) held by its tie; they are eliminated per sole (a 3 x 3 Schur complement on the sole's
/// columns), so K keeps its size and sparsity. That is the box LCP of A = J H^-1 J^T +
/// (diag(cfm) + cfm_s D_s D_s^T) / h, b = (c - D_s c_s - J v_free) / h, D_s stacking the sole's
/// row directions.
int solve_velocity_lcp(const Eigen::MatrixXd& hm, const Eigen::VectorXd& p, const Eigen::MatrixXd& j,
                       const RowPattern& pattern, const Eigen::VectorXd& c, const Eigen::VectorXd& cfm, const Eigen::VectorXd& lo,
                       const Eigen::VectorXd& hi, double h, Eigen::VectorXd& v, Eigen::VectorXd& x,
                       const Soles* soles = nullptr);

}  // namespace gaitswarm::sim::detail
