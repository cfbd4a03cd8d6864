// offboard/cost/capture_point_term.h — balance: capture point over the support.
//
// Owns the balance residual of the whole-body task (Pratt 2006; the paper's
// cost iii): the horizontal capture point ξ = c + ċ / ω of the robot's
// centre of mass c (subtree of the root body), ω = sqrt(g / z_c), minus the
// centre of the support polygon, taken as the mean of the support sites
// (the soles). r = ξ_xy - s_xy (2). Jacobian on [dq, dv]: ∂r/∂dq = J_c,xy -
// mean(J_site,xy) (the term ∂(J_c v)/∂q is dropped, Gauss-Newton style) and
// ∂r/∂dv = J_c,xy / ω, with J_c from mj_jacSubtreeCom. ω is fixed at
// construction, or (omega <= 0) taken from the CoM height at task start
// (captureInitial stores it in the parameters). Without support sites the
// term follows a contact schedule: the centre is the phase's planned one
// (the mean of its support limbs' footholds, PhaseContacts::support_centre,
// kept in the parameters' target by followContacts), fixed, so ∂r/∂dq is
// J_c,xy alone.
#pragma once

#include <vector>

#include "offboard/cost/term.h"

namespace hrp2::cost {

class CapturePointTerm final : public Term {
 public:
  CapturePointTerm(std::string name, const mjModel* m, int root_body, std::vector<int> support_sites,
                   double omega, Norm norm);
  void residual(const TermContext& c, const TermParams& p, double* r, double* J) const override;
  void captureInitial(const mjModel* m, mjData* d, TermParams& p) const override;
  void followContacts(const PhaseContacts& plan, TermParams& p) const override;
  bool followsSchedule() const noexcept { return sites_.empty(); }
  double omega(const TermParams& p) const noexcept { return omega_ > 0 ? omega_ : (p.ref.empty() ? 3.47 : p.ref[0]); }

  // ξ_xy and the support centre for reporting/tests (stages computed);
  // scratch: 3 nv.
  void capturePoint(const mjModel* m, mjData* d, const TermParams& p, double* xi2, double* centre2,
                    double* scratch) const;
  // Whether a point (x, y) lies inside the convex hull of the support
  // sites' boxes (site size = half extents, as MJCF box sites), with a margin.
  bool insideSupport(const mjModel* m, const mjData* d, const double* xy, double margin) const;

 private:
  int body_;
  std::vector<int> sites_;
  double omega_;
};

}  // namespace hrp2::cost
