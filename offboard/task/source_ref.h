// offboard/task/source_ref.h — where in a YAML file something came from.
//
// Owns the one form every YAML error of the project takes (task files,
// scenario files): "file:line: field 'f': what". Parsed entries keep their
// SourceRef, so errors found later (binding a task to a model, checking a
// scenario against its task) still name the file, the line and the field.
#pragma once

#include <string>

#include "rt/core/error.h"

namespace hrp2::task {

struct SourceRef {
  std::string file;
  int line = 0;  // 1-based; 0 when unknown
  // "file:line: field 'f': what"
  Error error(const std::string& field, const std::string& what) const;
};

}  // namespace hrp2::task
