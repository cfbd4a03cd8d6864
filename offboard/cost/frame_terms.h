// offboard/cost/frame_terms.h — terms on the placement of a site.
//
// Owns the residuals on one frame (an MJCF site) of the robot:
//   SitePositionTerm     r = p_site - target (3): a hand to its target;
//                        the target is movable at run time.
//   SitePlacementTerm    r = (p - p0, log(R0ᵀ R)) (6): a foot held at its
//                        initial placement p0, R0 (captured at task start
//                        unless given), position and orientation scaled
//                        separately.
//   UprightTerm          r = (R e_z)_xy (2): the z axis of a site or a
//                        body vertical (torso, waist).
// Jacobians are analytic from mj_jacSite on the dq block: jacp for
// positions; for orientations Jr⁻¹(log R0ᵀR) Rᵀ jacr and -[R e_z]× jacr.
// placementResidual() is the placement residual on its own, for terms
// whose reference placement moves (foothold_term.h).
#pragma once

#include <array>

#include "offboard/cost/term.h"

namespace hrp2::cost {

// r = (p - p0, rot_scale log(R0ᵀ R)) (6) of `site`, and its Jacobian
// (6 x nv, when J is not null; c.scratch: 3 nv).
void placementResidual(const TermContext& c, int site, double rot_scale, const double* p0, const double* R0, double* r,
                       double* J);

class SitePositionTerm final : public Term {
 public:
  SitePositionTerm(std::string name, const mjModel* m, int site, Norm norm);
  bool hasTarget() const noexcept override { return true; }
  void residual(const TermContext& c, const TermParams& p, double* r, double* J) const override;
  int site() const noexcept { return site_; }

 private:
  int site_;
};

class SitePlacementTerm final : public Term {
 public:
  // orientation_scale multiplies the rotation residual (rad) relative to
  // the position one (m). ref (12: p0, R0) is captured unless given.
  SitePlacementTerm(std::string name, const mjModel* m, int site, double orientation_scale, Norm norm);
  void residual(const TermContext& c, const TermParams& p, double* r, double* J) const override;
  void captureInitial(const mjModel* m, mjData* d, TermParams& p) const override;
  int site() const noexcept { return site_; }

 private:
  int site_;
  double rot_scale_;
};

class UprightTerm final : public Term {
 public:
  // type: mjOBJ_SITE or mjOBJ_BODY.
  UprightTerm(std::string name, const mjModel* m, mjtObj type, int id, Norm norm);
  UprightTerm(std::string name, const mjModel* m, int site, Norm norm) : UprightTerm(std::move(name), m, mjOBJ_SITE, site, norm) {}
  void residual(const TermContext& c, const TermParams& p, double* r, double* J) const override;

 private:
  mjtObj type_;
  int id_;
};

}  // namespace hrp2::cost
