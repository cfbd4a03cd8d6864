// offboard/cost/capture_point_term.cpp — capture point residual.
#include "offboard/cost/capture_point_term.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "rt/core/index.h"

namespace hrp2::cost {

CapturePointTerm::CapturePointTerm(std::string name, const mjModel* m, int root_body, std::vector<int> sites,
                                   double omega, Norm norm)
    : Term(std::move(name), 2, 0, 2 * m->nv, norm), body_(root_body), sites_(std::move(sites)), omega_(omega) {}

void CapturePointTerm::captureInitial(const mjModel* m, mjData* d, TermParams& p) const {
  if (omega_ > 0) return;
  const double z = d->subtree_com[3 * body_ + 2];
  double floor_z = 0;
  for (int site : sites_) floor_z += d->site_xpos[3 * site + 2] / static_cast<double>(sites_.size());
  const double g = std::sqrt(m->opt.gravity[0] * m->opt.gravity[0] + m->opt.gravity[1] * m->opt.gravity[1] +
                             m->opt.gravity[2] * m->opt.gravity[2]);
  p.ref.assign(1, std::sqrt(g / std::max(z - floor_z, 0.05)));
}

void CapturePointTerm::followContacts(const PhaseContacts& plan, TermParams& p) const {
  if (!followsSchedule()) return;
  p.target = {plan.support_centre[0], plan.support_centre[1], 0.0};
}

void CapturePointTerm::capturePoint(const mjModel* m, mjData* d, const TermParams& p, double* xi, double* centre,
                                    double* jc) const {
  const int nv = m->nv;
  const double omega = this->omega(p);
  mj_jacSubtreeCom(m, d, jc, body_);  // 3 x nv
  const double* com = d->subtree_com + 3 * body_;
  for (int i = 0; i < 2; ++i) {
    double cd = 0;
    for (int j = 0; j < nv; ++j) cd += jc[i * nv + j] * d->qvel[j];
    xi[i] = com[i] + cd / omega;
    double s = 0;
    for (int site : sites_) s += d->site_xpos[3 * site + i];
    centre[i] = sites_.empty() ? rt::at(p.target, i) : s / static_cast<double>(sites_.size());
  }
}

void CapturePointTerm::residual(const TermContext& c, const TermParams& p, double* r, double* J) const {
  const int nv = c.m->nv;
  double* jc = c.scratch;           // 3 x nv
  double* js = c.scratch + 3 * nv;  // 3 x nv
  double xi[2], centre[2];
  const double omega = this->omega(p);
  capturePoint(c.m, c.d, p, xi, centre, jc);
  r[0] = xi[0] - centre[0];
  r[1] = xi[1] - centre[1];
  if (J == nullptr) return;
  const int w = 2 * nv;
  const double inv_n = sites_.empty() ? 0.0 : 1.0 / static_cast<double>(sites_.size());
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < nv; ++j) {
      J[i * w + j] = jc[i * nv + j];
      J[i * w + nv + j] = jc[i * nv + j] / omega;
    }
  for (int site : sites_) {
    mj_jacSite(c.m, c.d, js, nullptr, site);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < nv; ++j) J[i * w + j] -= inv_n * js[i * nv + j];
  }
}

}  // namespace hrp2::cost

namespace hrp2::cost {

bool CapturePointTerm::insideSupport(const mjModel* m, const mjData* d, const double* xy, double margin) const {
  // Corners of every support box (site size: half extents in x, y).
  std::array<std::array<double, 2>, 64> pts{};
  int n = 0;
  for (int site : sites_) {
    const double* c = d->site_xpos + 3 * site;
    const double* R = d->site_xmat + 9 * site;
    const double sx = m->site_size[3 * site], sy = m->site_size[3 * site + 1];
    for (int a = -1; a <= 1 && n < 64; a += 2)
      for (int b = -1; b <= 1 && n < 64; b += 2) {
        rt::at(pts, n) = {c[0] + a * sx * R[0] + b * sy * R[1], c[1] + a * sx * R[3] + b * sy * R[4]};
        ++n;
      }
  }
  if (n < 3) return false;
  // Convex hull (monotone chain), then the point against every edge.
  std::sort(pts.begin(), pts.begin() + n,
            [](const auto& p, const auto& q) { return p[0] < q[0] || (p[0] == q[0] && p[1] < q[1]); });
  std::array<std::array<double, 2>, 130> hull{};
  int h = 0;
  auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  for (int i = 0; i < n; ++i) {
    while (h >= 2 && cross(rt::at(hull, h - 2), rt::at(hull, h - 1),
                           rt::at(pts, i)) <= 0)
      --h;
    rt::at(hull, h++) = rt::at(pts, i);
  }
  for (int i = n - 2, lo = h + 1; i >= 0; --i) {
    while (h >= lo && cross(rt::at(hull, h - 2), rt::at(hull, h - 1),
                            rt::at(pts, i)) <= 0)
      --h;
    rt::at(hull, h++) = rt::at(pts, i);
  }
  --h;  // the last point repeats the first
  for (int i = 0; i < h; ++i) {
    const auto& a = rt::at(hull, i);
    const auto& b = rt::at(hull, (i + 1) % h);
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double len = std::sqrt(ex * ex + ey * ey);
    if (len == 0) continue;
    // Signed distance to the left of the edge (hull counter-clockwise).
    if ((ex * (xy[1] - a[1]) - ey * (xy[0] - a[0])) / len < margin) return false;
  }
  return true;
}

}  // namespace hrp2::cost
