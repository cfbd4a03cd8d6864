// offboard/cost/joint_terms.h — terms on joint coordinates and controls.
//
// Owns the regularising residuals whose Jacobians are selections:
//   JointVelocityTerm  r = v_j for the listed joints (the paper's cost v);
//   PostureTerm        r = q_j - q_ref,j (ref: the initial posture unless given);
//   ControlTerm        r = u - u_ref over the solver's controls (joint
//                      torques in the torque-driven model, the paper's cost
//                      vi; desired positions in the position-driven one),
//                      u_ref zero or given (e.g. the holding torques).
// Joints are hinge or slide joints given by their MuJoCo ids.
#pragma once

#include <vector>

#include "offboard/cost/term.h"

namespace hrp2::cost {

class JointVelocityTerm final : public Term {
 public:
  JointVelocityTerm(std::string name, const mjModel* m, std::vector<int> joints, Norm norm);
  void residual(const TermContext& c, const TermParams& p, double* r, double* J) const override;

 private:
  std::vector<int> dof_;  // dof address of each joint
  int dof_min_;
};

class PostureTerm final : public Term {
 public:
  PostureTerm(std::string name, const mjModel* m, std::vector<int> joints, Norm norm);
  void residual(const TermContext& c, const TermParams& p, double* r, double* J) const override;
  // ref = the joints' positions now (one per joint).
  void captureInitial(const mjModel* m, mjData* d, TermParams& p) const override;

 private:
  std::vector<int> qadr_, dof_;
  int dof_min_;
};

class ControlTerm final : public Term {
 public:
  // ndx: the solver's tangent dimension (controls start at column ndx).
  ControlTerm(std::string name, int ndx, int nu, Norm norm);
  bool needsControls() const noexcept override { return true; }
  // p.ref: nu values, or empty for zero.
  void residual(const TermContext& c, const TermParams& p, double* r, double* J) const override;
};

}  // namespace hrp2::cost
