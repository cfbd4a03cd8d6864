// offboard/sysid/report.cpp — the table, the gains file's comment, the mass lines.
#include "offboard/sysid/report.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace hrp2::sysid {
namespace {

[[gnu::format(printf, 2, 3)]] void add(std::string& s, const char* fmt, ...) {
  va_list ap, again;
  va_start(ap, fmt);
  va_copy(again, ap);
  const int n = std::vsnprintf(nullptr, 0, fmt, ap);
  va_end(ap);
  if (n > 0) {
    const std::size_t at = s.size();
    s.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(s.data() + at, static_cast<std::size_t>(n) + 1, fmt, again);
    s.resize(at + static_cast<std::size_t>(n));
  }
  va_end(again);
}

std::string jointName(int j) { return std::string(hal::joints()[static_cast<std::size_t>(j)].name); }

}  // namespace

std::string fitTable(const IdentifyResult& r, const model::ServoGains* truth, double* max_err_pct) {
  std::string s;
  add(s, "%-14s %10s %10s %8s %8s %8s %8s", "joint", "K1", "K2", "se_K1%", "se_K2%", "f_Nm", "se_f_Nm");
  if (truth != nullptr) add(s, " %10s %10s %8s %8s", "K1_true", "K2_true", "err_K1%", "err_K2%");
  add(s, " %10s %6s\n", "rms_rad", "evals");
  double worst = 0;
  for (const auto& f : r.fits) {
    const auto k = static_cast<std::size_t>(f.joint);
    add(s, "%-14s %10.2f %10.3f %8.2f %8.2f %8.3f %8.3f", jointName(f.joint).c_str(), f.gains.k1, f.gains.k2,
        100 * f.rel_std_error_k1, 100 * f.rel_std_error_k2, f.friction_nm, f.std_error_friction_nm);
    if (truth != nullptr) {
      const auto& t = truth->joint[k];
      const double e1 = 100 * std::abs(f.gains.k1 - t.k1) / t.k1, e2 = 100 * std::abs(f.gains.k2 - t.k2) / t.k2;
      worst = std::max({worst, e1, e2});
      add(s, " %10.2f %10.3f %8.2f %8.2f", t.k1, t.k2, e1, e2);
    }
    add(s, " %10.2e %6d%s\n", f.rms_error_rad, f.evaluations, f.refitted ? " (refitted: see below)" : "");
  }
  if (r.refits > 0) {
    add(s, "refitted %d outlier fit%s (residual over 5x the median joint's) from the other joints' ratios\n", r.refits,
        r.refits == 1 ? "" : "s");
  }
  add(s, "command latency %.0f ms (scan cost:", 1e3 * r.latency_s);
  for (double c : r.latency_scan_cost) add(s, " %.3g", c);
  s += ")\n";
  if (max_err_pct != nullptr) *max_err_pct = worst;
  return s;
}

std::string provenance(const std::string& what, const IdentifyResult& r) {
  std::string s = what + "\ncommand latency found " + std::to_string(static_cast<int>(std::lround(1e3 * r.latency_s))) +
                  " ms\nper joint: standard errors of K1, K2 (%), dry friction (Nm) +- its standard error";
  for (const auto& f : r.fits) {
    add(s, "\n  %-13s se %.2f %% / %.2f %%, friction %.3f +- %.3f Nm", jointName(f.joint).c_str(),
        100 * f.rel_std_error_k1, 100 * f.rel_std_error_k2, f.friction_nm, f.std_error_friction_nm);
  }
  return s;
}

std::string massComment(const MassFit& fit, const std::string& log_path) {
  std::string s;
  add(s,
      "mass from standing still (%s, %zu rows): %.2f kg above the ankle sensors, the model %.2f kg\n"
      "centre of pressure (%.1f, %.1f) mm, the model's CoM (%.1f, %.1f) mm: offset (%.1f, %.1f) mm (not applied)",
      log_path.c_str(), fit.rows, fit.measured_kg, fit.model_kg, 1e3 * fit.cop_m[0], 1e3 * fit.cop_m[1],
      1e3 * fit.model_com_m[0], 1e3 * fit.model_com_m[1], 1e3 * fit.com_offset_m[0], 1e3 * fit.com_offset_m[1]);
  return s;
}

std::string massReport(const MassFit& fit, const std::string& log_path) {
  std::string s = massComment(fit, log_path);
  add(s, "\nmass scale %.4f (vertical force scatter %.2f %%)\n", fit.mass_scale, 100 * fit.force_scatter);
  return s;
}

std::string massResult(const MassFit& fit) {
  std::string s;
  add(s, "RESULT sysid-mass mass_scale=%.4f com_offset_x_mm=%.1f com_offset_y_mm=%.1f\n", fit.mass_scale,
      1e3 * fit.com_offset_m[0], 1e3 * fit.com_offset_m[1]);
  return s;
}

}  // namespace hrp2::sysid
