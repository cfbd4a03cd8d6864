// offboard/judge/estimator_metrics_test.cpp — the judge's estimate-vs-truth
// comparison when the runtime's ticks and the truth's samples have a phase.
#include "offboard/judge/estimator_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

using hrp2::judge::CsvTable;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("hrp2_estimator_metrics_" + name)).string();
}

// The base moves along x at 0.2 m/s and turns about z at 0.5 rad/s.
void truthAt(double t, double p[3], double v[3], double q[4]) {
  p[0] = 0.2 * t, p[1] = 0.0, p[2] = 0.65;
  v[0] = 0.2, v[1] = 0.0, v[2] = 0.0;
  q[0] = std::cos(0.25 * t), q[1] = 0.0, q[2] = 0.0, q[3] = std::sin(0.25 * t);
}

// gt.csv: a sample every 5 ms from t = 0; rt.csv: a tick every 5 ms from
// `phase`, its estimate off by `offset` m in y.
void writeLogs(const std::string& gt, const std::string& rt, double phase, double offset, bool nan_tick = false) {
  FILE* g = std::fopen(gt.c_str(), "w");
  std::fprintf(g, "t,stamp_ns,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,base_vx,base_vy,base_vz\n");
  FILE* r = std::fopen(rt.c_str(), "w");
  std::fprintf(r, "t_s,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,base_vx,base_vy,base_vz\n");
  double p[3], v[3], q[4];
  for (int k = 0; k < 400; ++k) {
    const double t = 0.005 * k;
    truthAt(t, p, v, q);
    std::fprintf(g, "%.6f,%lld,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", t,
                 static_cast<long long>(std::llround((10.0 + t) * 1e9)), p[0], p[1], p[2], q[0], q[1], q[2], q[3], v[0],
                 v[1], v[2]);
    const double tr = t + phase;
    truthAt(tr, p, v, q);
    if (nan_tick && k == 100) p[0] = NAN;
    std::fprintf(r, "%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", 10.0 + tr, p[0], p[1] + offset, p[2], q[0],
                 q[1], q[2], q[3], v[0], v[1], v[2]);
  }
  std::fclose(g);
  std::fclose(r);
}

hrp2::Expected<hrp2::judge::EstimatorErrors> errors(const std::string& gt, const std::string& rt) {
  auto g = CsvTable::read(gt);
  auto r = CsvTable::read(rt);
  if (!g) return g.error();
  if (!r) return r.error();
  return hrp2::judge::estimatorErrors(*g, *r);
}

TEST(EstimatorMetrics, TicksBetweenTruthSamplesAreComparedWithTheInterpolatedTruth) {
  const auto gt = tempPath("gt.csv"), rt = tempPath("rt.csv");
  // On the wall clock a tick reads a frame from any physics step: 2 ms after
  // a truth sample, here. A perfect estimate is perfect, at every tick.
  writeLogs(gt, rt, 0.002, 0.0);
  auto e = errors(gt, rt);
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_GE(e->samples, 398u);  // all but the last tick (no sample after it)
  EXPECT_LT(e->pos_drift_cm, 1e-3);
  EXPECT_LT(e->vel_rms_cm_s, 1e-3);
  EXPECT_LT(e->yaw_drift_deg, 1e-3);  // the nlerp of a 0.07 deg turn
  // And an estimate 3 cm off is 3 cm off.
  writeLogs(gt, rt, 0.002, 0.03);
  e = errors(gt, rt);
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_NEAR(e->pos_drift_cm, 3.0, 1e-3);
  EXPECT_NEAR(e->pos_final_cm, 3.0, 1e-3);
  std::filesystem::remove(gt);
  std::filesystem::remove(rt);
}

TEST(EstimatorMetrics, ANonFiniteEstimateIsCountedNotCompared) {
  const auto gt = tempPath("gt2.csv"), rt = tempPath("rt2.csv");
  writeLogs(gt, rt, 0.0, 0.0, /*nan_tick=*/true);
  auto e = errors(gt, rt);
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_EQ(e->non_finite, 1u);
  EXPECT_EQ(e->samples, 399u);
  std::filesystem::remove(gt);
  std::filesystem::remove(rt);
}

TEST(EstimatorMetrics, AnRtLogThatMeetsNoTruthIsAnError) {
  const auto gt = tempPath("gt3.csv"), rt = tempPath("rt3.csv");
  // Every tick stamped after the truth's last sample (another run's log, a
  // clock 5 s off): nothing to compare, and the judge says so.
  writeLogs(gt, rt, 5.0, 0.0);
  auto e = errors(gt, rt);
  EXPECT_FALSE(e.ok());
  std::filesystem::remove(gt);
  std::filesystem::remove(rt);
}

}  // namespace
