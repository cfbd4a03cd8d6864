// tests/layers/layers_test.cpp — the project's includes keep the layer
// order README.md documents (layer_check.h), and the check catches what it
// should on small trees written here. Cost: < 1 s.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "tests/layers/layer_check.h"

namespace hrp2::layers {
namespace {
namespace fs = std::filesystem;

TEST(Layers, EveryProjectIncludeKeepsTheDocumentedOrder) {
  const LayerReport r = checkTree(HRP2_SOURCE_DIR, projectRules());
  std::string all;
  for (const auto& f : r.findings) all += f.str() + "\n";
  EXPECT_TRUE(r.findings.empty()) << all;
  EXPECT_GT(r.files, 0);
  EXPECT_GT(r.includes, 0);
}

// A tree of files under the temporary folder, removed at the end.
class Tree {
 public:
  Tree() : root_(fs::temp_directory_path() / ("hrp2_layers_" + std::to_string(::getpid()) + "_" + std::to_string(count_++))) {
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  ~Tree() { fs::remove_all(root_); }
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  void add(const std::string& rel, const std::string& text) {
    const fs::path p = root_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  const fs::path& root() const { return root_; }

 private:
  static inline int count_ = 0;
  fs::path root_;
};

std::string findingsOf(const LayerReport& r) {
  std::string all;
  for (const auto& f : r.findings) all += f.str() + "\n";
  return all;
}

// The rules of the project, but for the exception (it needs a drivers/sim
// include in the tree to be used).
LayerRules rulesWithoutExceptions() {
  LayerRules r = projectRules();
  r.exceptions.clear();
  return r;
}

TEST(Layers, AnIncludeUpTheOrderIsNamedWithFileLineAndInclude) {
  Tree t;
  t.add("rt/core/error.h", "#pragma once\n");
  t.add("rt/runtime/tick.h", "#pragma once\n#include \"rt/core/error.h\"\n");
  t.add("hal/b.h", "#pragma once\n");
  t.add("hal/a.h",
        "#pragma once\n"
        "#include <vector>\n"
        "#include \"rt/core/error.h\"\n"
        "#include \"hal/b.h\"\n"
        "  #  include \"rt/runtime/tick.h\"  // up\n");
  const LayerReport r = checkTree(t.root(), rulesWithoutExceptions());
  ASSERT_EQ(r.findings.size(), 1u) << findingsOf(r);
  EXPECT_EQ(r.findings[0].file, "hal/a.h");
  EXPECT_EQ(r.findings[0].line, 5);
  EXPECT_EQ(r.findings[0].include, "rt/runtime/tick.h");
  EXPECT_NE(r.findings[0].str().find("hal/a.h:5: #include \"rt/runtime/tick.h\": points up the layers: hal may not "
                                     "include rt/runtime"),
            std::string::npos)
      << r.findings[0].str();
  EXPECT_EQ(r.files, 4);
  EXPECT_EQ(r.includes, 4);
}

TEST(Layers, FoldersOfOneLayerIncludeEachOtherAndTheNewOffboardFoldersAreOffboard) {
  Tree t;
  t.add("drivers/can/bus.h", "#pragma once\n#include \"drivers/dds/link.h\"\n");
  t.add("drivers/dds/link.h", "#pragma once\n#include \"rt/runtime/tick.h\"\n");
  t.add("rt/runtime/tick.h", "#pragma once\n");
  t.add("offboard/launch/launcher.cpp",
        "#include \"offboard/judge/judge.h\"\n#include \"drivers/can/bus.h\"\n#include \"offboard/model/m.h\"\n");
  t.add("offboard/judge/judge.h", "#pragma once\n#include \"offboard/launch/launcher.h\"\n");
  t.add("offboard/launch/launcher.h", "#pragma once\n");
  t.add("offboard/model/m.h", "#pragma once\n");
  t.add("rt/app/main.cpp", "#include \"offboard/launch/launcher.h\"\n#include \"rt/runtime/tick.h\"\n");
  t.add("offboard/judge/bad.cpp", "#include \"rt/app/app.h\"\n");
  t.add("rt/app/app.h", "#pragma once\n");
  const LayerReport r = checkTree(t.root(), rulesWithoutExceptions());
  ASSERT_EQ(r.findings.size(), 1u) << findingsOf(r);
  EXPECT_EQ(r.findings[0].str().rfind("offboard/judge/bad.cpp:1: #include \"rt/app/app.h\": points up", 0), 0u)
      << r.findings[0].str();
}

TEST(Layers, AnExceptionAllowsOnlyItsFolderAndAnUnusedOneIsReported) {
  Tree t;
  t.add("offboard/model/hrp2_model.h", "#pragma once\n");
  t.add("drivers/sim/plant.h", "#pragma once\n#include \"offboard/model/hrp2_model.h\"\n");
  t.add("drivers/can/bus.h", "#pragma once\n#include \"offboard/model/hrp2_model.h\"\n");
  LayerReport r = checkTree(t.root(), projectRules());
  ASSERT_EQ(r.findings.size(), 1u) << findingsOf(r);
  EXPECT_EQ(r.findings[0].file, "drivers/can/bus.h");
  EXPECT_EQ(r.findings[0].line, 2);

  Tree bare;
  bare.add("hal/a.h", "#pragma once\n");
  r = checkTree(bare.root(), projectRules());
  ASSERT_EQ(r.findings.size(), 1u) << findingsOf(r);
  EXPECT_NE(r.findings[0].why.find("drivers/sim -> offboard/model"), std::string::npos) << r.findings[0].str();
  EXPECT_NE(r.findings[0].why.find("used by no include"), std::string::npos) << r.findings[0].str();
}

TEST(Layers, RelativeIncludesAreResolvedAndSystemOrGeneratedOnesSkipped) {
  Tree t;
  t.add("rt/app/main.h", "#pragma once\n");
  t.add("hal/sub/c.cpp",
        "#include \"c.h\"\n"             // beside it: same layer
        "#include \"policy.h\"\n"        // generated into the build tree: not here, skipped
        "#include \"yaml-cpp/yaml.h\"\n" // not a top folder: skipped
        "#include \"../../rt/app/main.h\"\n");
  t.add("hal/sub/c.h", "#pragma once\n");
  const LayerReport r = checkTree(t.root(), rulesWithoutExceptions());
  ASSERT_EQ(r.findings.size(), 1u) << findingsOf(r);
  EXPECT_EQ(r.findings[0].file, "hal/sub/c.cpp");
  EXPECT_EQ(r.findings[0].line, 4);
  EXPECT_NE(r.findings[0].why.find("hal may not include rt/app"), std::string::npos) << r.findings[0].str();
  EXPECT_EQ(r.includes, 2);
}

TEST(Layers, TestsBuildTreesAndDotFoldersAreNotReadAndNoSourceIncludesTests) {
  Tree t;
  t.add("rt/app/main.h", "#pragma once\n");
  t.add("tests/x_test.cpp", "#include \"rt/app/main.h\"\n");
  t.add("build/hal/gen.h", "#include \"rt/app/main.h\"\n");
  t.add("out-tree/CMakeCache.txt", "");
  t.add("out-tree/hal/gen.h", "#include \"rt/app/main.h\"\n");
  t.add(".git/hal/x.h", "#include \"rt/app/main.h\"\n");
  t.add("offboard/mpc/x.cpp", "#include \"tests/helpers.h\"\n");
  const LayerReport r = checkTree(t.root(), rulesWithoutExceptions());
  ASSERT_EQ(r.findings.size(), 1u) << findingsOf(r);
  EXPECT_EQ(r.findings[0].file, "offboard/mpc/x.cpp");
  EXPECT_NE(r.findings[0].why.find("a file outside the layers"), std::string::npos) << r.findings[0].str();
  EXPECT_EQ(r.files, 2);
}

TEST(Layers, ASourceInAFolderOfNoLayerIsReported) {
  Tree t;
  t.add("rt/newthing/a.h", "#pragma once\n");
  t.add("doc/example.cpp", "int main() { return 0; }\n");
  const LayerReport r = checkTree(t.root(), rulesWithoutExceptions());
  ASSERT_EQ(r.findings.size(), 2u) << findingsOf(r);
  EXPECT_EQ(r.findings[0].file, "doc/example.cpp");
  EXPECT_EQ(r.findings[1].file, "rt/newthing/a.h");
  EXPECT_NE(r.findings[1].why.find("a source outside the layers"), std::string::npos) << r.findings[1].str();
}

}  // namespace
}  // namespace hrp2::layers
