// offboard/sysid/flow.cpp — stand and weigh, hang and excite, identify, judge; the reuse rule.
#include "offboard/sysid/flow.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "drivers/sim/sim_config.h"
#include "offboard/sysid/identify.h"
#include "offboard/sysid/mass.h"
#include "offboard/sysid/record_spec.h"
#include "offboard/sysid/report.h"

namespace hrp2::sysid {
namespace {

namespace fs = std::filesystem;

constexpr double kPeriodMs = 5.0;   // the robot's control period
constexpr double kStandS = 3.0;     // standing still for the mass

Status writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::trunc);
  f << text;
  f.close();
  if (!f) return makeError(ErrorCode::kUnavailable, "flow: cannot write " + path);
  return Status::Ok();
}

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void say(std::FILE* out, const std::string& text) {
  std::fputs(text.c_str(), out);
  std::fflush(out);
}

// The lines of `text` that start with one of `prefixes`, each as "identify: LINE".
std::string summary(const std::string& text, std::initializer_list<std::string_view> prefixes) {
  std::string s;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    for (std::string_view p : prefixes) {
      if (line.starts_with(p)) {
        s += "identify: " + line + "\n";
        break;
      }
    }
  }
  return s;
}

std::string recordedLine(const SysidLog& log, const std::string& path) {
  char line[512];
  std::snprintf(line, sizeof line, "recorded %zu rows (%.1f s) to ", log.rows(), log.t.back());
  return line + path + "\n";
}

// The keys the flow sets itself may not come from the caller.
Status checkKeys(const std::string& keys) {
  std::stringstream ss(keys);
  for (std::string kv; std::getline(ss, kv, ',');) {
    const std::string key = kv.substr(0, kv.find('='));
    if (key == "scene" || key == "log" || key == "mode") {
      return makeError(ErrorCode::kInvalid, "flow: the plant keys may not set scene, log or mode (got '" + kv + "')");
    }
  }
  return Status::Ok();
}

}  // namespace

bool canReuse(const FlowOptions& o) {
  const std::string gains = o.out_dir + "/gains.yaml", args_path = o.out_dir + "/plant_args";
  std::error_code ec;
  if (o.force || !fs::is_regular_file(gains, ec) || o.program.empty() || !fs::exists(o.program, ec)) return false;
  std::string kept = readText(args_path);
  while (!kept.empty() && kept.back() == '\n') kept.pop_back();
  if (kept != o.plant_keys) return false;
  return fs::last_write_time(gains, ec) > fs::last_write_time(o.program, ec) && !ec;
}

namespace {

// Stand, weigh, hang, excite, identify: OUT/gains.yaml.
// keys: the plant's, with the model folder.
Status identifyPlant(const FlowOptions& o, const std::string& keys, const std::string& dir, std::FILE* out) {
  const std::string sep = keys.empty() ? "" : ",";
  const std::string stand = dir + "/stand.csv", mass_yaml = dir + "/mass.yaml", hanging = dir + "/hanging.csv",
                    gains = dir + "/gains.yaml";
  std::vector<int> all;
  for (int j = 0; j < hal::kNumJoints; ++j) all.push_back(j);

  // The mass first: a heavier robot's gravity load would otherwise go into K1.
  auto stand_log = recordFromSpec("sim:scene=flat" + sep + keys, false, all, {}, kPeriodMs, kStandS);
  if (!stand_log) return stand_log.error();
  if (Status st = writeLogCsv(stand, stand_log.value()); !st) return st;
  std::string recorded = recordedLine(stand_log.value(), stand);
  if (Status st = writeText(dir + "/record.txt", recorded); !st) return st;
  auto stand_back = readLogCsv(stand);
  if (!stand_back) return stand_back.error();
  MassOptions mo;
  mo.model_dir = o.model_dir;
  auto mass = identifyMass(stand_back.value(), mo);
  if (!mass) return mass.error();
  model::IdentifiedModel weighed;
  weighed.mass_scale = mass->mass_scale;
  if (Status st = model::writeModelFile(mass_yaml, weighed, massComment(mass.value(), stand)); !st) return st;
  const std::string mass_txt = massReport(mass.value(), stand) + "wrote " + mass_yaml + "\n" + massResult(mass.value());
  if (Status st = writeText(dir + "/mass.txt", mass_txt); !st) return st;

  // Hung from the crane, the excitation, replayed on the mass-scaled model.
  auto hang_log = recordFromSpec("sim:scene=hanging" + sep + keys, false, all, {}, kPeriodMs);
  if (!hang_log) return hang_log.error();
  if (Status st = writeLogCsv(hanging, hang_log.value()); !st) return st;
  recorded += recordedLine(hang_log.value(), hanging);
  if (Status st = writeText(dir + "/record.txt", recorded); !st) return st;
  auto hang_back = readLogCsv(hanging);
  if (!hang_back) return hang_back.error();
  auto prior = model::readModelFile(mass_yaml);
  if (!prior) return prior.error();
  IdentifyOptions io;
  io.prior = prior->gains;
  io.mass_scale = prior->mass_scale;
  io.threads = o.threads;
  io.model_dir = o.model_dir;
  auto r = identify(hang_back.value(), io);
  if (!r) {
    (void)writeText(dir + "/identify.txt", "");
    return r.error();
  }
  std::string identify_txt = fitTable(r.value(), nullptr, nullptr);
  const std::string what = "identified by hrp2-sysid from " + hanging + "\nstart gains and mass scale from " + mass_yaml;
  if (Status st = model::writeModelFile(gains, {r->gains, io.mass_scale}, provenance(what, r.value())); !st) return st;
  identify_txt += "wrote " + gains + "\n";
  if (Status st = writeText(dir + "/identify.txt", identify_txt); !st) return st;
  if (Status st = writeText(dir + "/plant_args", o.plant_keys + "\n"); !st) return st;
  say(out, summary(identify_txt, {"command latency", "refitted"}) + summary(mass_txt, {"mass scale", "centre of pressure"}));
  return Status::Ok();
}

}  // namespace

Expected<FlowResult> runFlow(const FlowOptions& o, std::FILE* out) {
  if (o.out_dir.empty()) return makeError(ErrorCode::kInvalid, "flow: the output folder is required");
  if (o.threads < 1) return makeError(ErrorCode::kInvalid, "flow: threads must be >= 1");
  if (Status st = checkKeys(o.plant_keys); !st) return st.error();
  auto cfg = sim::parseSimConfig(o.plant_keys);
  if (!cfg) return makeError(ErrorCode::kInvalid, cfg.error().message);

  const std::string comma = o.plant_keys.empty() ? "" : ",";
  const std::string keys = o.plant_keys + (o.model_dir.empty() ? "" : comma + "model_dir=" + o.model_dir);
  FlowResult res;
  res.label = cfg->plant;
  const std::string& dir = o.out_dir;
  res.gains_path = dir + "/gains.yaml";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(ErrorCode::kUnavailable, "flow: cannot create " + dir + ": " + ec.message());
  const std::string args_path = dir + "/plant_args";
  if (canReuse(o)) {
    res.reused = true;
    say(out, "identify: reusing " + res.gains_path + " (identified on '" + o.plant_keys + "')\n");
  } else {
    fs::remove(res.gains_path, ec);
    fs::remove(args_path, ec);
    if (Status st = identifyPlant(o, keys, dir, out); !st) return st.error();
  }

  auto ident = model::readModelFile(res.gains_path);
  if (!ident) return ident.error();
  auto j = judgeModel(keys, ident.value());
  if (!j) return j.error();
  res.judged = j.value();
  if (Status st = writeText(dir + "/judge.txt", judgementLine(res.judged) + judgementResult(res.judged)); !st) return st.error();
  say(out, "identify: " + judgementLine(res.judged) + judgementResult(res.judged, res.label));
  return res;
}

}  // namespace hrp2::sysid
