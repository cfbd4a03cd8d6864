// tests/layers/layer_check.cpp — reading the tree's includes against the order.
#include "tests/layers/layer_check.h"

#include <algorithm>
#include <fstream>
#include <set>

namespace hrp2::layers {
namespace fs = std::filesystem;

LayerRules projectRules() {
  LayerRules r;
  r.order = {"rt/core", "hal", "policy", "rt/estimator", "rt/runtime", "rt/robot", "drivers", "offboard", "rt/app"};
  r.exceptions = {{"drivers/sim", "offboard/model", "drivers/sim also uses offboard/model, the MJCF it simulates"}};
  r.skip = {"tests"};
  return r;
}

std::string Finding::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!include.empty()) s += "#include \"" + include + "\": ";
  return s + why;
}

namespace {

bool startsWith(const std::string& path, const std::string& folder) {
  return path == folder || (path.size() > folder.size() && path.compare(0, folder.size(), folder) == 0 &&
                            path[folder.size()] == '/');
}

std::string topOf(const std::string& path) { return path.substr(0, path.find('/')); }

// The layer of `path` (an index into rules.order), or -1.
int layerOf(const LayerRules& rules, const std::string& path) {
  int best = -1;
  std::size_t best_len = 0;
  for (std::size_t i = 0; i < rules.order.size(); ++i) {
    const std::string& f = rules.order[i];
    if (startsWith(path, f) && f.size() > best_len) {
      best = static_cast<int>(i);
      best_len = f.size();
    }
  }
  return best;
}

bool isBuildTree(const fs::path& dir) {
  const std::string name = dir.filename().string();
  return name.rfind("build", 0) == 0 || fs::exists(dir / "CMakeCache.txt");
}

bool isSource(const fs::path& p) {
  static const std::set<std::string> kExt = {".h", ".hh", ".hpp", ".c", ".cc", ".cpp", ".cxx", ".inc", ".ipp"};
  return kExt.count(p.extension().string()) != 0;
}

// The quoted name of an `#include "..."` line, or empty.
std::string includeOf(const std::string& line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return {};
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return {};
  i = line.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || line[i] != '"') return {};
  const std::size_t end = line.find('"', i + 1);
  if (end == std::string::npos) return {};
  return line.substr(i + 1, end - i - 1);
}

std::string joinOrder(const LayerRules& rules) {
  std::string s;
  for (const auto& f : rules.order) s += (s.empty() ? "" : " -> ") + f;
  return s;
}

}  // namespace

LayerReport checkTree(const fs::path& root_in, const LayerRules& rules) {
  LayerReport report;
  const fs::path root = fs::weakly_canonical(root_in);
  // The tree's top folders: what a project include starts with.
  std::set<std::string> tops;
  std::vector<fs::path> scan;
  for (const auto& e : fs::directory_iterator(root)) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.' || isBuildTree(e.path())) continue;
    tops.insert(name);
    if (std::find(rules.skip.begin(), rules.skip.end(), name) == rules.skip.end()) scan.push_back(e.path());
  }
  std::sort(scan.begin(), scan.end());
  std::vector<bool> used(rules.exceptions.size(), false);

  for (const auto& top : scan) {
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(top); it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory()) {
        const std::string name = it->path().filename().string();
        if ((!name.empty() && name[0] == '.') || isBuildTree(it->path())) it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file() && isSource(it->path())) files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const std::string rel = fs::relative(file, root).generic_string();
      ++report.files;
      const int from = layerOf(rules, rel);
      if (from < 0) {
        report.findings.push_back({rel, 0, "", "a source outside the layers (" + joinOrder(rules) + ")"});
        continue;
      }
      std::ifstream in(file);
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        const std::string inc = includeOf(line);
        if (inc.empty()) continue;
        std::string target;
        if (tops.count(topOf(inc)) != 0) {
          target = fs::path(inc).lexically_normal().generic_string();
        } else {
          // Relative to the including file, where such a file exists in the tree.
          const fs::path p = (file.parent_path() / inc).lexically_normal();
          if (!fs::exists(p)) continue;
          target = fs::relative(p, root).generic_string();
          if (target.rfind("..", 0) == 0) continue;  // outside the tree
        }
        ++report.includes;
        const int to = layerOf(rules, target);
        if (to < 0) {
          report.findings.push_back({rel, n, inc, "a file outside the layers (" + joinOrder(rules) + ")"});
          continue;
        }
        if (to <= from) continue;
        bool excepted = false;
        for (std::size_t i = 0; i < rules.exceptions.size(); ++i) {
          if (startsWith(rel, rules.exceptions[i].from) && startsWith(target, rules.exceptions[i].to)) {
            used[i] = true;
            excepted = true;
          }
        }
        if (excepted) continue;
        report.findings.push_back({rel, n, inc,
                                   "points up the layers: " + rules.order[static_cast<std::size_t>(from)] +
                                       " may not include " + rules.order[static_cast<std::size_t>(to)] + " (" +
                                       joinOrder(rules) + ")"});
      }
    }
  }
  for (std::size_t i = 0; i < rules.exceptions.size(); ++i) {
    if (!used[i]) {
      const auto& e = rules.exceptions[i];
      report.findings.push_back({"(layer rules)", 0, "",
                                 "the exception " + e.from + " -> " + e.to + " (" + e.reason +
                                     ") is used by no include: remove it"});
    }
  }
  return report;
}

}  // namespace hrp2::layers
