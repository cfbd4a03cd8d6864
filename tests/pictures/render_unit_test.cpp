// tests/pictures/render_unit_test.cpp — the renderer's GL-free parts: the
// runtime-log reader, the target schedule and the camera that must frame
// the whole robot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include <mujoco/mujoco.h>

#include "offboard/model/hrp2_model.h"
#include "offboard/render/robot_camera.h"
#include "offboard/render/target_schedule.h"
#include "offboard/render/trajectory_log.h"

namespace {

namespace r = hrp2::render;
constexpr double kOpen = std::numeric_limits<double>::quiet_NaN();

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A runtime-log header with the real column names; `drop` left out.
std::string header(const std::string& drop = "") {
  std::string h = "tick,t_s,mode";
  auto add = [&](const std::string& c) {
    if (c != drop) h += "," + c;
  };
  for (int j = 0; j < 30; ++j) add("q" + std::to_string(j));
  for (int j = 0; j < 30; ++j) add("cmd" + std::to_string(j));
  for (const char* c : {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"}) add(c);
  return h + "\n";
}
// One row at t: q_j = j * 0.01 + t, cmd = 0, base (0.1, 0, 0.65), quat (2, 0, 0, 0) unnormalised.
std::string row(int tick, double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d,%.3f,tracking", tick, t);
  std::string s = buf;
  for (int j = 0; j < 30; ++j) {
    std::snprintf(buf, sizeof buf, ",%.4f", j * 0.01 + t);
    s += buf;
  }
  for (int j = 0; j < 30; ++j) s += ",0";
  return s + ",0.1,0,0.65,2,0,0,0\n";
}

TEST(TrajectoryLog, MapsColumnsToQposByName) {
  const std::string path = writeFile("traj.csv", header() + row(0, 0.0) + row(1, 0.005) + row(2, 0.010));
  auto tr = r::readTrajectory(path, kOpen, kOpen);
  ASSERT_TRUE(tr.ok()) << tr.error().message;
  ASSERT_EQ(tr->t.size(), 3u);
  const r::Qpos& q = tr->qpos[1];
  EXPECT_DOUBLE_EQ(q[0], 0.1);
  EXPECT_DOUBLE_EQ(q[2], 0.65);
  EXPECT_DOUBLE_EQ(q[3], 1.0);  // normalised
  EXPECT_NEAR(q[7 + 5], 0.05 + 0.005, 1e-12);
  EXPECT_NEAR(q[7 + 29], 0.29 + 0.005, 1e-12);
  EXPECT_EQ(tr->mode[2], "tracking");
}

TEST(TrajectoryLog, HoldsTheRowInForceAndAppliesTheWindow) {
  const std::string path = writeFile("hold.csv", header() + row(0, 0.0) + row(1, 0.005) + row(2, 0.010) + row(3, 0.015));
  auto tr = r::readTrajectory(path, 0.004, 0.011);
  ASSERT_TRUE(tr.ok()) << tr.error().message;
  ASSERT_EQ(tr->t.size(), 2u);
  EXPECT_EQ(tr->indexAt(0.0), 0u);    // before the window: its first row
  EXPECT_EQ(tr->indexAt(0.0099), 0u);
  EXPECT_EQ(tr->indexAt(0.010), 1u);
  EXPECT_EQ(tr->indexAt(1.0), 1u);    // after: the last
}

TEST(TrajectoryLog, SkipsACutOffLastLineButNotABadMiddleOne) {
  const std::string cut = row(2, 0.010).substr(0, 40);
  auto tr = r::readTrajectory(writeFile("cut.csv", header() + row(0, 0.0) + row(1, 0.005) + cut), kOpen, kOpen);
  ASSERT_TRUE(tr.ok()) << tr.error().message;
  EXPECT_EQ(tr->t.size(), 2u);
  auto bad = r::readTrajectory(writeFile("mid.csv", header() + row(0, 0.0) + cut + "\n" + row(2, 0.010)), kOpen, kOpen);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("line 3"), std::string::npos) << bad.error().message;
}

TEST(TrajectoryLog, NamesTheFileAndTheMissingColumn) {
  const std::string path = writeFile("noq7.csv", header("q7") + "0,0.0,x\n");
  auto tr = r::readTrajectory(path, kOpen, kOpen);
  ASSERT_FALSE(tr.ok());
  EXPECT_EQ(tr.error().message, path + ": missing column 'q7'");
  auto none = r::readTrajectory(::testing::TempDir() + "/does_not_exist.csv", kOpen, kOpen);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("does_not_exist.csv: cannot open"), std::string::npos);
  auto empty = r::readTrajectory(writeFile("window.csv", header() + row(0, 0.0)), 5.0, kOpen);
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("no rows with t_s in the window"), std::string::npos);
}

TEST(TargetSchedule, HoldsTheLastValuePerHand) {
  const std::string path = writeFile("targets.csv",
                                     "t,name,x,y,z\n"
                                     "1.0,right_hand,0.3,-0.2,0.9\n"
                                     "0.0,right_hand,0.1,-0.2,0.8\n"  // out of order: sorted on load
                                     "0.5,left_hand,0.2,0.3,1.0\n");
  auto s = r::readTargets(path);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_FALSE(s->at(r::Hand::kLeft, 0.4).has_value());  // before its first row: no target
  EXPECT_DOUBLE_EQ((*s->at(r::Hand::kLeft, 7.0))[2], 1.0);
  EXPECT_DOUBLE_EQ((*s->at(r::Hand::kRight, 0.0))[0], 0.1);
  EXPECT_DOUBLE_EQ((*s->at(r::Hand::kRight, 0.99))[0], 0.1);
  EXPECT_DOUBLE_EQ((*s->at(r::Hand::kRight, 1.0))[0], 0.3);
}

TEST(TargetSchedule, RejectsUnknownNamesAndMissingColumns) {
  auto bad = r::readTargets(writeFile("bad.csv", "t,name,x,y,z\n0,right_foot,0,0,0\n"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("line 2: unknown target 'right_foot'"), std::string::npos) << bad.error().message;
  const std::string path = writeFile("noz.csv", "t,name,x,y\n0,right_hand,0,0\n");
  auto noz = r::readTargets(path);
  ASSERT_FALSE(noz.ok());
  EXPECT_EQ(noz.error().message, path + ": missing column 'z'");
}

// Every robot geom's bounding sphere lies inside the camera's view, and the
// robot is not a speck: it spans at least half the picture's height.
void expectFramed(const mjModel* m, const mjData* d, int base, const mjvCamera& cam, double aspect) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const double az = cam.azimuth * kDeg, el = cam.elevation * kDeg;
  const double fwd[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const double right[3] = {std::sin(az), -std::cos(az), 0};
  const double up[3] = {right[1] * fwd[2] - right[2] * fwd[1], right[2] * fwd[0] - right[0] * fwd[2],
                        right[0] * fwd[1] - right[1] * fwd[0]};
  double pos[3];
  for (int k = 0; k < 3; ++k) pos[k] = cam.lookat[k] - cam.distance * fwd[k];
  const double ty = std::tan(0.5 * static_cast<double>(m->vis.global.fovy) * kDeg), tx = ty * aspect;
  double ymin = 1e9, ymax = -1e9;
  int checked = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b == 0 || m->body_rootid[b] != m->body_rootid[base]) continue;
    double v[3];
    for (int k = 0; k < 3; ++k) v[k] = d->geom_xpos[3 * g + k] - pos[k];
    const double z = v[0] * fwd[0] + v[1] * fwd[1] + v[2] * fwd[2];
    const double x = v[0] * right[0] + v[1] * right[1] + v[2] * right[2];
    const double y = v[0] * up[0] + v[1] * up[1] + v[2] * up[2];
    const double rb = m->geom_rbound[g];
    ASSERT_GT(z, rb) << "geom " << g << " behind the camera";
    EXPECT_LE(std::abs(x) + rb, tx * z) << "geom " << g << " outside the picture's width";
    EXPECT_LE(std::abs(y) + rb, ty * z) << "geom " << g << " outside the picture's height";
    ymin = std::min(ymin, (y - rb) / z);
    ymax = std::max(ymax, (y + rb) / z);
    ++checked;
  }
  EXPECT_GE(checked, 15);  // the robot has a geom per link, roughly
  EXPECT_GT(ymax - ymin, ty) << "the robot spans less than half the picture's height";
}

TEST(RobotCamera, FramesTheWholeRobotFromAnyAzimuth) {
  hrp2::model::ModelOptions mo;
  auto hm = hrp2::model::loadHrp2(mo);
  ASSERT_TRUE(hm.ok()) << hm.error().message;
  const mjModel* m = hm->model.get();
  auto d = hrp2::model::makeData(m);
  ASSERT_TRUE(d.ok());
  hrp2::model::resetHalfSitting(hm.value(), d.value().get());
  r::RobotExtent extent;
  extent.add(m, d.value().get(), hm->ids.base_body);
  ASSERT_FALSE(extent.empty());
  EXPECT_GT(extent.radius(), 0.6);  // a 1.5 m robot
  EXPECT_LT(extent.radius(), 1.5);
  for (double az : {0.0, 90.0, 200.0, 300.0})
    for (double aspect : {4.0 / 3.0, 0.75}) {
      r::ViewAngles view;
      view.azimuth_deg = az;
      mjvCamera cam;
      r::frameExtent(m, extent, aspect, view, &cam);
      SCOPED_TRACE("azimuth " + std::to_string(az) + " aspect " + std::to_string(aspect));
      expectFramed(m, d.value().get(), hm->ids.base_body, cam, aspect);
    }
}

}  // namespace
