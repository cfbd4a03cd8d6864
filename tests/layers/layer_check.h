// tests/layers/layer_check.h — the layer order, checked on the #include lines.
//
// Owns the rule README.md ("Repository") states: each layer includes only
// those before it, rt/core -> hal -> policy -> rt/estimator -> rt/runtime
// -> drivers -> offboard -> rt/app, folders of one layer include each
// other freely, and the documented exceptions, each with its reason. The
// check reads every source and header of the tree (not tests/, not build
// trees, not dot folders), takes the #include "..." lines that name a
// project file (a path starting with one of the tree's top folders, or one
// relative to the including file that exists), and reports each that
// points up the order, each source outside the layers, and each exception
// no include needs (so the list stays true). System and generated headers
// (<...>, "policy.h" from the IDL) are not the project's and are skipped.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hrp2::layers {

struct LayerRules {
  // Folders, the lowest layer first; a folder is in the layer of its
  // longest listed prefix ("rt/core/x" in rt/core, "offboard/launch" in offboard).
  std::vector<std::string> order;
  struct Exception {
    std::string from, to;  // folder prefixes: `from` may include `to`
    std::string reason;
  };
  std::vector<Exception> exceptions;
  // Top folders whose sources are not the project's layers (tests/).
  std::vector<std::string> skip;
};

// The order and exceptions README.md documents.
LayerRules projectRules();

struct Finding {
  std::string file;  // relative to the root
  int line = 0;      // 0: the whole file or the rules
  std::string include;
  std::string why;
  // "file:line: #include \"x\": why"
  std::string str() const;
};

struct LayerReport {
  std::vector<Finding> findings;
  int files = 0;     // sources and headers read
  int includes = 0;  // project includes checked
};

LayerReport checkTree(const std::filesystem::path& root, const LayerRules& rules);

}  // namespace hrp2::layers
