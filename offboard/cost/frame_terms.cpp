// offboard/cost/frame_terms.cpp — site position, placement, uprightness.
#include "offboard/cost/frame_terms.h"

#include <algorithm>

#include "offboard/cost/so3.h"
#include "rt/core/index.h"

namespace hrp2::cost {

SitePositionTerm::SitePositionTerm(std::string name, const mjModel* m, int site, Norm norm)
    : Term(std::move(name), 3, 0, m->nv, norm), site_(site) {}

void SitePositionTerm::residual(const TermContext& c, const TermParams& p, double* r, double* J) const {
  const double* x = c.d->site_xpos + 3 * site_;
  const std::array<double, 3> target = p.targetAt(c.time);
  for (int i = 0; i < 3; ++i) r[i] = x[i] - rt::at(target, i);
  if (J != nullptr) mj_jacSite(c.m, c.d, J, nullptr, site_);
}

SitePlacementTerm::SitePlacementTerm(std::string name, const mjModel* m, int site, double orientation_scale,
                                     Norm norm)
    : Term(std::move(name), 6, 0, m->nv, norm), site_(site), rot_scale_(orientation_scale) {}

void SitePlacementTerm::captureInitial(const mjModel* /*m*/, mjData* d, TermParams& p) const {
  p.ref.resize(12);
  std::copy(d->site_xpos + 3 * site_, d->site_xpos + 3 * site_ + 3, p.ref.begin());
  std::copy(d->site_xmat + 9 * site_, d->site_xmat + 9 * site_ + 9, p.ref.begin() + 3);
}

void SitePlacementTerm::residual(const TermContext& c, const TermParams& p, double* r, double* J) const {
  placementResidual(c, site_, rot_scale_, p.ref.data(), p.ref.data() + 3, r, J);
}

void placementResidual(const TermContext& c, int site, double rot_scale, const double* p0, const double* R0, double* r,
                       double* J) {
  const int nv = c.m->nv;
  const double* x = c.d->site_xpos + 3 * site;
  const double* R = c.d->site_xmat + 9 * site;
  for (int i = 0; i < 3; ++i) r[i] = x[i] - p0[i];
  double E[9];  // R0ᵀ R
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += R0[3 * k + i] * R[3 * k + j];
      E[3 * i + j] = s;
    }
  double th[3];
  so3Log(E, th);
  for (int i = 0; i < 3; ++i) r[3 + i] = rot_scale * th[i];
  if (J == nullptr) return;
  double* jacr = c.scratch;  // 3 x nv
  mj_jacSite(c.m, c.d, J, jacr, site);
  double Ji[9], M[9];  // M = rot_scale Jr⁻¹(θ) Rᵀ
  so3RightJacobianInverse(th, Ji);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += Ji[3 * i + k] * R[3 * j + k];
      M[3 * i + j] = rot_scale * s;
    }
  double* Jr = J + 3 * nv;
  for (int i = 0; i < 3; ++i)
    for (int col = 0; col < nv; ++col)
      Jr[i * nv + col] = M[3 * i] * jacr[col] + M[3 * i + 1] * jacr[nv + col] + M[3 * i + 2] * jacr[2 * nv + col];
}

UprightTerm::UprightTerm(std::string name, const mjModel* m, mjtObj type, int id, Norm norm)
    : Term(std::move(name), 2, 0, m->nv, norm), type_(type), id_(id) {}

void UprightTerm::residual(const TermContext& c, const TermParams& /*p*/, double* r, double* J) const {
  const int nv = c.m->nv;
  const bool site = type_ == mjOBJ_SITE;
  const double* R = site ? c.d->site_xmat + 9 * id_ : c.d->xmat + 9 * id_;
  const double z[3] = {R[2], R[5], R[8]};  // the site's z axis in the world
  r[0] = z[0];
  r[1] = z[1];
  if (J == nullptr) return;
  double* jacr = c.scratch;
  if (site) {
    mj_jacSite(c.m, c.d, nullptr, jacr, id_);
  } else {
    mj_jacBody(c.m, c.d, nullptr, jacr, id_);
  }
  // dz = ω × z = -[z]× ω: row 0 = (0, z2, -z1)·ω, row 1 = (-z2, 0, z0)·ω
  for (int col = 0; col < nv; ++col) {
    const double wx = jacr[col], wy = jacr[nv + col], wz = jacr[2 * nv + col];
    J[col] = wy * z[2] - wz * z[1];
    J[nv + col] = wz * z[0] - wx * z[2];
  }
}

}  // namespace hrp2::cost
