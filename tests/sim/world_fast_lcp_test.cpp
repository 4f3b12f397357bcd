// The fast stepper's linear algebra (world_fast_lcp.hpp): the box LCP, its velocity-space form
// and the L^T L factorisation, on random problems against dense references.
#include "sim/world_fast_lcp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <random>

namespace gaitswarm::sim {
namespace {

TEST(WorldFastLcp, SolvesRandomBoxProblems) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 50; ++trial) {
    const int m = 5 + trial % 30;
    Eigen::MatrixXd g(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) g(i, j) = n01(rng);
    const Eigen::MatrixXd a = g * g.transpose() + 0.1 * Eigen::MatrixXd::Identity(m, m);
    Eigen::VectorXd b(m), lo(m), hi(m), x;
    for (int i = 0; i < m; ++i) {
      b[i] = 3 * n01(rng);
      const int kind = i % 3;
      lo[i] = kind == 0 ? 0.0 : (kind == 1 ? -1.0 : -1e300);
      hi[i] = kind == 0 ? 1e300 : (kind == 1 ? 1.0 : 1e300);
    }
    ASSERT_GT(detail::solve_box_lcp(a, b, lo, hi, x), 0);
    const Eigen::VectorXd w = a * x - b;
    for (int i = 0; i < m; ++i) {
      EXPECT_GE(x[i], lo[i] - 1e-9);
      EXPECT_LE(x[i], hi[i] + 1e-9);
      if (x[i] > lo[i] + 1e-7 && x[i] < hi[i] - 1e-7) {
        EXPECT_NEAR(w[i], 0.0, 1e-7);
      }
      if (x[i] <= lo[i] + 1e-7 && lo[i] > -1e299) {
        EXPECT_GE(w[i], -1e-7);
      }
      if (x[i] >= hi[i] - 1e-7 && hi[i] < 1e299) {
        EXPECT_LE(w[i], 1e-7);
      }
    }
  }
}

/// A random velocity-space problem of trial `trial`: SPD H (n x n), sparse rows as a robot's
/// hinge rows (even rows, one unit column) and contact rows (odd rows), CFMs 1e-5..1e-2, a third
/// of the rows bounded below by 0, a third boxed in +-0.5.
struct RandomLcp {
  Eigen::MatrixXd hm, jm;
  Eigen::VectorXd c, cfm, lo, hi, p;
  RandomLcp(std::mt19937& rng, int trial) {
    std::normal_distribution<double> n01;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const int n = 8 + trial % 24;
    const int m = 4 + trial % 40;
    Eigen::MatrixXd g(n, n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) g(i, k) = n01(rng);
    hm = g * g.transpose() + 0.05 * Eigen::MatrixXd::Identity(n, n);
    jm = Eigen::MatrixXd::Zero(m, n);
    c.resize(m);
    cfm.resize(m);
    lo.resize(m);
    hi.resize(m);
    p.resize(n);
    for (int k = 0; k < n; ++k) p[k] = n01(rng);
    for (int i = 0; i < m; ++i) {
      if (i % 2 == 0) {
        jm(i, i % n) = 1.0;  // a hinge row
      } else {
        for (int k = 0; k < n; ++k)
          if (u01(rng) < 0.4) jm(i, k) = n01(rng);  // a contact row
      }
      c[i] = n01(rng);
      cfm[i] = std::pow(10.0, -5.0 + 3.0 * u01(rng));
      const int kind = i % 3;
      lo[i] = kind == 0 ? 0.0 : (kind == 1 ? -0.5 : -1e300);
      hi[i] = kind == 0 ? 1e300 : (kind == 1 ? 0.5 : 1e300);
    }
  }
  int rows() const { return static_cast<int>(c.size()); }
  /// The same problem as solve_box_lcp's: A = J H^-1 J^T + cfm/h, b = (c - J v_free)/h.
  void box(double h, const Eigen::LLT<Eigen::MatrixXd>& llt, Eigen::MatrixXd& a, Eigen::VectorXd& b) const {
    a = jm * llt.solve(jm.transpose());
    a.diagonal() += cfm / h;
    b = (c - jm * llt.solve(p)) / h;
  }
};

/// Counts the rows of x at an active bound.
int active_bounds(const RandomLcp& q, const Eigen::VectorXd& x) {
  int count = 0;
  for (int i = 0; i < q.rows(); ++i) {
    if (q.lo[i] > -1e299 && std::abs(x[i] - q.lo[i]) < 1e-12) ++count;
    if (q.hi[i] < 1e299 && std::abs(x[i] - q.hi[i]) < 1e-12) ++count;
  }
  return count;
}

// The velocity-space solver is the box LCP of A = J H^-1 J^T + cfm/h, b = (c - J v_free)/h with
// H v_free = p: on random problems (sparse rows as a robot's hinge and contact rows, some bounded)
// both give the same forces, and the velocity is v = v_free + h H^-1 J^T x.
TEST(WorldFastLcp, VelocitySpaceSolverMatchesTheBoxLcp) {
  std::mt19937 rng(11);
  const double h = 0.02;
  int bounded_active = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const RandomLcp q(rng, trial);
    Eigen::VectorXd v, x;
    ASSERT_GT(detail::solve_velocity_lcp(q.hm, q.p, q.jm, detail::RowPattern::of(q.jm), q.c, q.cfm, q.lo, q.hi, h, v, x), 0);
    const Eigen::LLT<Eigen::MatrixXd> llt(q.hm);
    Eigen::MatrixXd a;
    Eigen::VectorXd b, x_ref;
    q.box(h, llt, a, b);
    ASSERT_GT(detail::solve_box_lcp(a, b, q.lo, q.hi, x_ref), 0);
    const double scale = 1.0 + x_ref.cwiseAbs().maxCoeff();
    for (int i = 0; i < q.rows(); ++i) EXPECT_NEAR(x[i], x_ref[i], 1e-6 * scale) << "trial " << trial << " row " << i;
    bounded_active += active_bounds(q, x_ref);
    const Eigen::VectorXd v_ref = llt.solve(q.p) + h * llt.solve(q.jm.transpose() * x_ref);
    EXPECT_LT((v - v_ref).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + v_ref.cwiseAbs().maxCoeff())) << "trial " << trial;
  }
  EXPECT_GT(bounded_active, 20);  // the problems exercise the pivoting, not only free rows
}

// With soles (contact rows that act through a soft tie, world_fast_lcp.hpp): the same forces as the
// box LCP whose compliance couples the rows of a sole, A = J H^-1 J^T + (diag(cfm) + cfm_s D_s
// D_s^T) / h, b = (c - D_s c_s - J v_free) / h; the velocity is again v_free + h H^-1 J^T x.
TEST(WorldFastLcp, SolesCoupleTheirRowsThroughTheTiesCompliance) {
  std::mt19937 rng(23);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double h = 0.02;
  int bounded_active = 0;
  double coupling = 0;  // how far the soles moved the forces from the uncoupled problem's
  for (int trial = 0; trial < 60; ++trial) {
    const RandomLcp q(rng, trial);
    const int m = q.rows();
    detail::Soles soles;
    soles.reset(m);
    for (int s = 0; s < 2; ++s) {
      soles.cfm.push_back(std::pow(10.0, -5.0 + 2.0 * u01(rng)));
      soles.c.emplace_back(0.1 * n01(rng), 0.1 * n01(rng), 0.1 * n01(rng));
    }
    for (int i = 1; i < m; i += 2) {  // the contact rows, on sole 0, 1 or none
      const int s = static_cast<int>(u01(rng) * 3.0) - 1;
      soles.of_row[static_cast<std::size_t>(i)] = s;
      if (s >= 0) soles.dir[static_cast<std::size_t>(i)] = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    }
    Eigen::VectorXd v, x, v0, x0;
    const detail::RowPattern pattern = detail::RowPattern::of(q.jm);
    ASSERT_GT(detail::solve_velocity_lcp(q.hm, q.p, q.jm, pattern, q.c, q.cfm, q.lo, q.hi, h, v, x, &soles), 0);
    ASSERT_GT(detail::solve_velocity_lcp(q.hm, q.p, q.jm, pattern, q.c, q.cfm, q.lo, q.hi, h, v0, x0), 0);
    const Eigen::LLT<Eigen::MatrixXd> llt(q.hm);
    Eigen::MatrixXd a;
    Eigen::VectorXd b, x_ref;
    q.box(h, llt, a, b);
    for (int i = 0; i < m; ++i) {
      const int si = soles.of_row[static_cast<std::size_t>(i)];
      if (si < 0) continue;
      const Eigen::Vector3d& di = soles.dir[static_cast<std::size_t>(i)];
      b[i] -= di.dot(soles.c[static_cast<std::size_t>(si)]) / h;
      for (int k = 0; k < m; ++k)
        if (soles.of_row[static_cast<std::size_t>(k)] == si)
          a(i, k) += soles.cfm[static_cast<std::size_t>(si)] * di.dot(soles.dir[static_cast<std::size_t>(k)]) / h;
    }
    ASSERT_GT(detail::solve_box_lcp(a, b, q.lo, q.hi, x_ref), 0);
    const double scale = 1.0 + x_ref.cwiseAbs().maxCoeff();
    for (int i = 0; i < m; ++i) EXPECT_NEAR(x[i], x_ref[i], 1e-6 * scale) << "trial " << trial << " row " << i;
    bounded_active += active_bounds(q, x_ref);
    coupling = std::max(coupling, (x - x0).cwiseAbs().maxCoeff() / scale);
    const Eigen::VectorXd v_ref = llt.solve(q.p) + h * llt.solve(q.jm.transpose() * x_ref);
    EXPECT_LT((v - v_ref).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + v_ref.cwiseAbs().maxCoeff())) << "trial " << trial;
  }
  EXPECT_GT(bounded_active, 20);
  EXPECT_GT(coupling, 1e-2);  // the soles matter in these problems
}

// The stepper's own factorisation A = L^T L against Eigen's LLT on SPD matrices with the mass
// matrix's kind of sparsity (a dense 6 x 6 root block, sparse couplings: fill-in happens and must
// be computed), and its refusal of indefinite ones.
TEST(WorldFastLcp, LtlFactorisationMatchesEigenAndRefusesIndefiniteMatrices) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 6 + trial % 25;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k <= i; ++k)
        if (i < 6 || k < 6 || u(rng) > 0.6) b(i, k) = u(rng);
    const Eigen::MatrixXd a = b * b.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; ++i) rhs[i] = u(rng);
    Eigen::MatrixXd l = a;
    l.triangularView<Eigen::StrictlyUpper>().setConstant(7.0);  // must be ignored
    ASSERT_TRUE(detail::ltl_in_place(l));
    Eigen::VectorXd x = rhs;
    detail::ltl_solve(l, x);
    const Eigen::VectorXd ref = a.llt().solve(rhs);
    EXPECT_LT((x - ref).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + ref.cwiseAbs().maxCoeff())) << "trial " << trial;
    EXPECT_LT((a * x - rhs).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    const Eigen::MatrixXd lower = l.triangularView<Eigen::Lower>();
    EXPECT_LT((lower.transpose() * lower - a).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + a.cwiseAbs().maxCoeff()));
    EXPECT_EQ(l(0, n - 1), 7.0);
  }
  // A tree (parents before children, as the joint-space coordinates are numbered): A = L^T L with
  // L(k, i) != 0 only for ancestors i of k comes back as that L, and its zeros stay exact zeros.
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 28;
    std::vector<int> parent(n, -1);
    for (int k = 1; k < n; ++k) parent[static_cast<std::size_t>(k)] = std::uniform_int_distribution<int>(0, k - 1)(rng);
    Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) {
      l(k, k) = 1.0 + std::abs(u(rng));
      for (int i = parent[static_cast<std::size_t>(k)]; i >= 0; i = parent[static_cast<std::size_t>(i)]) l(k, i) = u(rng);
    }
    const Eigen::MatrixXd a = l.transpose() * l;
    Eigen::MatrixXd f = a;
    ASSERT_TRUE(detail::ltl_in_place(f));
    int zeros = 0;
    for (int k = 0; k < n; ++k)
      for (int i = 0; i <= k; ++i) {
        EXPECT_NEAR(f(k, i), l(k, i), 1e-10) << k << "," << i;
        if (l(k, i) == 0.0) {
          EXPECT_EQ(f(k, i), 0.0) << "fill-in at " << k << "," << i;
          ++zeros;
        }
      }
    EXPECT_GT(zeros, 0);
  }
  Eigen::MatrixXd indefinite(2, 2);
  indefinite << 1.0, 2.0, 2.0, 1.0;
  EXPECT_FALSE(detail::ltl_in_place(indefinite));
}

}  // namespace
}  // namespace gaitswarm::sim
