// offboard/cost/foothold_term.cpp — stance and swing references, the placement residual.
#include "offboard/cost/foothold_term.h"

#include <algorithm>

#include "offboard/cost/frame_terms.h"
#include "offboard/cost/so3.h"
#include "rt/core/index.h"

namespace hrp2::cost {
void FootholdTerm::writePlan(const LimbPlan& l, std::vector<double>& ref) {
  ref.resize(FootholdTerm::kRefSize);
  ref[0] = static_cast<double>(l.mode);
  std::copy(l.from.p.begin(), l.from.p.end(), ref.begin() + 1);
  std::copy(l.from.R.begin(), l.from.R.end(), ref.begin() + 4);
  std::copy(l.to.p.begin(), l.to.p.end(), ref.begin() + 13);
  std::copy(l.to.R.begin(), l.to.R.end(), ref.begin() + 16);
  ref[25] = l.height;
}

FootholdTerm::FootholdTerm(std::string name, const mjModel* m, int site, int limb, double orientation_scale, Norm norm)
    : Term(std::move(name), 6, 0, m->nv, norm), site_(site), limb_(limb), rot_scale_(orientation_scale) {}

void FootholdTerm::captureInitial(const mjModel* /*m*/, mjData* d, TermParams& p) const {
  LimbPlan l;
  std::copy(d->site_xpos + 3 * site_, d->site_xpos + 3 * site_ + 3, l.from.p.begin());
  std::copy(d->site_xmat + 9 * site_, d->site_xmat + 9 * site_ + 9, l.from.R.begin());
  l.to = l.from;
  writePlan(l, p.ref);
}

void FootholdTerm::followContacts(const PhaseContacts& plan, TermParams& p) const {
  if (limb_ >= 0 && limb_ < static_cast<int>(plan.limbs.size())) writePlan(rt::at(plan.limbs, limb_), p.ref);
}

void FootholdTerm::reference(const TermParams& p, double t, double* pos, double* R) noexcept {
  const double* ref = p.ref.data();
  const double* p_from = ref + 1;
  const double* R_from = ref + 4;
  const double* p_to = ref + 13;
  const double* R_to = ref + 16;
  if (static_cast<ContactMode>(static_cast<int>(ref[0])) != ContactMode::kSwing) {
    std::copy(p_to, p_to + 3, pos);
    std::copy(R_to, R_to + 9, R);
    return;
  }
  const double span = p.phase_t1 - p.phase_t0;
  const double s = span > 0 ? std::clamp((t - p.phase_t0) / span, 0.0, 1.0) : 1.0;
  // Horizontally only between lifting off and touching down (kVertical of
  // the swing at each end): a foot dragged while it still bears weight
  // slips, and the estimator anchoring on it follows.
  const double sh = std::clamp((s - kVertical) / (1.0 - 2.0 * kVertical), 0.0, 1.0);
  const double h = sh * sh * (3.0 - 2.0 * sh);
  const double bump = 16.0 * s * s * (1.0 - s) * (1.0 - s);
  for (int i = 0; i < 3; ++i) pos[i] = p_from[i] + h * (p_to[i] - p_from[i]);
  pos[2] += ref[25] * bump;
  double E[9], th[3], D[9];  // E = R_fromᵀ R_to, D = exp(h log E)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double acc = 0;
      for (int k = 0; k < 3; ++k) acc += R_from[3 * k + i] * R_to[3 * k + j];
      E[3 * i + j] = acc;
    }
  so3Log(E, th);
  for (double& x : th) x *= h;
  so3Exp(th, D);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double acc = 0;
      for (int k = 0; k < 3; ++k) acc += R_from[3 * i + k] * D[3 * k + j];
      R[3 * i + j] = acc;
    }
}

void FootholdTerm::residual(const TermContext& c, const TermParams& p, double* r, double* J) const {
  if (p.ref.size() < kRefSize || static_cast<ContactMode>(static_cast<int>(p.ref[0])) == ContactMode::kFree) {
    std::fill(r, r + 6, 0.0);
    if (J != nullptr) std::fill(J, J + 6 * c.m->nv, 0.0);
    return;
  }
  double pos[3], R[9];
  reference(p, c.time, pos, R);
  placementResidual(c, site_, rot_scale_, pos, R, r, J);
}

}  // namespace hrp2::cost
