// offboard/launch/studies.cpp — the studies' rows, their runs and their tables.
#include "offboard/launch/studies.h"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "offboard/launch/identify.h"
#include "offboard/launch/run_matrix.h"
#include "offboard/launch/run_once.h"
#include "offboard/launch/text_file.h"
#include "offboard/scenario/scenario_flags.h"
#include "rt/core/summary_line.h"

namespace hrp2::launch {

void addStudiesOptions(CLI::App& cmd, StudiesArgs& a) {
  cmd.add_option("out", a.out, "the studies' folder (studies.md, every run, the figures)")->capture_default_str();
  cmd.add_option("--only", a.only, "the sections to run, e.g. 4 or 125 (1-4 by default; 5 is the lag sweep, 6 the pushes while tracking)")->capture_default_str();
  cmd.add_option("--lags", a.lags, "section 5's lags, ms: FIRST:LAST:STEP or a list")->capture_default_str();
}

namespace {

using scenario::formatNumber;

// `v` with `decimals` digits after the point.
std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

struct Row {
  std::optional<RunOutcome> outcome;
  std::string error;  // it could not run
};

class Studies {
 public:
  Studies(const StudiesArgs& a, const Binaries& bin) : a_(a), bin_(bin) {}

  // One lockstep run of `scenario` in OUT/dir, changed by `edit`; its log in OUT/dir.txt, its RESULT line on stdout.
  Row run(const std::string& scenario, const std::string& dir, const std::function<void(RunRequest&)>& edit) {
    Row row;
    auto spec = scenario::parseScenarioFile(scenario);
    if (!spec) {
      row.error = spec.error().message;
      return row;
    }
    RunRequest req;
    req.spec = *spec;
    req.spec.clock = scenario::Clock::kLockstep;
    req.out_dir = a_.out + "/" + dir;
    req.report_only = true;
    edit(req);
    std::FILE* log = std::fopen((a_.out + "/" + dir + ".txt").c_str(), "w");
    auto o = runOnce(req, bin_, log != nullptr ? log : stdout);
    if (log != nullptr) std::fclose(log);
    if (!o) {
      row.error = o.error().message;
      std::printf("RESULT scenario name=%s failed_to_run=1 (%s)\n", req.spec.name.c_str(), row.error.c_str());
      return row;
    }
    for (const auto& r : o->verdict.results)
      if (r.rfind("RESULT scenario", 0) == 0) std::printf("%s\n", r.c_str());
    row.outcome = std::move(o.value());
    return row;
  }

  void figures(const std::string& a, const std::string& b, const std::string& out, const std::string& labels,
               const std::string& title) {
    auto c = ChildProcess::spawn(spawnSpec("figures",
                                           {"/bin/bash", bin_.source_dir + "/tests/pictures/figures.sh", a_.out + "/" + a + "/rt.csv",
                                            a_.out + "/" + a + "/mpc.csv", a_.out + "/" + out, "--compare", a_.out + "/" + b + "/rt.csv",
                                            "--compare-mpc", a_.out + "/" + b + "/mpc.csv", "--labels", labels, "--title", title},
                                           "/dev/null", "/dev/null"));
    if (!c || (c->wait(-1), c->exitCode() != 0)) std::printf("(%s figures failed)\n", out.c_str());
  }

  void statePrediction(std::ostream& md) {
    md << "\n## 1. State prediction (Fig. 4): whole-body reaching, discontinuity of the 12 leg controls\n\n"
       << "| policy lag τ | expected lag τ̄ | switches | mean \\|Δu\\| at a switch (mrad) | max at a switch | mean \\|Δu\\| other ticks "
          "| p99 other ticks | switch / other | hand error (cm) | fell |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (double lag : {50.0, 100.0, 120.0}) {
      for (double tau : {lag, 0.0}) {
        const std::string dir = "pred_lag" + formatNumber(lag) + "_tau" + formatNumber(tau);
        Row r = run("whole_body", dir, [&](RunRequest& q) {
          q.spec.lag_ms = lag;
          q.spec.tau_ms = tau;
          q.spec.switch_jumps = judge::JointRange{0, 11};
        });
        md << "| " << formatNumber(lag) << " ms | " << formatNumber(tau) << " ms | " << jumpCells(r, true) << " | "
           << hand(r) << " | " << fell(r) << " |\n";
        std::printf("prediction lag=%g tau=%g: %s\n", lag, tau, jumpText(r).c_str());
      }
    }
    figures("pred_lag120_tau120", "pred_lag120_tau0", "fig_prediction",
            "with state prediction, expected lag 0.12 s|without state prediction, expected lag 0 s",
            "whole-body reaching, policy lag 120 ms");
  }

  void stateUpdate(std::ostream& md) {
    md << "\n## 2. State update (Fig. 3): upper-body reaching, τ = τ̄ = 100 ms, discontinuity of the 4 left-arm controls\n\n"
       << "| cycles start from | switches | mean \\|Δu\\| at a switch (mrad) | max at a switch | mean other ticks | switch / other "
          "| hand error (cm) | tracking RMS (cm) | fell |\n|---|---|---|---|---|---|---|---|---|\n";
    // The filtered state update (the default, offboard/mpc/state_update.h),
    // the paper's (T = 0: every cycle restarts from the measurement), none.
    struct Variant {
      const char* dir;
      const char* label;
      const char* what;  // for stdout
      const char* key;   // the solver setting that makes it (nullptr: hrp2-mpc's default)
      const char* value;
    };
    const Variant variants[] = {
        {"state_update_on", "the measurement, filtered into the plan (hrp2-mpc's default state update, T = 0.2 s)", "on",
         nullptr, nullptr},
        {"state_update_paper", "the measurement (the paper's state update, T = 0)", "paper", "state_update_tau", "0"},
        {"state_update_off", "the previous plan (no state update)", "off", "state_update", "false"}};
    for (const Variant& v : variants) {
      Row r = run("upper_body", v.dir, [&](RunRequest& q) {
        q.spec.lag_ms = 100;
        if (v.key != nullptr) scenario::setKey(q.spec.solver, v.key, v.value);
        q.spec.switch_jumps = judge::JointRange{23, 26};
      });
      md << "| " << v.label << " | " << jumpCells(r, false) << " | " << hand(r) << " | "
         << (r.outcome ? fixed(r.outcome->verdict.metrics.tracking_rms_cm, 2) : "—") << " | " << fell(r) << " |\n";
      std::printf("state update %s: %s hand_error_cm=%s\n", v.what, jumpText(r).c_str(), hand(r).c_str());
    }
    figures("state_update_on", "state_update_off", "fig_state_update", "with state update|without state update",
            "upper-body reaching, policy lag 100 ms");
  }

  void trackingModes(std::ostream& md) {
    md << "\n## 3. Tracking modes (II-F): whole-body reaching, τ = 40 ms\n\n"
       << "| mode on the robot | hand error at holds (cm) | tracking RMS (cm) | feet slip (cm) | fell |\n|---|---|---|---|---|\n";
    for (const char* mode : {"feedback", "feedforward", "reference"}) {
      Row r = run("whole_body", std::string("tracking_") + mode, [&](RunRequest& q) { q.spec.tracking = mode; });
      std::string h = hand(r), t = r.outcome ? fixed(r.outcome->verdict.metrics.tracking_rms_cm, 2) : "—";
      // A robot that fell before the first hold has no hand error to show (the judge reports 0).
      if (r.outcome && r.outcome->verdict.fell && r.outcome->verdict.metrics.hand_error_cm == 0) {
        h = "— (fell before the first hold)";
        t = "—";
      }
      md << "| " << mode << " | " << h << " | " << t << " | "
         << (r.outcome ? fixed(r.outcome->verdict.metrics.foot_slip_cm, 2) : "—") << " | " << fell(r) << " |\n";
    }
  }

  void mismatch(std::ostream& md) {
    md << "\n## 4. Model mismatch (plant against the solver's model), τ = 40 ms: pass = every criterion of the scenario holds\n\n"
       << "The solver plans on its nominal model (the HAL's estimates), or on the model identified on that plant\n"
       << "first (hrp2-sysid flow: K1, K2 from the hanging excitation, the mass from standing still; the\n"
       << "identification errors against the plant's truth are in the last column).\n\n"
       << "| plant | solver's model | upper-body | whole-body | multi-contact | identified vs truth |\n|---|---|---|---|---|---|\n";
    struct Plant {
      const char* label;
      scenario::KeyValues sim;
      const char* preset;
    };
    const Plant plants[] = {{"none", {}, "nominal"},
                            {"mass +10%", {{"mass_scale", "1.1"}}, "nominal"},
                            {"mass -10%", {{"mass_scale", "0.9"}}, "nominal"},
                            {"servo gains +20%", {{"gain_error", "0.2"}}, "nominal"},
                            {"servo gains -20%", {{"gain_error", "-0.2"}}, "nominal"},
                            {"joint friction 2 Nm", {{"friction_nm", "2"}}, "nominal"},
                            {"realistic robot", {{"seed", "1"}}, "realistic"}};
    for (const Plant& p : plants) {
      const bool has_mismatch = !p.sim.empty();
      for (bool ident : {false, true}) {
        if (ident && !has_mismatch) continue;  // the nominal plant's identified model is the nominal one
        if (ident && std::string(p.label) == "joint friction 2 Nm") continue;  // as before: nominal only
        scenario::RobotSpec robot;
        robot.plant = p.preset;
        robot.sim = p.sim;
        std::string slug;
        for (char c : std::string(p.label)) slug += c == '+' ? 'p' : c == '-' ? 'm' : std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
        std::string gains, idcell = "—";
        if (ident) {
          auto g = identifyPlant(plantKeys(robot), a_.out + "/identify_" + slug, bin_, stdout);
          if (!g) {
            md << "| " << p.label << " | identified | identification failed: " << g.error().message << " | | | |\n";
            continue;
          }
          gains = *g;
          auto id = rt::SummaryLine::find(readText(a_.out + "/identify_" + slug + "/flow.txt"), "RESULT identify");
          if (id) {
            auto gmax = id->text("gains_max_error_pct");
            auto mass = id->text("mass_error_pct");
            if (gmax && mass) idcell = "gains max " + *gmax + " %, mass " + *mass + " %";
          }
        }
        std::string row = std::string("| ") + p.label + " | " + (ident ? "identified" : "nominal") + " |";
        for (const char* s : {"upper_body", "whole_body", "multi_contact"}) {
          Row r = run(s, "mismatch_" + std::string(s) + "_" + slug + "_" + (ident ? "identified" : "nominal"), [&](RunRequest& q) {
            q.spec.robot.plant = p.preset;
            for (const auto& [k, v] : p.sim) scenario::setKey(q.spec.robot.sim, k, v);
            q.gains_file = gains;
            q.identified = ident;
          });
          if (!r.outcome) {
            row += " did not run |";
          } else if (r.outcome->verdict.pass) {
            row += " pass (" + fixed(r.outcome->verdict.metrics.hand_error_cm, 2) + " cm) |";
          } else {
            std::string why = r.outcome->verdict.failures.front();
            why = why.substr(0, why.find(" ("));
            row += " FAIL (" + why + ") |";
          }
        }
        md << row << " " << idcell << " |\n";
      }
    }
  }

  void lagSweep(std::ostream& md) {
    auto lags = parseNumberList(a_.lags);
    if (!lags) {
      md << "\n## 5. Lag sweep: bad --lags (" << lags.error().message << ")\n";
      return;
    }
    md << "\n## 5. Lag sweep (lockstep): every experiment on both plants, the policy lag τ = τ̄ from "
       << formatNumber(lags->front()) << " to " << formatNumber(lags->back()) << " ms\n\n"
       << "Each cell: pass or FAIL, hand error (cm) / feet moved (cm) / clamped ticks / switch ÷ other ticks (the mean command\n"
       << "step at a policy switch over the mean step at other ticks: the legs for whole-body and multi-contact, both\n"
       << "arms for upper-body). Realistic: the realistic robot, the solver on its shipped identified model.\n\n"
       << "| τ (ms) | upper-body nominal | upper-body realistic | whole-body nominal | whole-body realistic | multi-contact nominal "
          "| multi-contact realistic |\n|---|---|---|---|---|---|---|\n";
    struct Column {
      std::string scenario, plant;
      int passed = 0, runs = 0;
      double hand = 0, feet = 0;
    };
    std::vector<Column> cols;
    for (const char* s : {"upper_body", "whole_body", "multi_contact"})
      for (const char* p : {"nominal", "realistic"}) cols.push_back(Column{s, p});
    for (double lag : *lags) {
      md << "| " << formatNumber(lag) << " |";
      for (Column& c : cols) {
        Row r = run(c.scenario, "lag_" + c.scenario + "_" + c.plant + "_" + formatNumber(lag), [&](RunRequest& q) {
          q.spec.lag_ms = lag;
          q.extra_tags.emplace_back("lag_ms", formatNumber(lag));
          q.report_only = false;
          if (c.plant == "realistic") {
            q.spec.robot.plant = "realistic";
            q.gains_file = std::string(HRP2_SOURCE_DIR) + "/offboard/model/identified/realistic.yaml";
          }
          q.spec.switch_jumps = c.scenario == "upper_body" ? judge::JointRange{16, 26} : judge::JointRange{0, 11};
        });
        ++c.runs;
        if (!r.outcome) {
          md << " did not run |";
          continue;
        }
        const judge::Verdict& v = r.outcome->verdict;
        if (v.pass) ++c.passed;
        c.hand = std::max(c.hand, v.metrics.hand_error_cm);
        c.feet = std::max(c.feet, v.metrics.foot_slip_cm);
        auto clamped = r.outcome->rt_summary.integer("clamped_ticks");
        const double ratio = v.jumps && v.jumps->other_mean_mrad > 0 ? v.jumps->switch_mean_mrad / v.jumps->other_mean_mrad : 0;
        md << " " << (v.pass ? "pass " : "FAIL ") << fixed(v.metrics.hand_error_cm, 2) << " / " << fixed(v.metrics.foot_slip_cm, 2)
           << " / " << (clamped ? std::to_string(clamped.value()) : "-") << " / " << fixed(ratio, 1) << " |";
      }
      md << "\n";
      md.flush();
    }
    for (const Column& c : cols) {
      std::printf("RESULT lag-sweep scenario=%s plant=%s lags=%d passed=%d worst_hand_cm=%.2f worst_feet_cm=%.2f\n", c.scenario.c_str(),
                  c.plant.c_str(), c.runs, c.passed, c.hand, c.feet);
    }
  }

  // Pushes while the solver tracks: the largest that passes, per scenario and direction.
  void pushWhileTracking(std::ostream& md) {
    md << "\n## 6. Pushes while tracking (lockstep, make run's robot: the realistic plant, the solver on its identified model)\n\n"
       << "A 0.2 s push at the waist while the solver works (whole-body reaching: at 3 s, mid-circle; multi-contact: at 4 s, the\n"
       << "right hand on the table, the left reaching), from 40 N up in steps of 40 N until a run fails; pass = every criterion of\n"
       << "the scenario (hand, feet within 1 cm, no fall). The capture-point margin is the run's smallest (negative: the capture\n"
       << "point left the feet's polygon, and only a step could have caught it).\n\n"
       << "| scenario | push | largest that passed | capture-point margin then (cm) | the next (N): what failed | its margin (cm) |\n"
       << "|---|---|---|---|---|---|\n";
    struct Dir {
      const char* name;   // the RESULT line's direction= and the folder's
      const char* label;  // the table's
      double x, y;
    };
    const Dir dirs[] = {{"forward", "forward", 1, 0}, {"backward", "backward", -1, 0}, {"sideways", "sideways (left)", 0, 1}};
    for (const char* sc : {"whole_body", "multi_contact"}) {
      const double at = std::string(sc) == "whole_body" ? 3.0 : 4.0;
      for (const Dir& d : dirs) {
        double passed = 0, passed_margin = 0, failed = 0, failed_margin = 0;
        std::string why = "—";
        for (double f = 40; f <= 400; f += 40) {
          Row r = run(sc, "push_" + std::string(sc) + "_" + d.name + "_" + formatNumber(f), [&](RunRequest& q) {
            q.spec.robot.plant = "realistic";
            q.gains_file = std::string(HRP2_SOURCE_DIR) + "/offboard/model/identified/realistic.yaml";
            scenario::Fault push;
            push.kind = scenario::Fault::Kind::kPush;
            push.at_s = at;
            push.force_n = {f * d.x, f * d.y, 0};
            push.duration_s = 0.2;
            q.spec.faults.push_back(push);
            q.extra_tags.emplace_back("push_n", formatNumber(f));
            q.report_only = false;
          });
          if (!r.outcome) break;
          const judge::Verdict& v = r.outcome->verdict;
          std::printf("RESULT push scenario=%s direction=%s force_n=%s pass=%d fell=%d feet_cm=%.2f hand_error_cm=%.2f "
                      "balance_margin_cm=%.1f\n",
                      sc, d.name, formatNumber(f).c_str(), v.pass ? 1 : 0, v.fell ? 1 : 0, v.metrics.foot_slip_cm,
                      v.metrics.hand_error_cm, v.metrics.balance_margin_cm);
          if (!v.pass) {
            failed = f;
            failed_margin = v.metrics.balance_margin_cm;
            why = v.failures.front().substr(0, v.failures.front().find(" ("));
            break;
          }
          passed = f;
          passed_margin = v.metrics.balance_margin_cm;
        }
        md << "| " << sc << " | " << d.label << " | " << (passed > 0 ? formatNumber(passed) + " N" : "none") << " | "
           << (passed > 0 ? fixed(passed_margin, 1) : "—") << " | " << (failed > 0 ? formatNumber(failed) + ": " + why : "none up to 400 N")
           << " | " << (failed > 0 ? fixed(failed_margin, 1) : "—") << " |\n";
        md.flush();
      }
    }
  }

 private:
  static std::string hand(const Row& r) { return r.outcome ? fixed(r.outcome->verdict.metrics.hand_error_cm, 2) : "—"; }
  static std::string fell(const Row& r) { return r.outcome ? (r.outcome->verdict.fell ? "1" : "0") : "—"; }
  // "switches | mean | max | other mean [| other p99] | ratio"
  static std::string jumpCells(const Row& r, bool with_p99) {
    if (!r.outcome || !r.outcome->verdict.jumps) return with_p99 ? "— | — | — | — | — | —" : "— | — | — | — | —";
    const judge::SwitchJumps& j = *r.outcome->verdict.jumps;
    const double ratio = j.other_mean_mrad > 0 ? j.switch_mean_mrad / j.other_mean_mrad : 0;
    std::string s = std::to_string(j.switches) + " | " + fixed(j.switch_mean_mrad, 3) + " | " + fixed(j.switch_max_mrad, 3) +
                    " | " + fixed(j.other_mean_mrad, 3);
    if (with_p99) s += " | " + fixed(j.other_p99_mrad, 3);
    return s + " | " + fixed(ratio, 1);
  }
  static std::string jumpText(const Row& r) {
    if (!r.outcome || !r.outcome->verdict.jumps) return "did not run";
    const judge::SwitchJumps& j = *r.outcome->verdict.jumps;
    return "switches=" + std::to_string(j.switches) + " switch_mean_mrad=" + fixed(j.switch_mean_mrad, 3) +
           " other_mean_mrad=" + fixed(j.other_mean_mrad, 3) +
           " ratio=" + fixed(j.other_mean_mrad > 0 ? j.switch_mean_mrad / j.other_mean_mrad : 0, 1);
  }

  const StudiesArgs& a_;
  const Binaries& bin_;
};

}  // namespace

int runStudies(const StudiesArgs& a, const Binaries& bin) {
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  const std::string md_path = a.out + "/studies.md";
  std::ofstream md(md_path);
  if (!md) {
    std::fprintf(stderr, "hrp2-launch: cannot write %s\n", md_path.c_str());
    return 2;
  }
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%F", std::gmtime(&now));
  md << "# The paper's studies, reproduced (" << date << ", " << std::thread::hardware_concurrency() << " cores, lockstep)\n\n"
     << "Commands: `make studies` (`hrp2-launch studies " << a.out << "`); each row is one lockstep run of a shipped scenario\n"
     << "(`hrp2-launch run SCENARIO --clock lockstep ...`) with the settings shown; every run's folder and log are in "
     << a.out << "/.\n";
  Studies st(a, bin);
  auto want = [&](char c) { return a.only.find(c) != std::string::npos; };
  if (want('1')) st.statePrediction(md);
  if (want('2')) st.stateUpdate(md);
  if (want('3')) st.trackingModes(md);
  if (want('4')) st.mismatch(md);
  if (want('5')) st.lagSweep(md);
  if (want('6')) st.pushWhileTracking(md);
  md.close();
  std::printf("\ntables: %s\n", md_path.c_str());
  std::printf("%s", readText(md_path).c_str());
  return interruptFlag().load() ? 130 : 0;
}

}  // namespace hrp2::launch
