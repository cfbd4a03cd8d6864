// offboard/task/schedule_parser.h — the contact schedule's part of a task file.
//
// Owns the reads of a task file's contact schedule (tasks/README.md,
// "Contact schedules"): the `contacts` section (the limbs that may touch,
// each with its site), each phase's `contacts`, `support` and `swing`
// fields, and the checks that tie them together once the whole file is
// read — every name a declared limb, a swinging limb not in contact, the
// support set within the phase's contacts and not empty where a capture
// point follows it, a swing in a phase of known duration, the phases
// planned ahead (phase_lookahead). Errors name the file, the line and the
// field, as every task-file error. Used by task_parser.cpp only.
#pragma once

#include <yaml-cpp/yaml.h>

#include <vector>

#include "offboard/task/task_spec.h"
#include "offboard/task/yaml_reader.h"

namespace hrp2::task {

// The phase keys this part reads.
inline constexpr const char* kScheduleKeys[] = {"contacts", "support", "swing"};

Status parseContacts(const YamlReader& r, const YAML::Node& n, std::vector<ContactSpec>& out);
// The schedule fields of phase `n` (already known to be a mapping) into p.
Status parsePhaseSchedule(const YamlReader& r, const YAML::Node& n, PhaseSpec& p);
// Once every section is read: the cross-checks of the header note.
// `lookahead_given`: the file set phase_lookahead itself (else it
// defaults to true in a task with contacts).
Status checkSchedule(const YamlReader& r, const YAML::Node& root, bool lookahead_given, TaskSpec& t);

}  // namespace hrp2::task
