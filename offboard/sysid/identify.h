// offboard/sysid/identify.h — K1, K2 per joint by nonlinear least squares.
//
// Owns the paper's identification (§III): for each joint, the window of the
// log where its command moves is replayed in MuJoCo on the hanging HRP-2
// (the position-driven model, every joint following its logged command u
// with zero-order hold, starting from the logged state), and
//     min over (K1, K2) of  sum_k |q_sim(t_k) - q_meas(t_k)|^2
//                         + w^2 |qd_sim(t_k) - qd_meas(t_k)|^2   (qd if logged)
// is solved with Eigen's Levenberg-Marquardt (unsupported module) on
// forward differences, parameters scaled by the prior. A joint whose window
// is too short, whose command barely moves, or whose fitted gains are not
// determined by the data (relative standard error above a bound) is refused
// with a message that says which and why. Joints run in parallel, one
// mjModel copy and mjData per worker. No HAL backend here: the log is the
// only input.
#pragma once

#include <string>
#include <vector>

#include "offboard/model/hrp2_model.h"
#include "offboard/sysid/sysid_log.h"

namespace hrp2::sysid {

struct IdentifyOptions {
  std::vector<int> joints;          // HAL indices; empty: every joint the log excites
  model::ServoGains prior = model::ServoGains::fromHal();  // start point and the other joints' gains
  std::string model_dir;
  double timestep = 0.001;          // s, the replay's physics step (the plant's)
  double velocity_weight = 0.01;    // w: s (1 rad/s of velocity error counts as 0.01 rad)
  int passes = 2;                   // later passes replay the other joints with the gains found
  int threads = 2;
  // Refusals.
  double min_window_s = 1.0;        // excitation window at least this long
  double min_amplitude_rad = 0.01;  // half peak-to-peak of u in the window
  double min_rms_velocity = 0.05;   // rad/s, RMS of du/dt in the window
  double max_rel_std_error = 0.05;  // of K1 and of K2 (from the fit's Jacobian)
};

struct JointFit {
  int joint = -1;
  model::JointGains gains;
  double rel_std_error_k1 = 0, rel_std_error_k2 = 0;
  double rms_error_rad = 0;     // position residual RMS at the optimum
  double window_s = 0;
  int evaluations = 0;
};

struct IdentifyResult {
  std::vector<JointFit> fits;  // in the order of options.joints (or HAL order)
  model::ServoGains gains;     // prior with the identified joints replaced
};

Expected<IdentifyResult> identify(const SysidLog& log, const IdentifyOptions& options);

}  // namespace hrp2::sysid
