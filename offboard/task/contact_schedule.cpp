// offboard/task/contact_schedule.cpp — footholds by their rules, phase by phase.
#include "offboard/task/contact_schedule.h"

#include <algorithm>
#include <cmath>

#include "offboard/cost/foothold_term.h"
#include "rt/core/index.h"

namespace hrp2::task {
namespace {

// Rz(a) · R (a turn about the world's vertical).
std::array<double, 9> turned(const std::array<double, 9>& R, double a) {
  const double c = std::cos(a), s = std::sin(a);
  std::array<double, 9> out{};
  for (int j = 0; j < 3; ++j) {
    out[0 + j] = c * R[0 + j] - s * R[3 + j];
    out[3 + j] = s * R[0 + j] + c * R[3 + j];
    out[6 + j] = R[6 + j];
  }
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

cost::Placement landing(const TaskSpec& spec, const SwingSpec& sw, int limb, const std::vector<cost::Placement>& at) {
  const cost::Placement& own = rt::at(at, limb);
  cost::Placement to;
  to.R = turned(own.R, sw.yaw_deg * M_PI / 180.0);
  if (sw.to.kind == FootholdRule::Kind::kAt) {
    to.p = {sw.to.xyz[0], sw.to.xyz[1], sw.to.has_z ? sw.to.xyz[2] : own.p[2]};
    return to;
  }
  const int from = sw.to.from.empty() ? limb : spec.contactIndex(sw.to.from);
  const cost::Placement& base = rt::at(at, from);
  const double psi = heading(base), c = std::cos(psi), s = std::sin(psi);
  to.p = {base.p[0] + c * sw.to.xyz[0] - s * sw.to.xyz[1], base.p[1] + s * sw.to.xyz[0] + c * sw.to.xyz[1],
          base.p[2] + (sw.to.has_z ? sw.to.xyz[2] : 0.0)};
  return to;
}

// Phase `ph` from the footholds `at` (each limb's at the phase's start):
// into pc (sized), and `next`, the footholds at its end.
void resolvePhase(const TaskSpec& spec, const std::vector<std::string>& limbs, const PhaseSpec& ph,
                  const std::vector<cost::Placement>& at, cost::PhaseContacts& pc, std::vector<cost::Placement>& next) {
  const int n = static_cast<int>(limbs.size());
  for (int l = 0; l < n; ++l) {
    const std::string& name = rt::at(limbs, l);
    cost::LimbPlan& lp = rt::at(pc.limbs, l);
    lp.from = lp.to = rt::at(at, l);
    lp.height = 0;
    const auto sw = ph.swings.find(name);
    if (sw != ph.swings.end()) {
      lp.mode = cost::ContactMode::kSwing;
      lp.to = landing(spec, sw->second, l, at);
      lp.height = sw->second.height;
    } else {
      lp.mode = ph.contacts && contains(*ph.contacts, name) ? cost::ContactMode::kStance : cost::ContactMode::kFree;
    }
    rt::at(next, l) = lp.to;
  }
  pc.support_centre = {0.0, 0.0};
  for (int l : pc.support) {
    pc.support_centre[0] += rt::at(at, l).p[0] / static_cast<double>(pc.support.size());
    pc.support_centre[1] += rt::at(at, l).p[1] / static_cast<double>(pc.support.size());
  }
}

}  // namespace

double heading(const cost::Placement& p) noexcept { return std::atan2(p.R[3], p.R[0]); }

ContactSchedule resolveContactSchedule(const TaskSpec& spec, const std::vector<cost::Placement>& initial) {
  ContactSchedule s;
  const auto n = spec.contacts.size();
  for (const auto& c : spec.contacts) s.limbs.push_back(c.name);
  PhaseSpec all;  // a task without phases: one, every limb in contact (the parser's defaults)
  all.contacts = s.limbs;
  all.support = s.limbs;
  const std::size_t np = std::max<std::size_t>(spec.phases.size(), 1);
  s.footholds.assign(np + 1, initial);
  for (auto& f : s.footholds) f.resize(n);
  s.phases.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    const PhaseSpec& ph = spec.phases.empty() ? all : spec.phases[p];
    cost::PhaseContacts& pc = s.phases[p];
    pc.limbs.resize(n);
    if (ph.support)
      for (const auto& name : *ph.support) pc.support.push_back(spec.contactIndex(name));
    resolvePhase(spec, s.limbs, ph, s.footholds[p], pc, s.footholds[p + 1]);
  }
  return s;
}

void reanchor(ContactSchedule& s, const TaskSpec& spec, int phase, int limb, const cost::Placement& at) {
  if (spec.phases.empty() || phase < 0 || phase >= static_cast<int>(s.phases.size())) return;
  rt::at(rt::at(s.footholds, phase), limb) = at;
  for (int p = phase; p < static_cast<int>(s.phases.size()); ++p)
    resolvePhase(spec, s.limbs, rt::at(spec.phases, p), rt::at(s.footholds, p), rt::at(s.phases, p),
                 rt::at(s.footholds, p + 1));
}

cost::Placement landedAt(const cost::Placement& planned, const cost::Placement& measured) {
  cost::Placement out;
  out.p = {measured.p[0], measured.p[1], planned.p[2]};
  out.R = turned(planned.R, heading(measured) - heading(planned));
  return out;
}

PlannedLimb plannedAt(const ContactSchedule& s, int phase, int limb, double t0, double t1, double t) {
  const cost::LimbPlan& lp = rt::at(rt::at(s.phases, phase).limbs, limb);
  cost::TermParams p;
  cost::FootholdTerm::writePlan(lp, p.ref);
  p.phase_t0 = t0;
  p.phase_t1 = t1;
  PlannedLimb out;
  out.mode = lp.mode;
  cost::FootholdTerm::reference(p, t, out.at.p.data(), out.at.R.data());
  return out;
}

}  // namespace hrp2::task
