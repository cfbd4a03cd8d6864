// offboard/cost/foothold_term.h — a limb on its planned foothold, or along its swing.
//
// Owns the residual of a limb that makes and breaks contact (a sole, a
// hand), following the task's contact schedule (contact_plan.h) by the
// knot's time:
//   stance  r = (p − p_f, s·log(R_fᵀ R)) (6): held at its foothold;
//   swing   the same against the swing reference at the phase's progress
//           σ = (t − t0) / (t1 − t0) ∈ [0, 1]:
//             p_ref = p_from + h (p_to − p_from) + e_z · height · 16 σ² (1 − σ)²
//             R_ref = R_from · exp(h · log(R_fromᵀ R_to))
//           with h = 3σ'² − 2σ'³ of σ' = (σ − a) / (1 − 2a) clamped to
//           [0, 1], a = kVertical: the limb lifts off and lands straight
//           up and down (the first and last fifth of the swing), with zero
//           vertical speed at both ends, at the swing height midway,
//           turning to its landing orientation;
//   free    r = 0 (not in contact, not stepping: other terms place it).
// The Jacobian is the placement's (frame_terms.h): the reference depends
// on time only. The parameters' ref holds the phase's plan (followContacts;
// before it, captureInitial holds the limb where it starts), layout:
//   [mode, p_from (3), R_from (9), p_to (3), R_to (9), height]
// and phase_t0, phase_t1 the phase's span.
#pragma once

#include "offboard/cost/term.h"

namespace hrp2::cost {

class FootholdTerm final : public Term {
 public:
  static constexpr int kRefSize = 26;
  static constexpr double kVertical = 0.2;  // the swing's vertical part at each end
  // limb: the limb's index in the schedule's plans (PhaseContacts::limbs).
  FootholdTerm(std::string name, const mjModel* m, int site, int limb, double orientation_scale, Norm norm);
  void residual(const TermContext& c, const TermParams& p, double* r, double* J) const override;
  void captureInitial(const mjModel* m, mjData* d, TermParams& p) const override;
  void followContacts(const PhaseContacts& plan, TermParams& p) const override;
  int site() const noexcept { return site_; }
  int limb() const noexcept { return limb_; }

  // A limb's plan in the parameters' layout (the header note).
  static void writePlan(const LimbPlan& l, std::vector<double>& ref);
  // The reference placement at time t (what the residual is taken against).
  static void reference(const TermParams& p, double t, double* pos, double* R) noexcept;

 private:
  int site_, limb_;
  double rot_scale_;
};

}  // namespace hrp2::cost
