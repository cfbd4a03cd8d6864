// offboard/render/robot_camera.h — a camera that frames the whole robot.
//
// Owns the geometry of the view: the robot's extent (the bounding boxes of
// the geoms of every body in the base body's tree, grown by each geom's
// bounding radius) accumulated over the poses to be rendered, and the free
// camera that looks at its centre from a given azimuth and elevation at the
// distance where its bounding sphere fits both fields of view. One camera
// for a whole clip: the picture does not zoom or shake as the arms move.
// Needs no GL (kinematics only).
#pragma once

#include <array>

#include <mujoco/mujoco.h>

namespace hrp2::render {

struct ViewAngles {
  double azimuth_deg = 200;    // MuJoCo convention: 180 looks at the robot's front (it faces +x)
  double elevation_deg = -12;  // negative: from above
  double margin = 1.08;        // distance factor beyond the tight fit
};

class RobotExtent {
 public:
  // Grows the box by the robot's geoms in d (kinematics must be current).
  void add(const mjModel* m, const mjData* d, int base_body);
  bool empty() const noexcept { return empty_; }
  std::array<double, 3> centre() const;
  double radius() const;  // of the sphere around the box

 private:
  bool empty_ = true;
  std::array<double, 3> lo_{}, hi_{};
};

// Sets cam (type free) to frame `extent` in an image of aspect width/height,
// with the model's vertical field of view (vis.global.fovy).
void frameExtent(const mjModel* m, const RobotExtent& extent, double aspect, const ViewAngles& view, mjvCamera* cam);

}  // namespace hrp2::render
