// offboard/cost/contact_plan.h — one phase's planned contacts, as cost terms see them.
//
// Owns the plain form of a contact schedule for one phase (resolved from a
// task file by offboard/task/contact_schedule.h): per limb whether it is in
// contact (stance, held at its foothold), swinging from one foothold to
// the next (along a bump of `height`, landing at the phase's end) or free,
// and the capture point's support set with its centre (the mean of the
// support limbs' footholds, horizontal). Terms that follow the schedule
// (Term::followContacts: foothold_term.h, the capture point's `support:
// schedule`) copy what they need into their parameters once per phase, so
// evaluating them reads only TermParams. No MuJoCo, no allocation after
// set-up.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace hrp2::cost {

// A site's placement in the world: position and rotation (row-major, as
// MuJoCo's site_xmat).
struct Placement {
  std::array<double, 3> p{};
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

enum class ContactMode : std::uint8_t { kFree = 0, kStance = 1, kSwing = 2 };

struct LimbPlan {
  ContactMode mode = ContactMode::kStance;
  Placement from;     // the foothold it holds (stance) or leaves (swing)
  Placement to;       // the foothold it lands on (swing); = from in stance
  double height = 0;  // swing: the bump above the straight line, m
};

struct PhaseContacts {
  std::vector<LimbPlan> limbs;           // in the task's contacts order
  std::vector<int> support;              // limb indices
  std::array<double, 2> support_centre{};  // mean of the support limbs' footholds (x, y)
};

}  // namespace hrp2::cost
