// tests/solver/solve_task.h — a built task solved from the holding controls.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "offboard/solver/holding_controls.h"
#include "offboard/solver/ilqr.h"
#include "offboard/task/task.h"

namespace hrp2::task::testing {

// Starts `task` at the state in d with the controls that hold it and runs
// `iterations` iLQR iterations (2 threads): success when the plan's cost
// went down.
inline ::testing::AssertionResult iterationsLowerTheCost(const mjModel* m, mjData* d, const solver::ControlMap& controls,
                                                         Task& task, int knots, int iterations = 5) {
  std::vector<double> u(static_cast<std::size_t>(controls.nu()));
  if (!solver::holdingControls(m, d, controls, u.data())) return ::testing::AssertionFailure() << "no holding controls";
  mj_forward(m, d);
  task.start(m, d, 0.0, u.data());
  solver::IlqrSettings s;
  s.knots = knots;
  s.threads = 2;
  auto ilqr = solver::Ilqr::create(m, controls, task, s);
  if (!ilqr) return ::testing::AssertionFailure() << ilqr.error().message;
  std::vector<double> x0(static_cast<std::size_t>(m->nq + m->nv));
  solver::getState(m, d, x0.data());
  if (!(*ilqr)->reset(x0.data(), 0.0, u.data())) return ::testing::AssertionFailure() << "reset failed";
  const double c0 = (*ilqr)->nominal().total;
  for (int i = 0; i < iterations; ++i)
    if (!(*ilqr)->iterate()) return ::testing::AssertionFailure() << "iteration " << i << " failed";
  const double c = (*ilqr)->nominal().total;
  if (c < c0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "cost " << c0 << " -> " << c;
}

}  // namespace hrp2::task::testing
