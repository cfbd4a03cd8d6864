// tests/solver/lq_test.cpp — on a linear-quadratic problem one iteration of
// the solver equals the discrete Riccati solution. Cost: < 1 s.
//
// The plant is a MuJoCo model that is exactly linear: three nested slide
// joints without gravity or contacts (one axis oblique, so the mass matrix
// couples them), a spring and dampers, two motors, semi-implicit Euler.
// The cost (posture to a target, velocities, controls) is quadratic. The
// reference solution is computed here, independently, by the affine
// discrete Riccati recursion on A, B.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "offboard/cost/cost_function.h"
#include "offboard/cost/joint_terms.h"
#include "offboard/solver/ilqr.h"

namespace hrp2::solver {
namespace {

using MatR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Eigen::VectorXd;

constexpr const char* kLinearXml = R"(
<mujoco>
  <option timestep="0.05" gravity="0 0 0" integrator="Euler"/>
  <worldbody>
    <body name="a">
      <joint name="x" type="slide" axis="1 0 0" damping="0.3"/>
      <geom type="sphere" size="0.1" mass="1" contype="0" conaffinity="0"/>
      <body name="b">
        <joint name="y" type="slide" axis="0 1 0"/>
        <geom type="sphere" size="0.1" mass="2" contype="0" conaffinity="0"/>
        <body name="c">
          <joint name="z" type="slide" axis="0.6 0.8 0" stiffness="4" damping="0.1"/>
          <geom type="sphere" size="0.1" mass="0.5" contype="0" conaffinity="0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="x" gear="1"/>
    <motor joint="y" gear="2"/>
  </actuator>
</mujoco>)";

TEST(LinearQuadratic, OneIterationEqualsTheDiscreteRiccatiSolution) {
  auto model = mj::loadModelFromString(kLinearXml);
  ASSERT_TRUE(model) << model.error().message;
  const mjModel* m = model->get();
  const int nv = m->nv, n = 2 * nv, nu = m->nu, N = 20;

  // Cost: wq/2 |q - q*|² + wv/2 |v|² + wu/2 |u|², terminal scale sT (no u).
  const double wq = 3.0, wv = 0.5, wu = 0.2, sT = 10.0;
  const std::vector<double> q_target = {0.4, -0.3, 0.25};
  cost::CostFunction f(m, nu);
  f.add(std::make_unique<cost::PostureTerm>("posture", m, std::vector<int>{0, 1, 2}, cost::Norm{}));
  f.add(std::make_unique<cost::JointVelocityTerm>("velocity", m, std::vector<int>{0, 1, 2}, cost::Norm{}));
  f.add(std::make_unique<cost::ControlTerm>("control", n, nu, cost::Norm{}));
  std::vector<cost::TermParams> params(3);
  params[0].weight = wq;
  params[0].ref = q_target;
  params[1].weight = wv;
  params[2].weight = wu;
  cost::CostObjective objective(f, params, sT);

  IlqrSettings s;
  s.knots = N;
  s.threads = 2;
  s.regularization.initial = 0.0;  // pure Newton step
  auto solver = Ilqr::create(m, ControlMap::allActuators(m), objective, s);
  ASSERT_TRUE(solver) << solver.error().message;
  Ilqr& ilqr = **solver;

  const std::vector<double> x0 = {0.1, 0.2, -0.1, 0.0, 0.3, 0.0};
  const std::vector<double> u0(nu, 0.0);
  ASSERT_TRUE(ilqr.reset(x0.data(), 0.0, u0.data()));
  auto it = ilqr.iterate();
  ASSERT_TRUE(it) << it.error().message;
  ASSERT_TRUE(it->accepted);
  EXPECT_DOUBLE_EQ(it->alpha, 1.0);
  // The quadratic model is exact: actual = expected improvement.
  EXPECT_NEAR((it->cost_before - it->cost_after) / it->expected, 1.0, 1e-6);

  // Reference: A, B of the (exactly linear) step, and the affine Riccati
  // recursion on e = x - x*, x* = (q*, 0): e' = A e + B u + c, c = A x* - x*.
  MatR A(n, n), B(n, nu);
  {
    auto d = mj::makeData(m);
    ASSERT_TRUE(d);
    mjd_transitionFD(m, d->get(), 1e-6, 1, A.data(), B.data(), nullptr, nullptr);
  }
  VectorXd xs = VectorXd::Zero(n);
  for (int i = 0; i < nv; ++i) xs[i] = q_target[static_cast<std::size_t>(i)];
  const VectorXd c = A * xs - xs;
  MatR Q = MatR::Zero(n, n);
  Q.topLeftCorner(nv, nv) = wq * MatR::Identity(nv, nv);
  Q.bottomRightCorner(nv, nv) = wv * MatR::Identity(nv, nv);
  const MatR R = wu * MatR::Identity(nu, nu);
  MatR P = sT * Q;
  VectorXd p = VectorXd::Zero(n);
  std::vector<MatR> K(N);
  std::vector<VectorXd> kff(N);
  for (int k = N - 1; k >= 0; --k) {
    const VectorXd Pc = P * c + p;
    const MatR Quu = R + B.transpose() * P * B;
    const MatR Qux = B.transpose() * P * A;
    const VectorXd Qu = B.transpose() * Pc;
    const VectorXd Qx = A.transpose() * Pc;
    K[static_cast<std::size_t>(k)] = -Quu.ldlt().solve(Qux);
    kff[static_cast<std::size_t>(k)] = -Quu.ldlt().solve(Qu);
    const MatR& Kk = K[static_cast<std::size_t>(k)];
    MatR Pn = Q + A.transpose() * P * A + Qux.transpose() * Kk;
    p = Qx + Kk.transpose() * Qu;
    P = 0.5 * (Pn + Pn.transpose());
  }
  VectorXd e = Eigen::Map<const VectorXd>(x0.data(), n) - xs;
  const Trajectory& tr = ilqr.nominal();
  for (int k = 0; k < N; ++k) {
    const VectorXd u = kff[static_cast<std::size_t>(k)] + K[static_cast<std::size_t>(k)] * e;
    for (int i = 0; i < nu; ++i) EXPECT_NEAR(tr.uAt(k)[i], u[i], 1e-6 * (1 + std::fabs(u[i]))) << "knot " << k;
    Eigen::Map<const MatR> Ks(ilqr.gain(k), nu, n);
    EXPECT_LT((Ks - K[static_cast<std::size_t>(k)]).lpNorm<Eigen::Infinity>(),
              1e-6 * (1 + K[static_cast<std::size_t>(k)].lpNorm<Eigen::Infinity>()))
        << "knot " << k;
    for (int i = 0; i < n; ++i) EXPECT_NEAR(tr.xAt(k)[i] - xs[i], e[i], 1e-6) << "knot " << k;
    e = A * e + B * u + c;
  }

  // A second iteration finds nothing left to improve.
  auto it2 = ilqr.iterate();
  ASSERT_TRUE(it2);
  EXPECT_LT(std::fabs(it2->cost_before - it2->cost_after), 1e-9 * (1 + it2->cost_before));
}

}  // namespace
}  // namespace hrp2::solver
