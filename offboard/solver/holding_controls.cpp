// offboard/solver/holding_controls.cpp — inverse dynamics at zero acceleration.
#include "offboard/solver/holding_controls.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "offboard/solver/mujoco_support.h"

namespace hrp2::solver {

Expected<HoldingResult> holdingControls(const mjModel* m, mjData* d, const ControlMap& controls, double* u) {
  std::vector<char> driven(static_cast<std::size_t>(m->nv), 0);
  Status st = mj::guarded("holding controls", [&] {
    std::fill(d->qacc, d->qacc + m->nv, 0.0);
    mj_inverse(m, d);
  });
  if (!st) return st.error();
  for (int c = 0; c < controls.nu(); ++c) {
    const int a = controls.actuator[static_cast<std::size_t>(c)];
    const int j = m->actuator_trnid[2 * a];
    if (m->actuator_trntype[a] != mjTRN_JOINT || j < 0 ||
        (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE))
      return makeError("holding controls: actuator " + std::to_string(a) + " does not drive one hinge/slide joint");
    const int dof = m->jnt_dofadr[j];
    driven[static_cast<std::size_t>(dof)] = 1;
    const double gear = m->actuator_gear[6 * a];
    const double gain = m->actuator_gainprm[mjNGAIN * a];
    if (m->actuator_biastype[a] == mjBIAS_AFFINE && m->actuator_biasprm[mjNBIAS * a + 1] != 0) {
      // Position servo mu = K1 (u - q) - K2 qdot: u = q + mu / K1.
      const double k1 = -m->actuator_biasprm[mjNBIAS * a + 1];
      u[c] = d->qpos[m->jnt_qposadr[j]] + d->qfrc_inverse[dof] / (k1 * gear);
    } else {
      u[c] = d->qfrc_inverse[dof] / (gain * gear);
    }
  }
  controls.clamp(u);
  HoldingResult r;
  double s = 0;
  for (int i = 0; i < m->nv; ++i)
    if (!driven[static_cast<std::size_t>(i)]) s += d->qfrc_inverse[i] * d->qfrc_inverse[i];
  r.base_residual = std::sqrt(s);
  return r;
}

}  // namespace hrp2::solver
