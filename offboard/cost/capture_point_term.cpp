// offboard/cost/capture_point_term.cpp — capture point residual.
#include "offboard/cost/capture_point_term.h"

namespace hrp2::cost {

CapturePointTerm::CapturePointTerm(std::string name, const mjModel* m, int root_body, std::vector<int> sites,
                                   double omega, Norm norm)
    : Term(std::move(name), 2, 0, 2 * m->nv, norm), body_(root_body), sites_(std::move(sites)), omega_(omega) {}

void CapturePointTerm::capturePoint(const mjModel* m, mjData* d, double* xi, double* centre, double* jc) const {
  const int nv = m->nv;
  mj_jacSubtreeCom(m, d, jc, body_);  // 3 x nv
  const double* com = d->subtree_com + 3 * body_;
  for (int i = 0; i < 2; ++i) {
    double cd = 0;
    for (int j = 0; j < nv; ++j) cd += jc[i * nv + j] * d->qvel[j];
    xi[i] = com[i] + cd / omega_;
    double s = 0;
    for (int site : sites_) s += d->site_xpos[3 * site + i];
    centre[i] = sites_.empty() ? 0.0 : s / static_cast<double>(sites_.size());
  }
}

void CapturePointTerm::residual(const TermContext& c, const TermParams& /*p*/, double* r, double* J) const {
  const int nv = c.m->nv;
  double* jc = c.scratch;           // 3 x nv
  double* js = c.scratch + 3 * nv;  // 3 x nv
  double xi[2], centre[2];
  capturePoint(c.m, c.d, xi, centre, jc);
  r[0] = xi[0] - centre[0];
  r[1] = xi[1] - centre[1];
  if (J == nullptr) return;
  const int w = 2 * nv;
  const double inv_n = sites_.empty() ? 0.0 : 1.0 / static_cast<double>(sites_.size());
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < nv; ++j) {
      J[i * w + j] = jc[i * nv + j];
      J[i * w + nv + j] = jc[i * nv + j] / omega_;
    }
  for (int site : sites_) {
    mj_jacSite(c.m, c.d, js, nullptr, site);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < nv; ++j) J[i * w + j] -= inv_n * js[i * nv + j];
  }
}

}  // namespace hrp2::cost
