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

// The velocity-space solver is the box LCP of A = J H^-1 J^T + cfm/h, b = (c - J v_free)/h with
// H v_free = p: on random problems (sparse rows as a robot's hinge and contact rows, some bounded)
// both give the same forces, and the velocity is v = v_free + h H^-1 J^T x.
TEST(WorldFastLcp, VelocitySpaceSolverMatchesTheBoxLcp) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double h = 0.02;
  int bounded_active = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 8 + trial % 24;
    const int m = 4 + trial % 40;
    Eigen::MatrixXd g(n, n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) g(i, k) = n01(rng);
    const Eigen::MatrixXd hm = g * g.transpose() + 0.05 * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd jm = Eigen::MatrixXd::Zero(m, n);
    Eigen::VectorXd c(m), cfm(m), lo(m), hi(m), p(n);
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
    Eigen::VectorXd v, x;
    ASSERT_GT(detail::solve_velocity_lcp(hm, p, jm, detail::RowPattern::of(jm), c, cfm, lo, hi, h, v, x), 0);
    const Eigen::LLT<Eigen::MatrixXd> llt(hm);
    const Eigen::VectorXd v_free = llt.solve(p);
    Eigen::MatrixXd a = jm * llt.solve(jm.transpose());
    a.diagonal() += cfm / h;
    const Eigen::VectorXd b = (c - jm * v_free) / h;
    Eigen::VectorXd x_ref;
    ASSERT_GT(detail::solve_box_lcp(a, b, lo, hi, x_ref), 0);
    const double scale = 1.0 + x_ref.cwiseAbs().maxCoeff();
    for (int i = 0; i < m; ++i) {
      EXPECT_NEAR(x[i], x_ref[i], 1e-6 * scale) << "trial " << trial << " row " << i;
      if (lo[i] > -1e299 && std::abs(x_ref[i] - lo[i]) < 1e-12) ++bounded_active;
      if (hi[i] < 1e299 && std::abs(x_ref[i] - hi[i]) < 1e-12) ++bounded_active;
    }
    const Eigen::VectorXd v_ref = v_free + h * llt.solve(jm.transpose() * x_ref);
    EXPECT_LT((v - v_ref).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + v_ref.cwiseAbs().maxCoeff())) << "trial " << trial;
  }
  EXPECT_GT(bounded_active, 20);  // the problems exercise the pivoting, not only free rows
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
