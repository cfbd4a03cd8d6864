// offboard/task/task_spec.h — a task file, parsed but not yet bound to a model.
//
// Owns the in-memory form of a task YAML file (see tasks/README.md for the
// format): which model variant to plan on, which joints are controls, the
// horizon, the cost terms with their weights, norms, sites and targets, and
// the phases (a sequence of cost functions that differ in targets and
// weights, switched after a duration or when a condition holds). Every
// entry keeps the file and line it came from, so errors found later, when
// the spec is bound to a model (task_builder.h), still name file, line and
// field. Parsing checks syntax, types and unknown fields; nothing here
// needs MuJoCo. A task that makes and breaks contacts also has a contact
// schedule: the limbs that may touch (`contacts`) and, per phase, which of
// them are in contact, which swing to a new foothold and the capture
// point's support set (tasks/README.md, "Contact schedules";
// contact_schedule.h resolves it to placements).
#pragma once

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "offboard/cost/norm.h"
#include "offboard/model/model_variant.h"
#include "offboard/task/source_ref.h"
#include "rt/core/error.h"

namespace hrp2::task {

struct ModelSpec {
  model::Scene scene = model::Scene::kFlat;              // flat | table
  model::Actuation actuation = model::Actuation::kTorque;  // torque | position
  std::string integrator = "euler";  // euler | implicit (planning copy)
  int solver_iterations = 10;
  double contact_timeconst = 0.04;   // s
  // Torque-driven: the planner's torque bounds as a fraction of the joints'
  // effort limits, leaving the servos that execute the plan headroom for
  // their damping and the feedback.
  double effort_scale = 1.0;
  // The identified model (hrp2-sysid's file: servo gains, mass scale) every
  // planning copy, the predictor and the servo-target conversion use; a
  // relative path in a task file is relative to that file. Empty: the HAL's
  // estimates.
  std::string gains_file;
  // Geoms that keep their collisions in the planning copy (e.g. the floor
  // and the soles; the hands and the table top): every other geom neither
  // collides nor is collided with, so the collision detection of every
  // perturbed step skips them. Empty: all, as in the robot file.
  std::vector<std::string> contacts;
  SourceRef where;
};

struct ControlsSpec {
  bool all = true;                   // every actuator, minus `exclude`
  std::vector<std::string> include;  // joint names, when not all
  std::vector<std::string> exclude;
  SourceRef where;
};

struct NormSpec {
  cost::NormKind type = cost::NormKind::kQuadratic;  // quadratic | smooth_l2
  double p = 0.01;
};

// A field that a registered type adds (term_types.h), as its read stored it.
using TermValue = std::variant<double, std::string, std::vector<double>, std::vector<std::string>>;

// The fields of the shipped types are members; a type's own are in values.
struct TermSpec {
  std::string name, type;
  double weight = 0;
  NormSpec norm;
  std::string site, body;
  std::vector<std::string> support;  // capture_point: support sites
  std::vector<std::string> joints;   // empty: every hinge
  std::optional<std::array<double, 3>> target;
  std::string target_name;           // default: the term name
  double orientation_scale = 1.0;    // site_placement
  double com_height = 0;             // capture_point: ω = sqrt(g / com_height) (0: measured at start)
  std::string reference = "initial"; // posture: initial | values; control: zero | holding | values
  std::vector<double> reference_values;
  bool support_from_schedule = false;  // capture_point `support: schedule`: the phases' support sets
  std::map<std::string, TermValue> values;  // fields added by a registered type, by key
  SourceRef where;
  std::map<std::string, int> field_line;  // for errors on individual fields
  SourceRef at(const std::string& field) const;
  // values[key] when it holds a T, else null.
  template <class T>
  const T* value(const std::string& key) const {
    const auto it = values.find(key);
    return it == values.end() ? nullptr : std::get_if<T>(&it->second);
  }
};

struct ConditionSpec {
  std::string term;  // "the residual of `term` has norm below `below`"
  double below = 0;
};

// Where a swinging limb lands: a world point, or an offset in the heading
// frame of a limb's foothold (its own previous one unless `from` names
// another limb). z: the base foothold's height unless given.
struct FootholdRule {
  enum class Kind { kAt, kOffset };
  Kind kind = Kind::kOffset;
  std::array<double, 3> xyz{};
  bool has_z = false;
  std::string from;  // kOffset: the limb whose foothold the offset is from (empty: the swinging limb)
};

// A limb leaving its foothold at the phase's start and landing at the new
// one at its end, along a bump `height` above the straight line, turning
// by `yaw_deg` about the vertical (relative to its previous foothold).
struct SwingSpec {
  FootholdRule to;
  double height = 0.05;  // m (jrl-walkgen's HRP-2 step height)
  double yaw_deg = 0;
  SourceRef where;
};

struct PhaseSpec {
  std::string name;
  double duration = std::numeric_limits<double>::infinity();  // s, then the next phase
  std::optional<ConditionSpec> until;                        // or when this holds
  double min_duration = 0;                                   // a condition is checked after this
  std::map<std::string, std::array<double, 3>> targets;      // by target name
  std::map<std::string, double> weights;                     // by term name
  // The contact schedule (tasks with a `contacts` section): limbs in
  // contact (unset: the previous phase's, plus the limbs that landed at its
  // end, minus those that swing now), the capture point's support set
  // (unset: the phase's contacts), and the limbs that swing, by limb name.
  std::optional<std::vector<std::string>> contacts;
  std::optional<std::vector<std::string>> support;
  std::map<std::string, SwingSpec> swings;
  SourceRef where;
};

// A limb that may make and break contact (a sole, a hand): its site, whose
// placement at task start is its first foothold.
struct ContactSpec {
  std::string name;
  std::string site;
  SourceRef where;
};

struct TaskSpec {
  std::string name;
  std::string file;
  std::string description;
  ModelSpec model;
  ControlsSpec controls;
  int knots = 25;
  double dt = 0.02;
  double terminal_scale = 1.0;
  // false (default): a phase change applies to the whole horizon when the
  // phase begins (the paper's sequence of cost functions); true: knots
  // beyond a duration-limited phase's end already use the next phase.
  bool phase_lookahead = false;
  // m/s: a tracked target's reference moves towards its goal at most this
  // fast (0: the goal at once).
  double target_speed = 0;
  std::vector<TermSpec> terms;
  std::vector<PhaseSpec> phases;  // empty: one phase with the terms' own weights and targets
  std::vector<ContactSpec> contacts;  // the contact schedule's limbs, in file order (empty: none)
  // The index of the limb named `limb` in contacts, or -1.
  int contactIndex(const std::string& limb) const;
};

class TermTypes;  // term_types.h: the cost-term types a file may name

// With the shipped term types (TermTypes::shipped()), or with `types`.
Expected<TaskSpec> parseTaskFile(const std::string& path);
Expected<TaskSpec> parseTaskFile(const std::string& path, const TermTypes& types);
// `source` names the text in messages (a file name).
Expected<TaskSpec> parseTaskText(const std::string& yaml, const std::string& source);
Expected<TaskSpec> parseTaskText(const std::string& yaml, const std::string& source, const TermTypes& types);

}  // namespace hrp2::task
