#include "sim/world_fast_lcp.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

namespace gaitswarm::sim::detail {
namespace {

enum class Bound : char { Free, Lo, Hi };

constexpr double kTol = 1e-10;

/// Block principal pivoting bookkeeping shared by both solvers: flips the rows in `bad` (free rows
/// outside their box go to the bound they crossed, clamped rows with the wrong w sign become
/// free); after three rounds without fewer infeasible rows, only the last one (Murty's rule).
class Pivoting {
 public:
  explicit Pivoting(int m) : state_(static_cast<std::size_t>(m), Bound::Free), best_(m + 1) {}
  Bound state(int i) const { return state_[static_cast<std::size_t>(i)]; }
  std::vector<int>& bad() { return bad_; }
  /// Checks row i: x its force, w its residual.
  void check(int i, double x, double w, double lo, double hi) {
    const Bound s = state(i);
    if (s == Bound::Free) {
      if (x < lo - kTol || x > hi + kTol) bad_.push_back(i);
    } else if ((s == Bound::Lo && w < -kTol) || (s == Bound::Hi && w > kTol)) {
      bad_.push_back(i);
    }
  }
  void flip(const Eigen::VectorXd& x, const Eigen::VectorXd& lo) {
    const int count = static_cast<int>(bad_.size());
    if (count < best_) {
      best_ = count;
      strikes_ = 3;
    } else if (strikes_ > 0) {
      --strikes_;
    } else {
      bad_.erase(bad_.begin(), bad_.end() - 1);
    }
    for (int i : bad_) {
      auto& s = state_[static_cast<std::size_t>(i)];
      if (s == Bound::Free)
        s = x[i] < lo[i] ? Bound::Lo : Bound::Hi;
      else
        s = Bound::Free;
    }
    bad_.clear();
  }

 private:
  std::vector<Bound> state_;
  std::vector<int> bad_;
  int best_;
  int strikes_ = 3;
};

}  // namespace

int solve_box_lcp(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                  const Eigen::VectorXd& hi, Eigen::VectorXd& x) {
  const int m = static_cast<int>(b.size());
  x.setZero(m);
  if (m == 0) return 0;
  Pivoting piv(m);
  std::vector<int> free_rows;
  free_rows.reserve(static_cast<std::size_t>(m));
  Eigen::MatrixXd aff;
  Eigen::VectorXd rhs;
  Eigen::LLT<Eigen::MatrixXd> llt;
  const int max_iterations = 3 * m + 20;
  for (int it = 0; it < max_iterations; ++it) {
    free_rows.clear();
    for (int i = 0; i < m; ++i) {
      const Bound s = piv.state(i);
      if (s == Bound::Free)
        free_rows.push_back(i);
      else
        x[i] = s == Bound::Lo ? lo[i] : hi[i];
    }
    const int nf = static_cast<int>(free_rows.size());
    aff.resize(nf, nf);
    rhs.resize(nf);
    for (int r = 0; r < nf; ++r) {
      const int i = free_rows[static_cast<std::size_t>(r)];
      double v = b[i];
      for (int j = 0; j < m; ++j)
        if (piv.state(j) != Bound::Free) v -= a(i, j) * x[j];
      rhs[r] = v;
      for (int c = 0; c < nf; ++c) aff(r, c) = a(i, free_rows[static_cast<std::size_t>(c)]);
    }
    if (nf > 0) {
      llt.compute(aff);
      const Eigen::VectorXd xf = llt.solve(rhs);
      for (int r = 0; r < nf; ++r) x[free_rows[static_cast<std::size_t>(r)]] = xf[r];
    }
    for (int i = 0; i < m; ++i)
      piv.check(i, x[i], piv.state(i) == Bound::Free ? 0.0 : a.row(i).dot(x) - b[i], lo[i], hi[i]);
    if (piv.bad().empty()) return it + 1;
    piv.flip(x, lo);
  }
  for (int i = 0; i < m; ++i) x[i] = std::fmin(std::fmax(x[i], lo[i]), hi[i]);
  return -1;
}

int solve_velocity_lcp(const Eigen::MatrixXd& hm, const Eigen::VectorXd& p, const Eigen::MatrixXd& j,
                       const Eigen::VectorXd& c, const Eigen::VectorXd& cfm, const Eigen::VectorXd& lo,
                       const Eigen::VectorXd& hi, double h, Eigen::VectorXd& v, Eigen::VectorXd& x) {
  const int m = static_cast<int>(c.size());
  const int n = static_cast<int>(p.size());
  x.setZero(m);
  // Nonzero columns of every row (contact rows touch the root and one chain, hinge rows one column).
  thread_local std::vector<int> nz;
  thread_local std::vector<int> nz_begin;
  nz.clear();
  nz_begin.assign(static_cast<std::size_t>(m) + 1, 0);
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < n; ++k)
      if (j(i, k) != 0.0) nz.push_back(k);
    nz_begin[static_cast<std::size_t>(i) + 1] = static_cast<int>(nz.size());
  }
  auto row_dot = [&](int i, const Eigen::VectorXd& y) {
    double s = 0;
    for (int q = nz_begin[static_cast<std::size_t>(i)]; q < nz_begin[static_cast<std::size_t>(i) + 1]; ++q)
      s += j(i, nz[static_cast<std::size_t>(q)]) * y[nz[static_cast<std::size_t>(q)]];
    return s;
  };
  thread_local Eigen::MatrixXd k_mat;
  thread_local Eigen::VectorXd rhs;
  thread_local Eigen::LLT<Eigen::MatrixXd> llt;
  Pivoting piv(m);
  const int max_iterations = 3 * m + 20;
  for (int it = 0; it < max_iterations; ++it) {
    k_mat = hm;
    rhs = p;
    for (int i = 0; i < m; ++i) {
      const Bound s = piv.state(i);
      const int b0 = nz_begin[static_cast<std::size_t>(i)];
      const int b1 = nz_begin[static_cast<std::size_t>(i) + 1];
      if (s == Bound::Free) {
        const double d = h / cfm[i];
        for (int q = b0; q < b1; ++q) {
          const int cq = nz[static_cast<std::size_t>(q)];
          const double jq = d * j(i, cq);
          rhs[cq] += jq * c[i];
          for (int r = b0; r < b1; ++r) {
            const int cr = nz[static_cast<std::size_t>(r)];
            k_mat(cr, cq) += jq * j(i, cr);
          }
        }
      } else {
        x[i] = s == Bound::Lo ? lo[i] : hi[i];
        for (int q = b0; q < b1; ++q) rhs[nz[static_cast<std::size_t>(q)]] += h * x[i] * j(i, nz[static_cast<std::size_t>(q)]);
      }
    }
    llt.compute(k_mat);
    v = llt.solve(rhs);
    for (int i = 0; i < m; ++i) {
      const double jv = row_dot(i, v);
      if (piv.state(i) == Bound::Free) {
        x[i] = (c[i] - jv) / cfm[i];
        piv.check(i, x[i], 0.0, lo[i], hi[i]);
      } else {
        piv.check(i, x[i], (jv - c[i] + cfm[i] * x[i]) / h, lo[i], hi[i]);
      }
    }
    if (piv.bad().empty()) return it + 1;
    piv.flip(x, lo);
  }
  // Iteration limit: clamp the forces and take the velocity they give.
  rhs = p;
  for (int i = 0; i < m; ++i) {
    x[i] = std::fmin(std::fmax(x[i], lo[i]), hi[i]);
    for (int q = nz_begin[static_cast<std::size_t>(i)]; q < nz_begin[static_cast<std::size_t>(i) + 1]; ++q)
      rhs[nz[static_cast<std::size_t>(q)]] += h * x[i] * j(i, nz[static_cast<std::size_t>(q)]);
  }
  llt.compute(hm);
  v = llt.solve(rhs);
  return -1;
}

}  // namespace gaitswarm::sim::detail
