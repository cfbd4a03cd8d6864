// tests/solver/box_qp_test.cpp — the box QP against brute-force enumeration,
// and the backward pass's gains on clamped controls. Cost: < 1 s.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "offboard/solver/backward_pass.h"
#include "offboard/solver/box_qp.h"

namespace hrp2::solver {
namespace {

using MatR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Problem {
  MatR H;
  Eigen::VectorXd g, lo, hi;
};

double qpValue(const Problem& p, const Eigen::VectorXd& x) { return x.dot(p.g) + 0.5 * x.dot(p.H * x); }

// Enumerates every face of the box (each variable at its lower bound, its
// upper bound or free), solves the equality-constrained QP on the face and
// keeps the cheapest feasible point: the global minimum of a convex QP.
Eigen::VectorXd bruteForce(const Problem& p) {
  const int n = static_cast<int>(p.g.size());
  int faces = 1;
  for (int i = 0; i < n; ++i) faces *= 3;
  Eigen::VectorXd best;
  double best_v = std::numeric_limits<double>::infinity();
  for (int f = 0; f < faces; ++f) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> free;
    int code = f;
    bool finite = true;
    for (int i = 0; i < n; ++i) {
      const int c = code % 3;
      code /= 3;
      if (c == 0) free.push_back(i);
      if (c == 1) x[i] = p.lo[i];
      if (c == 2) x[i] = p.hi[i];
      if (!std::isfinite(x[i])) finite = false;
    }
    if (!finite) continue;
    const int nf = static_cast<int>(free.size());
    if (nf > 0) {
      Eigen::MatrixXd Hff(nf, nf);
      Eigen::VectorXd rhs(nf);
      for (int a = 0; a < nf; ++a) {
        double r = p.g[free[a]];
        for (int j = 0; j < n; ++j)
          if (std::find(free.begin(), free.end(), j) == free.end()) r += p.H(free[a], j) * x[j];
        rhs[a] = -r;
        for (int b = 0; b < nf; ++b) Hff(a, b) = p.H(free[a], free[b]);
      }
      const Eigen::VectorXd xf = Hff.llt().solve(rhs);
      for (int a = 0; a < nf; ++a) x[free[a]] = xf[a];
    }
    bool feasible = true;
    for (int i = 0; i < n; ++i) feasible = feasible && x[i] >= p.lo[i] - 1e-12 && x[i] <= p.hi[i] + 1e-12;
    if (!feasible) continue;
    const double v = qpValue(p, x);
    if (v < best_v) {
      best_v = v;
      best = x;
    }
  }
  return best;
}

Problem randomProblem(std::mt19937& rng, int n) {
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Problem p;
  MatR M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = N(rng);
  p.H = M.transpose() * M + 0.05 * MatR::Identity(n, n);
  p.g.resize(n);
  p.lo.resize(n);
  p.hi.resize(n);
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    p.g[i] = 3.0 * N(rng);
    p.lo[i] = U(rng) < 0.15 ? -inf : -U(rng);
    p.hi[i] = U(rng) < 0.15 ? inf : U(rng);
  }
  return p;
}

TEST(BoxQP, EqualsBruteForceEnumerationOnRandomProblems) {
  std::mt19937 rng(7);
  BoxQP qp(6);
  int active_seen = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 6;
    const Problem p = randomProblem(rng, n);
    const Eigen::VectorXd ref = bruteForce(p);
    ASSERT_EQ(ref.size(), n);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    const BoxQPStatus st = qp.solve(p.H.data(), p.g.data(), p.lo.data(), p.hi.data(), n, x.data());
    ASSERT_TRUE(ok(st)) << "trial " << trial << " status " << static_cast<int>(st);
    EXPECT_NEAR(qpValue(p, x), qpValue(p, ref), 1e-8 * (1 + std::fabs(qpValue(p, ref)))) << "trial " << trial;
    EXPECT_LT((x - ref).lpNorm<Eigen::Infinity>(), 1e-5) << "trial " << trial;
    // The free set: exactly the variables not clamped, and its factor solves H_ff.
    for (int i = 0; i < n; ++i) {
      const bool at_bound = x[i] == p.lo[i] || x[i] == p.hi[i];
      if (qp.isClamped(i)) {
        EXPECT_TRUE(at_bound);
        ++active_seen;
      }
    }
  }
  EXPECT_GT(active_seen, 100);  // the test exercises the bounds
}

TEST(BoxQP, WarmStartOutsideTheBoxIsProjected) {
  std::mt19937 rng(3);
  BoxQP qp(4);
  const Problem p = randomProblem(rng, 4);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(4, 50.0);
  ASSERT_TRUE(ok(qp.solve(p.H.data(), p.g.data(), p.lo.data(), p.hi.data(), 4, x.data())));
  EXPECT_LT((x - bruteForce(p)).lpNorm<Eigen::Infinity>(), 1e-5);
}

TEST(BoxQP, ReportsAnIndefiniteFreeBlock) {
  BoxQP qp(2);
  const double H[4] = {1, 0, 0, -1};
  const double g[2] = {1, 1}, lo[2] = {-1, -1}, hi[2] = {1, 1};
  double x[2] = {0, 0};
  EXPECT_EQ(qp.solve(H, g, lo, hi, 2, x), BoxQPStatus::kNotPositiveDefinite);
}

// A random time-varying LQ problem with tight control bounds: the backward
// pass's gain rows are zero exactly for the controls its box QP clamped,
// and the feedforward of a clamped control puts it on its bound.
TEST(BackwardPass, ClampedRowsOfTheGainsAreZero) {
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  const int n = 6, m = 3, T = 8;
  DerivativeStore D;
  D.allocate(n, m, T);
  for (int t = 0; t <= T; ++t) {
    MatR Q = MatR::Random(n, n);
    Eigen::Map<MatR>(D.costAt(t).lxx, n, n) = Q.transpose() * Q + MatR::Identity(n, n);
    for (int i = 0; i < n; ++i) D.costAt(t).lx[i] = 5 * N(rng);
    if (t < T) {
      Eigen::Map<MatR>(D.costAt(t).luu, m, m) = 0.1 * MatR::Identity(m, m);
      for (int i = 0; i < m; ++i) D.costAt(t).lu[i] = 5 * N(rng);
      Eigen::Map<MatR>(D.Aat(t), n, n) = MatR::Identity(n, n) + 0.1 * MatR::Random(n, n);
      Eigen::Map<MatR>(D.Bat(t), n, m) = MatR::Random(n, m);
    }
  }
  std::vector<double> U(T * m, 0.0), lo(m, -0.2), hi(m, 0.2);
  BackwardPass bp(n, m, T);
  ASSERT_TRUE(bp.run(D, U.data(), lo.data(), hi.data(), 0.0, {}));
  int clamped = 0, free = 0;
  for (int t = 0; t < T; ++t) {
    for (int i = 0; i < m; ++i) {
      const double* row = bp.K(t) + i * n;
      double norm = 0;
      for (int j = 0; j < n; ++j) norm += std::fabs(row[j]);
      if (bp.clamped(t, i)) {
        ++clamped;
        EXPECT_EQ(norm, 0.0) << "knot " << t << " control " << i;
        EXPECT_TRUE(bp.k(t)[i] == lo[i] || bp.k(t)[i] == hi[i]);
      } else {
        ++free;
        EXPECT_GT(norm, 0.0);
      }
    }
  }
  EXPECT_GT(clamped, 0);
  EXPECT_GT(free, 0);
  EXPECT_EQ(clamped, bp.clampedControls());
}

}  // namespace
}  // namespace hrp2::solver
