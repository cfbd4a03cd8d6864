// tests/fuzz/fuzz_task_yaml.cpp — bytes as a task file (offboard/task: the
// YAML parser hrp2-mpc --task=FILE runs). No crash, no hang, an error is one
// line, and every number of an accepted task is finite and in its range.
#include <cmath>
#include <string>

#include "offboard/task/task_spec.h"
#include "tests/fuzz/fuzz_support.h"

using namespace hrp2;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto t = task::parseTaskText(text, "fuzz.yaml");
  if (!t) {
    HRP2_FUZZ_REQUIRE(!t.error().message.empty());
    return 0;
  }
  HRP2_FUZZ_REQUIRE(std::isfinite(t->dt) && t->dt > 0);
  HRP2_FUZZ_REQUIRE(t->knots >= 2 && t->knots <= 63);
  HRP2_FUZZ_REQUIRE(std::isfinite(t->terminal_scale) && t->terminal_scale >= 0);
  HRP2_FUZZ_REQUIRE(std::isfinite(t->target_speed) && t->target_speed >= 0);
  HRP2_FUZZ_REQUIRE(!t->terms.empty());
  HRP2_FUZZ_REQUIRE(std::isfinite(t->model.contact_timeconst) && t->model.contact_timeconst > 0);
  HRP2_FUZZ_REQUIRE(t->model.effort_scale > 0 && t->model.effort_scale <= 1);
  for (const auto& term : t->terms) {
    HRP2_FUZZ_REQUIRE(std::isfinite(term.weight) && term.weight >= 0);
    HRP2_FUZZ_REQUIRE(std::isfinite(term.norm.p) && term.norm.p > 0);
    HRP2_FUZZ_REQUIRE(std::isfinite(term.orientation_scale) && std::isfinite(term.com_height));
    if (term.target) HRP2_FUZZ_REQUIRE(fuzz::allFinite(*term.target));
    HRP2_FUZZ_REQUIRE(fuzz::allFinite(term.reference_values));
    for (const auto& [key, v] : term.values) {
      if (const auto* x = std::get_if<double>(&v)) HRP2_FUZZ_REQUIRE(std::isfinite(*x));
      if (const auto* xs = std::get_if<std::vector<double>>(&v)) HRP2_FUZZ_REQUIRE(fuzz::allFinite(*xs));
    }
  }
  for (const auto& ph : t->phases) {
    // A phase without `duration` lasts forever (infinity is the default, not an input).
    HRP2_FUZZ_REQUIRE(ph.duration > 0 && std::isfinite(ph.min_duration) && ph.min_duration >= 0);
    if (ph.until) HRP2_FUZZ_REQUIRE(std::isfinite(ph.until->below) && ph.until->below > 0);
    for (const auto& [name, p] : ph.targets) HRP2_FUZZ_REQUIRE(fuzz::allFinite(p));
    for (const auto& [name, w] : ph.weights) HRP2_FUZZ_REQUIRE(std::isfinite(w) && w >= 0);
  }
  return 0;
}
