#include "sim/world_fast_lcp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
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

/// The soles of solve_velocity_lcp, eliminated: per sole its coordinates' block Kuu (3 x 3), its
/// coupling B = K_qu on the columns its rows touch, and its right-hand side ru, gathered while K
/// is assembled (begin, free_row, clamped_row); then K -= B Kuu^-1 B^T and rhs -= B Kuu^-1 ru
/// (finish), and after the solve u = Kuu^-1 (ru - B^T v) (velocities).
class SoleElimination {
 public:
  void prepare(const Soles* soles, const RowPattern& pattern, int n) {
    soles_ = soles;
    count_ = soles == nullptr ? 0 : soles->count();
    if (count_ == 0) return;
    if (sole_.size() < static_cast<std::size_t>(count_)) sole_.resize(static_cast<std::size_t>(count_));
    for (int s = 0; s < count_; ++s) {
      Sole& so = sole_[static_cast<std::size_t>(s)];
      so.cols.clear();
      so.pos.assign(static_cast<std::size_t>(n), -1);
      for (int g = 0; g < pattern.groups(); ++g) {
        if (of_group(pattern, g) != s) continue;
        for (int q = pattern.col_begin[static_cast<std::size_t>(g)]; q < pattern.col_begin[static_cast<std::size_t>(g) + 1]; ++q) {
          const int col = pattern.cols[static_cast<std::size_t>(q)];
          if (so.pos[static_cast<std::size_t>(col)] >= 0) continue;
          so.pos[static_cast<std::size_t>(col)] = 0;
          so.cols.push_back(col);
        }
      }
      // The contacts of one body share their columns, so this is sorted already but for a second
      // body (a toe).
      if (!std::is_sorted(so.cols.begin(), so.cols.end())) std::sort(so.cols.begin(), so.cols.end());
      for (std::size_t q = 0; q < so.cols.size(); ++q) so.pos[static_cast<std::size_t>(so.cols[q])] = static_cast<int>(q);
      so.b.resize(3 * so.cols.size());
      so.bt.resize(3 * so.cols.size());
    }
  }
  int of_group(const RowPattern& pattern, int g) const {
    return count_ == 0 ? -1 : soles_->of_row[static_cast<std::size_t>(pattern.row_begin[static_cast<std::size_t>(g)])];
  }
  /// Each tie's own part: Kuu = (h / cfm_s) I, ru = (h / cfm_s) c_s, B = 0.
  void begin(double h) {
    for (int s = 0; s < count_; ++s) {
      Sole& so = sole_[static_cast<std::size_t>(s)];
      const double w = h / soles_->cfm[static_cast<std::size_t>(s)];
      so.kuu = w * Eigen::Matrix3d::Identity();
      so.ru = w * soles_->c[static_cast<std::size_t>(s)];
      std::fill(so.b.begin(), so.b.end(), 0.0);
    }
  }
  /// Free row i of sole s with weight w = h / cfm, right-hand side c and its J values jr on the
  /// group's columns gc[0..nc).
  void free_row(int s, int i, double w, double c, const double* jr, const int* gc, int nc) {
    Sole& so = sole_[static_cast<std::size_t>(s)];
    const Eigen::Vector3d wd = w * soles_->dir[static_cast<std::size_t>(i)];
    so.kuu.noalias() += wd * soles_->dir[static_cast<std::size_t>(i)].transpose();
    so.ru += c * wd;
    for (int q = 0; q < nc; ++q) {
      double* bp = so.b.data() + 3 * so.pos[static_cast<std::size_t>(gc[q])];
      bp[0] += jr[q] * wd.x();
      bp[1] += jr[q] * wd.y();
      bp[2] += jr[q] * wd.z();
    }
  }
  /// Clamped row i of sole s carrying the impulse h x.
  void clamped_row(int s, int i, double hx) {
    sole_[static_cast<std::size_t>(s)].ru += hx * soles_->dir[static_cast<std::size_t>(i)];
  }
  /// K -= B Kuu^-1 B^T (lower triangle), rhs -= B Kuu^-1 ru.
  void finish(Eigen::MatrixXd& k, Eigen::VectorXd& rhs) {
    double* kd = k.data();
    const Eigen::Index ld = k.rows();
    for (int s = 0; s < count_; ++s) {
      Sole& so = sole_[static_cast<std::size_t>(s)];
      // B Kuu^-1 B^T = (L^-1 B^T)^T (L^-1 B^T) with Kuu = L L^T.
      so.llt.compute(so.kuu);
      const Eigen::Vector3d kru = so.llt.solve(so.ru);
      const std::size_t nc = so.cols.size();
      for (std::size_t a = 0; a < nc; ++a) {
        const Eigen::Map<const Eigen::Vector3d> ba(so.b.data() + 3 * a);
        Eigen::Map<Eigen::Vector3d>(so.bt.data() + 3 * a) = so.llt.matrixL().solve(ba);
        rhs[so.cols[a]] -= ba.dot(kru);
      }
      for (std::size_t q = 0; q < nc; ++q) {
        const double* tq = so.bt.data() + 3 * q;
        double* kcol = kd + static_cast<Eigen::Index>(so.cols[q]) * ld;
        for (std::size_t a = q; a < nc; ++a) {
          const double* ta = so.bt.data() + 3 * a;
          kcol[so.cols[a]] -= ta[0] * tq[0] + ta[1] * tq[1] + ta[2] * tq[2];
        }
      }
    }
  }
  /// Each sole's u for the velocity v.
  void velocities(const Eigen::VectorXd& v) {
    for (int s = 0; s < count_; ++s) {
      Sole& so = sole_[static_cast<std::size_t>(s)];
      Eigen::Vector3d r = so.ru;
      for (std::size_t p = 0; p < so.cols.size(); ++p)
        r -= v[so.cols[p]] * Eigen::Map<const Eigen::Vector3d>(so.b.data() + 3 * p);
      so.u = so.llt.solve(r);
    }
  }
  /// Row i's share of the soles' velocity (0 for a row without a sole).
  double row_velocity(int i, int s) const {
    return s < 0 ? 0.0 : soles_->dir[static_cast<std::size_t>(i)].dot(sole_[static_cast<std::size_t>(s)].u);
  }

 private:
  struct Sole {
    std::vector<int> cols;   // the columns its rows touch, ascending
    std::vector<int> pos;    // column -> its index in cols, or -1
    std::vector<double> b;   // K_qu on those columns, 3 per column
    std::vector<double> bt;  // L^-1 B^T, 3 per column
    Eigen::Matrix3d kuu;
    Eigen::LLT<Eigen::Matrix3d> llt;  // of kuu
    Eigen::Vector3d ru, u;
  };
  const Soles* soles_ = nullptr;
  int count_ = 0;
  std::vector<Sole> sole_;
};

}  // namespace

bool ltl_in_place(Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  double* d = a.data();  // column-major: a(i, j) = d[i + j * n]
  std::vector<Eigen::Index> heap;
  Eigen::Index stack[64];
  Eigen::Index* nz = stack;
  if (n > 64) {
    heap.resize(static_cast<std::size_t>(n));
    nz = heap.data();
  }
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    const double dkk = d[k + k * n];
    if (!(dkk > 0.0)) return false;
    const double r = std::sqrt(dkk);
    d[k + k * n] = r;
    Eigen::Index count = 0;
    for (Eigen::Index i = 0; i < k; ++i) {
      double& lki = d[k + i * n];
      if (lki == 0.0) continue;
      lki /= r;
      nz[count++] = i;
    }
    // A(i, j) -= L(k, i) L(k, j) over the nonzeros of row k, lower triangle (j <= i).
    for (Eigen::Index p = 0; p < count; ++p) {
      const Eigen::Index i = nz[p];
      const double lki = d[k + i * n];
      for (Eigen::Index q = 0; q <= p; ++q) d[i + nz[q] * n] -= lki * d[k + nz[q] * n];
    }
  }
  return true;
}

void ltl_solve(const Eigen::MatrixXd& l, Eigen::VectorXd& b) {
  const Eigen::Index n = l.rows();
  for (Eigen::Index k = n - 1; k >= 0; --k) {  // L^T y = b, from the last row up
    const double y = b[k] / l(k, k);
    b[k] = y;
    if (y != 0.0)
      for (Eigen::Index i = 0; i < k; ++i) b[i] -= l(k, i) * y;
  }
  for (Eigen::Index k = 0; k < n; ++k) {  // L x = y
    double s = b[k];
    for (Eigen::Index i = 0; i < k; ++i) s -= l(k, i) * b[i];
    b[k] = s / l(k, k);
  }
}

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

void RowPattern::close_group(int rows) {
  const auto first = cols.begin() + col_begin.back();
  if (!std::is_sorted(first, cols.end())) std::sort(first, cols.end());  // a chain is sorted already
  col_begin.push_back(static_cast<int>(cols.size()));
  row_begin.push_back(row_begin.back() + rows);
}

RowPattern RowPattern::of(const Eigen::MatrixXd& j) {
  RowPattern pat;
  for (int i = 0; i < j.rows(); ++i) {
    for (int k = 0; k < j.cols(); ++k)
      if (j(i, k) != 0.0) pat.cols.push_back(k);
    pat.close_group(1);
  }
  return pat;
}

int solve_velocity_lcp(const Eigen::MatrixXd& hm, const Eigen::VectorXd& p, const Eigen::MatrixXd& j,
                       const RowPattern& pattern, const Eigen::VectorXd& c, const Eigen::VectorXd& cfm,
                       const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, double h, Eigen::VectorXd& v,
                       Eigen::VectorXd& x, const Soles* soles) {
  const int m = static_cast<int>(c.size());
  x.setZero(m);
  const auto at = [](const std::vector<int>& vec, int i) { return vec[static_cast<std::size_t>(i)]; };
  const int groups = pattern.groups();
  // Adds h J_i^T x_i of the clamped rows of group g to rhs.
  auto add_fixed = [&](int g, Eigen::VectorXd& rhs) {
    for (int i = at(pattern.row_begin, g); i < at(pattern.row_begin, g + 1); ++i) {
      if (x[i] == 0.0) continue;
      for (int q = at(pattern.col_begin, g); q < at(pattern.col_begin, g + 1); ++q)
        rhs[at(pattern.cols, q)] += h * x[i] * j(i, at(pattern.cols, q));
    }
  };
  thread_local Eigen::MatrixXd k_mat;
  thread_local Eigen::VectorXd rhs;
  thread_local std::vector<double> vals;
  Pivoting piv(m);
  const int max_iterations = 3 * m + 20;
  thread_local SoleElimination soles_out;
  soles_out.prepare(soles, pattern, static_cast<int>(hm.rows()));
  // K = H + h J_F^T diag(1/cfm) J_F (lower triangle only: the factorisation reads no more), and
  // the rhs; clamped rows get their bound.
  auto assemble = [&] {
    k_mat = hm;
    rhs = p;
    vals.resize(static_cast<std::size_t>(hm.rows()));  // a group has at most all the columns
    soles_out.begin(h);
    for (int g = 0; g < groups; ++g) {
      const int cb = at(pattern.col_begin, g);
      const int nc = at(pattern.col_begin, g + 1) - cb;
      const int sole = soles_out.of_group(pattern, g);
      for (int i = at(pattern.row_begin, g); i < at(pattern.row_begin, g + 1); ++i) {
        const Bound s = piv.state(i);
        if (s != Bound::Free) {
          x[i] = s == Bound::Lo ? lo[i] : hi[i];
          if (sole >= 0) soles_out.clamped_row(sole, i, h * x[i]);
          continue;
        }
        x[i] = 0.0;
        const double d = h / cfm[i];
        const int* gc = pattern.cols.data() + cb;
        double* jr = vals.data();
        double* kd = k_mat.data();
        const Eigen::Index ld = k_mat.rows();
        for (int q = 0; q < nc; ++q) jr[q] = j(i, gc[q]);
        for (int q = 0; q < nc; ++q) {
          const int cq = gc[q];
          const double dq = d * jr[q];
          rhs[cq] += dq * c[i];
          double* kcol = kd + static_cast<Eigen::Index>(cq) * ld;
          for (int r = q; r < nc; ++r) kcol[gc[r]] += dq * jr[r];
        }
        if (sole >= 0) soles_out.free_row(sole, i, d, c[i], jr, gc, nc);
      }
      add_fixed(g, rhs);
    }
    soles_out.finish(k_mat, rhs);
  };
  // v = K^-1 rhs for the K that `fill` puts in k_mat: positive definite in exact arithmetic; a
  // rounding breakdown of L^T L (which overwrites k_mat) goes to Eigen's LDLT of a fresh copy.
  auto solve = [&](const auto& fill) {
    fill();
    if (ltl_in_place(k_mat)) {
      v = rhs;
      ltl_solve(k_mat, v);
    } else {
      fill();
      v = k_mat.selfadjointView<Eigen::Lower>().ldlt().solve(rhs);
    }
  };
  for (int it = 0; it < max_iterations; ++it) {
    solve(assemble);
    soles_out.velocities(v);
    for (int g = 0; g < groups; ++g) {
      const int s = soles_out.of_group(pattern, g);
      for (int i = at(pattern.row_begin, g); i < at(pattern.row_begin, g + 1); ++i) {
        double jv = 0;
        for (int q = at(pattern.col_begin, g); q < at(pattern.col_begin, g + 1); ++q)
          jv += j(i, at(pattern.cols, q)) * v[at(pattern.cols, q)];
        jv += soles_out.row_velocity(i, s);
        if (piv.state(i) == Bound::Free) {
          x[i] = (c[i] - jv) / cfm[i];
          piv.check(i, x[i], 0.0, lo[i], hi[i]);
        } else {
          piv.check(i, x[i], (jv - c[i] + cfm[i] * x[i]) / h, lo[i], hi[i]);
        }
      }
    }
    if (piv.bad().empty()) return it + 1;
    piv.flip(x, lo);
  }
  // Iteration limit: clamp the forces and take the velocity they give.
  for (int i = 0; i < m; ++i) x[i] = std::fmin(std::fmax(x[i], lo[i]), hi[i]);
  rhs = p;
  for (int g = 0; g < groups; ++g) add_fixed(g, rhs);
  solve([&] { k_mat = hm; });
  return -1;
}

}  // namespace gaitswarm::sim::detail
