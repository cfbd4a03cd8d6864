// tests/sysid: hrp2-sysid flow's edges — bad plant keys are bad input, a
// model made on the same keys by the same program is reused and judged, any
// other is not. (The flow's identification itself is hil_identify_realistic,
// minutes of CPU.)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "offboard/sysid/flow.h"

namespace fs = std::filesystem;
namespace sysid = hrp2::sysid;

namespace {

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("hrp2_flow_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
}

std::string runQuiet(const sysid::FlowOptions& o, hrp2::Expected<sysid::FlowResult>& r) {
  std::FILE* out = std::tmpfile();
  r = sysid::runFlow(o, out);
  std::rewind(out);
  std::string text;
  for (int c = std::fgetc(out); c != EOF; c = std::fgetc(out)) text += static_cast<char>(c);
  std::fclose(out);
  return text;
}

TEST(SysidFlow, BadKeysAndOptionsAreBadInput) {
  const fs::path dir = tempDir("bad");
  sysid::FlowOptions o;
  o.out_dir = dir.string();
  hrp2::Expected<sysid::FlowResult> r = hrp2::makeError("not run");
  for (const char* keys : {"plant=realistic,scene=flat", "log=x.csv", "mode=wall", "plant=foo", "seed=-1", "bogus=1"}) {
    o.plant_keys = keys;
    runQuiet(o, r);
    ASSERT_FALSE(r.ok()) << keys;
    EXPECT_EQ(r.error().code, hrp2::ErrorCode::kInvalid) << keys << ": " << r.error().message;
    EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
  }
  o.plant_keys = "plant=realistic";
  o.threads = 0;
  runQuiet(o, r);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, hrp2::ErrorCode::kInvalid);
  EXPECT_FALSE(fs::exists(dir / "gains.yaml"));
  fs::remove_all(dir);
}

// The shipped model, as if the flow had made it on plant=realistic.
struct Kept {
  fs::path dir, program;
  sysid::FlowOptions options;
};
Kept keptModel(const std::string& name) {
  Kept k;
  k.dir = tempDir(name);
  k.program = k.dir / "hrp2-sysid";
  writeFile(k.program, "a program");
  fs::copy_file(HRP2_SHIPPED_MODEL, k.dir / "gains.yaml");
  writeFile(k.dir / "plant_args", "plant=realistic\n");
  fs::last_write_time(k.dir / "gains.yaml", fs::last_write_time(k.program) + std::chrono::seconds(1));
  k.options.plant_keys = "plant=realistic";
  k.options.out_dir = k.dir.string();
  k.options.program = k.program.string();
  return k;
}

TEST(SysidFlow, ReusesAModelMadeOnTheSameKeysByThisProgramAndJudgesIt) {
  Kept k = keptModel("reuse");
  ASSERT_TRUE(sysid::canReuse(k.options));
  hrp2::Expected<sysid::FlowResult> r = hrp2::makeError("not run");
  const std::string text = runQuiet(k.options, r);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->reused);
  EXPECT_EQ(r->label, "realistic");
  // The judgement is the judge's on that file.
  auto model = hrp2::model::readModelFile(HRP2_SHIPPED_MODEL);
  ASSERT_TRUE(model.ok());
  auto j = sysid::judgeModel("plant=realistic", model.value());
  ASSERT_TRUE(j.ok());
  EXPECT_EQ(r->judged.gains_max_error_pct, j->gains_max_error_pct);
  EXPECT_EQ(r->judged.mass_error_pct, j->mass_error_pct);
  EXPECT_NE(text.find("identify: reusing " + k.options.out_dir + "/gains.yaml (identified on 'plant=realistic')"),
            std::string::npos) << text;
  EXPECT_NE(text.find(sysid::judgementResult(j.value(), "realistic")), std::string::npos) << text;
  EXPECT_NE(text.find("identify: " + sysid::judgementLine(j.value())), std::string::npos) << text;
  EXPECT_TRUE(fs::exists(k.dir / "judge.txt"));
  fs::remove_all(k.dir);
}

TEST(SysidFlow, IdentifiesAgainOnOtherKeysAStaleModelOrForce) {
  Kept k = keptModel("stale");
  sysid::FlowOptions o = k.options;
  o.plant_keys = "plant=realistic,seed=2";
  EXPECT_FALSE(sysid::canReuse(o)) << "other keys";
  o = k.options;
  o.force = true;
  EXPECT_FALSE(sysid::canReuse(o)) << "--force";
  o = k.options;
  fs::last_write_time(k.program, fs::last_write_time(k.dir / "gains.yaml") + std::chrono::seconds(1));
  EXPECT_FALSE(sysid::canReuse(o)) << "the program is newer";
  fs::last_write_time(k.program, fs::last_write_time(k.dir / "gains.yaml") - std::chrono::seconds(2));
  EXPECT_TRUE(sysid::canReuse(o));
  fs::remove(k.dir / "plant_args");
  EXPECT_FALSE(sysid::canReuse(o)) << "no plant_args";
  writeFile(k.dir / "plant_args", "plant=realistic\n");
  fs::remove(k.dir / "gains.yaml");
  EXPECT_FALSE(sysid::canReuse(o)) << "no gains.yaml";
  fs::remove_all(k.dir);
}

}  // namespace
