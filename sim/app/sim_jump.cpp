// sim_jump: runs stand, jump, land, stand in MuJoCo with the controller in the loop and judges the jump;
// --certify runs every entry of a library and writes the certification into its index.
// docs/simulation.md lists the flags and the metrics.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <map>

#include "jump/library_index.h"
#include "jump/trajectory_library.h"
#include "jump_sim/certification.h"
#include "jump_sim/hop_trajectory.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/perturbation.h"
#include "jump_sim/playback_controller.h"
#include "jump_sim/refinement.h"
#include "jump_sim/renderer.h"
#include "jump_sim/run_log_io.h"
#include "jump_sim/task_flags.h"
#ifdef JUMP_SIM_HAVE_FSM
#include "jump_sim/fsm_loop_controller.h"
#endif

namespace {

namespace fs = std::filesystem;
using namespace jump;
using namespace jump::sim;

struct Args {
  std::string trajectory, library, preset, family, distance, rotation, landing_height, landing_start;
  std::vector<std::string> obstacles;
  bool hop = false, json = false, certify = false, no_write = false, refine = false, allow_uncertified = false;
  int rollouts = 40;
  std::string render_dir, log_csv, name;
  std::string controller =
#ifdef JUMP_SIM_HAVE_FSM
      "fsm";
#else
      "playback";
#endif
  std::string robot_config, sim_config, controller_config, cone, only;
  double impratio = 0;
  int jobs = 1;
  int robust = -1;      // randomized rollouts per entry (-1: not given)
  bool failures = false;  // print every failed rollout with its perturbation
  int rollout = -1;       // with --trajectory: replay this randomized rollout of the entry (-1: nominal)
  uint64_t seed = 1;    // perturbation seed
};

// The robot config file the run reads (its bytes enter the judge CRC).
std::string robotConfigPath(const Args& a) { return a.robot_config.empty() ? defaultRobotConfigPath() : a.robot_config; }

// "0.95 (19/20)": a rate with its counts, or "nominal" for a nominal-only certificate.
std::string rateText(double rate, int rollouts) {
  if (rollouts == 0) return rate > 0 ? "nominal 1/1" : "nominal 0/1";
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.2f (%d/%d)", rate, static_cast<int>(std::lround(rate * rollouts)), rollouts);
  return buf;
}

std::string recordJson(const CertificationRecord& c) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "{\"certified\": %s, \"certified_tight\": %s, \"rollouts\": %d, \"seed\": %llu, \"success_rate\": %.6g, "
                "\"success_rate_tight\": %.6g, \"worst_landing_position_error_m\": %.6g, "
                "\"worst_landing_orientation_error_rad\": %.6g, \"refined\": %s, \"judge_crc\": %u}",
                c.certified ? "true" : "false", c.certified_tight ? "true" : "false", c.rollouts,
                static_cast<unsigned long long>(c.seed), c.success_rate, c.success_rate_tight,
                c.worst_landing_position_error_m, c.worst_landing_orientation_error_rad, c.refined ? "true" : "false",
                c.judge_crc);
  return buf;
}

// Per family: entries run, entries reaching a success rate of 0.95 at each bar, mean success rates.
void printFamilyTable(const CertifySummary& s) {
  struct Row {
    int n = 0, robust = 0, robust_tight = 0;
    double rate = 0, rate_tight = 0;
  };
  std::map<std::string, Row> rows;
  for (const auto& r : s.results) {
    if (!r.ran) continue;
    Row& row = rows[r.family];
    ++row.n;
    row.rate += r.record.success_rate;
    row.rate_tight += r.record.success_rate_tight;
    row.robust += r.record.success_rate >= 0.95 ? 1 : 0;
    row.robust_tight += r.record.success_rate_tight >= 0.95 ? 1 : 0;
  }
  std::printf("%-12s %7s %22s %22s\n", "family", "entries", ">=0.95 / mean (10cm)", ">=0.95 / mean (5cm)");
  for (const auto& [family, row] : rows)
    std::printf("%-12s %7d %10d / %9.2f %10d / %9.2f\n", family.c_str(), row.n, row.robust, row.rate / row.n,
                row.robust_tight, row.rate_tight / row.n);
}

bool taskGiven(const Args& a) { return !a.preset.empty() || !a.family.empty(); }

// The task of a trajectory file from the index next to it: <stem>.yaml (the one-entry record `jump_planner
// plan` writes) or the library's index.yaml.
bool taskFromIndex(const std::string& traj_path, JumpTask* task, std::string* id) {
  const fs::path p(traj_path);
  for (const fs::path& index : {fs::path(p).replace_extension(".yaml"), p.parent_path() / "index.yaml"}) {
    if (!fs::exists(index)) continue;
    IndexLoadReport report;
    const LibraryIndex lib = readLibraryIndex(index.string(), &report);
    for (const auto& e : lib.entries)
      if (fs::path(e.file).filename() == p.filename() || lib.entries.size() == 1) {
        *task = e.task;
        *id = e.id;
        return true;
      }
  }
  return false;
}

ControllerFactory makeFactory(const Args& a, const RobotModel& robot) {
  if (a.controller == "playback")
    return [robot](const JumpTask&, const Trajectory& traj) {
      return makePlaybackController(robot, PlaybackConfig{}, &traj);
    };
#ifdef JUMP_SIM_HAVE_FSM
  const std::string path = a.controller_config;
  return [robot, path](const JumpTask& task, const Trajectory& traj) {
    return makeFsmControllerForTrajectory(robot, path, task, traj);
  };
#else
  (void)robot;
  throw ConfigError("this build has no fsm controller (fsm_states); use --controller playback");
#endif
}

void printHuman(const std::string& name, const JumpMetrics& m) {
  std::printf("%s: %s\n", name.c_str(), m.success ? "SUCCESS" : "FAILED");
  if (!m.success) std::printf("  why: %s\n", m.failure.c_str());
  std::printf("  landing_position_error_m      %.3f\n", m.landing_position_error_m);
  std::printf("  landing_orientation_error_rad %.3f (rotation %.3f rad)\n", m.landing_orientation_error_rad, m.rotation);
  std::printf("  non_foot_contacts             %d\n", m.non_foot_contacts);
  std::printf("  stood_after                   %s\n", m.stood_after ? "true" : "false");
  std::printf("  peak_torque_nm                %.2f\n", m.peak_torque_nm);
  std::printf("  realtime_factor               %.1f (controller %s)\n", m.realtime_factor, m.controller.c_str());
  std::printf("  take-off %.3f s (plan %.3f), touchdown %.3f s (plan %.3f)\n", m.takeoff_time, m.planned_takeoff_time,
              m.touchdown_time, m.planned_touchdown_time);
}

// Each failed rollout of `r`: why, what it measured against the plan, and the perturbation that made it.
void printFailedRollouts(const CertifyResult& r, const SimConfig& cfg, uint64_t seed) {
  for (size_t k = 0; k < r.rollouts.size(); ++k) {
    const JumpMetrics& m = r.rollouts[k];
    if (m.success) continue;
    const Perturbation p = samplePerturbation(cfg.randomization, seed, r.id, static_cast<int>(k));
    double kt_min = 10, kt_max = 0, offset = 0;
    for (double t : p.torque_scale) kt_min = std::min(kt_min, t), kt_max = std::max(kt_max, t);
    for (const Vec3& o : p.stance_offset_B) offset = std::max(offset, o.norm());
    std::printf("%-40s   rollout %zu: %s\n", "", k, m.failure.c_str());
    std::printf("%-40s     touchdown rotation %+.3f of %+.3f rad, take-off rate %.2f of %.2f rad/s, CoM speed "
                "(%.2f, %.2f, %.2f) of (%.2f, %.2f, %.2f) m/s, flight %.3f of %.3f s\n", "", m.touchdown_rotation,
                m.planned_touchdown_rotation, m.takeoff_rate, m.planned_takeoff_rate, m.takeoff_com_vel_W.x(),
                m.takeoff_com_vel_W.y(), m.takeoff_com_vel_W.z(), m.planned_takeoff_vel_W.x(),
                m.planned_takeoff_vel_W.y(), m.planned_takeoff_vel_W.z(), m.touchdown_time - m.takeoff_time,
                m.planned_touchdown_time - m.planned_takeoff_time);
    std::printf("%-40s     mu %.2f, trunk mass x%.3f, kt x[%.3f, %.3f], latency %.4f s, landing %+.4f m, "
                "stance offset <= %.4f m\n", "", p.friction, p.trunk_mass_scale, kt_min, kt_max, p.command_latency,
                p.landing_height, offset);
  }
}

int runCertify(const Args& a, const RobotModel& robot, const SimConfig& cfg) {
  CertifyOptions opt;
  opt.jobs = a.jobs;
  opt.only = a.only;
  opt.write_index = !a.no_write;
  opt.robust = std::max(0, a.robust);
  opt.seed = a.seed;
  opt.judge_crc = judgeCrc(cfg, robotConfigPath(a));
  const CertifySummary s = certifyLibrary(a.library, robot, cfg, makeFactory(a, robot), opt);
  for (const auto& p : s.problems) std::fprintf(stderr, "certify: %s\n", p.c_str());
  if (a.json) {
    std::printf("{\"entries\": %d, \"ran\": %d, \"passed\": %d, \"index_written\": %s, \"results\": [", s.entries, s.ran,
                s.passed, s.index_written ? "true" : "false");
    bool first = true;
    for (const auto& r : s.results) {
      if (!r.ran) continue;
      std::printf("%s{\"id\": \"%s\", \"family\": \"%s\", \"metrics\": %s, \"certification\": %s}", first ? "" : ", ",
                  r.id.c_str(), r.family.c_str(), metricsJson(r.metrics).c_str(), recordJson(r.record).c_str());
      first = false;
    }
    std::printf("]}\n");
  } else {
    for (const auto& r : s.results) {
      if (!r.ran) {
        if (r.skipped_reason != "not selected")
          std::printf("%-40s %-11s skipped: %s\n", r.id.c_str(), r.family.c_str(), r.skipped_reason.c_str());
        continue;
      }
      std::printf("%-40s %-11s %s%s pos %.3f m ori %.3f rad contacts %d stood %d peak %.1f Nm%s%s\n", r.id.c_str(),
                  r.family.c_str(), r.metrics.success ? "PASS" : "FAIL", r.metrics.success_tight ? "+tight" : "",
                  r.metrics.landing_position_error_m, r.metrics.landing_orientation_error_rad,
                  r.metrics.non_foot_contacts, r.metrics.stood_after ? 1 : 0, r.metrics.peak_torque_nm,
                  r.metrics.success ? "" : "  -- ", r.metrics.failure.c_str());
      if (r.record.rollouts > 0)
        std::printf("%-40s   robust: success %s, at 5 cm / 5 deg %s; worst pos %.3f m ori %.3f rad\n", "",
                    rateText(r.record.success_rate, r.record.rollouts).c_str(),
                    rateText(r.record.success_rate_tight, r.record.rollouts).c_str(),
                    r.record.worst_landing_position_error_m, r.record.worst_landing_orientation_error_rad);
      if (a.failures) printFailedRollouts(r, cfg, a.seed);
    }
    int tight = 0;
    for (const auto& r : s.results) tight += r.ran && r.metrics.success_tight ? 1 : 0;
    std::printf("certified %d of %d run (%d at 5 cm / 5 deg; %d entries)%s\n", s.passed, s.ran, tight, s.entries,
                s.index_written ? "; index updated" : "");
    if (opt.robust > 0) printFamilyTable(s);
    std::printf("judge crc %u, perturbation seed %llu, rollouts per entry %d\n", opt.judge_crc,
                static_cast<unsigned long long>(opt.seed), opt.robust);
  }
  return s.ran > 0 ? 0 : 1;
}

// Randomized rollouts that certify a refined plan when --robust is not given.
constexpr int kRefinedRobustDefault = 20;

int runRefine(const Args& a, const RobotModel& robot, const SimConfig& cfg) {
  RefineLibraryOptions opt;
  opt.jobs = a.jobs;
  opt.only = a.only;
  opt.max_rollouts = a.rollouts;
  opt.robust = a.robust < 0 ? kRefinedRobustDefault : a.robust;
  opt.seed = a.seed;
  opt.judge_crc = judgeCrc(cfg, robotConfigPath(a));
  const RefineLibrarySummary s = refineLibrary(a.library, robot, cfg, makeFactory(a, robot), opt);
  for (const auto& p : s.problems) std::fprintf(stderr, "refine: %s\n", p.c_str());
  for (const auto& l : s.lines) std::printf("%s\n", l.c_str());
  std::printf("refined %d of %d uncertified entries into passing ones; certified entries %d before, %d after%s\n",
              s.refined_passing, s.candidates, s.certified_before, s.certified_after,
              s.index_written ? "; index updated" : "");
  return 0;
}

int runOne(const Args& a, const RobotModel& robot, const SimConfig& cfg) {
  JumpTask task;
  Trajectory traj;
  std::string name = a.name;
  std::unique_ptr<TrajectoryLibrary> library;
  if (taskGiven(a)) {
    const std::string why = taskFromFlags(a.preset, a.family, a.distance, a.rotation, a.landing_height,
                                          a.landing_start, a.obstacles, &task);
    if (!why.empty()) throw ConfigError(why);
  }
  if (a.hop) {
    HopSpec spec;
    if (taskGiven(a)) spec.distance = task.distance;
    traj = makeHopTrajectory(robot, spec);
    task = hopTask(spec);
    if (name.empty()) name = "hop";
  } else if (!a.trajectory.empty()) {
    traj = readTrajectory(a.trajectory);
    std::string id;
    if (!taskGiven(a) && !taskFromIndex(a.trajectory, &task, &id))
      throw ConfigError("--trajectory needs task flags (--preset or --family ...) or an index.yaml next to it");
    if (name.empty()) name = id.empty() ? fs::path(a.trajectory).stem().string() : id;
  } else if (!a.library.empty()) {
    if (!taskGiven(a)) throw ConfigError("--library needs task flags (--preset or --family ...)");
    IndexLoadReport report;
    library = std::make_unique<TrajectoryLibrary>(TrajectoryLibrary::load(a.library, &report));
    for (const auto& e : report.errors) std::fprintf(stderr, "library: %s\n", e.c_str());
    SelectorOptions sel;
    const Selection s = library->select(task, sel);
    if (!s.ok) throw ConfigError(std::string("no library entry for the task: ") + s.reason);
    traj = *s.trajectory;
    if (name.empty()) name = s.entry->id;
    std::fprintf(stderr, "library: selected %s (rule %s, distance %.3f)\n", s.entry->id.c_str(),
                 selectionRuleName(s.rule), s.distance);
  } else {
    throw ConfigError("give --trajectory FILE, --library DIR or --hop");
  }
  std::unique_ptr<LoopController> controller;
#ifdef JUMP_SIM_HAVE_FSM
  if (a.controller == "fsm" && library)
    controller = makeFsmController(robot, a.controller_config, library.get(), a.allow_uncertified);
#endif
  if (!controller) controller = makeFactory(a, robot)(task, traj);

  // Rollout k of the randomized certification: the same perturbation as --certify --robust draws for this
  // entry id (--name or the index's id) and --seed.
  const Perturbation perturbation =
      a.rollout < 0 ? nominalPerturbation(cfg) : samplePerturbation(cfg.randomization, a.seed, name, a.rollout);
  MujocoPlant plant(robot, a.rollout < 0 ? cfg : perturbedConfig(cfg, perturbation), &task);
  if (a.rollout >= 0) applyPerturbation(perturbation, &plant);
  RunOptions opt;
  opt.plan = &traj;
  const bool pictures = !a.render_dir.empty() || !a.log_csv.empty();
  if (pictures) opt.record_rate_hz = 200;
  RunLog log;
  const JumpMetrics m = runClosedLoop(plant, *controller, task, opt, pictures ? &log : nullptr);
  if (!a.log_csv.empty()) writeRunCsv(a.log_csv, log, &traj);
  if (!a.render_dir.empty()) {
    fs::create_directories(a.render_dir);
    writeRunCsv(a.render_dir + "/" + name + "_run.csv", log, &traj);
    try {
      renderSnapshotStrip(robot, cfg, task, log, traj.info.touchdown_time, StripOptions{},
                          a.render_dir + "/" + name + "_strip.png");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "render: %s\n", e.what());
    }
  }
  if (a.json)
    std::printf("%s\n", metricsJson(m).c_str());
  else
    printHuman(name + " (" + describeTask(task) + ")", m);
  return m.success ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"sim_jump: closed-loop MuJoCo jump of the Mini Cheetah (stand, jump, land, stand)"};
  app.add_option("--trajectory", a.trajectory, "trajectory file (.traj) to play");
  app.add_option("--library", a.library, "library directory (index.yaml + trajectories)");
  app.add_flag("--hop", a.hop, "play the planner-independent analytic hop (smoke test)");
  app.add_flag("--certify", a.certify, "run every feasible entry of --library and write its certification");
  app.add_flag("--refine", a.refine,
               "tune push, rotation overshoot, take-off timing, landing posture and (sagittal families) push lean "
               "of the uncertified entries of --library with MuJoCo rollouts (writes <id>_refined.traj and "
               "updates the index)");
  app.add_option("--rollouts", a.rollouts, "with --refine: rollouts per entry")->check(CLI::Range(1, 1000));
  app.add_option("--only", a.only, "with --certify: only entries whose id contains this text");
  app.add_flag("--no-write", a.no_write, "with --certify: report only, leave the index untouched");
  app.add_option("--rollout", a.rollout, "with --trajectory: run rollout K of --certify --robust for this entry (its id, --seed)")
      ->check(CLI::Range(0, 9999));
  app.add_flag("--failures", a.failures, "with --certify --robust: list every failed rollout and its perturbation");
  app.add_option("--jobs", a.jobs, "with --certify: runs in parallel")->check(CLI::Range(1, 16));
  app.add_option("--robust", a.robust,
                 "with --certify: randomized rollouts per entry besides the nominal run (friction, trunk mass and "
                 "CoM, torque constants, latency, landing height, stance, sensor noise; docs/simulation.md); with "
                 "--refine: rollouts certifying each refined plan afresh (default 20)")
      ->check(CLI::Range(0, 10000));
  app.add_option("--seed", a.seed, "perturbation seed of --robust (rollout k of entry E is a function of seed, E, k)");
  app.add_option("--preset", a.preset, "showcase task: back_flip, left_flip_over_27cm, window_30cm, desk_27cm");
  app.add_option("--family", a.family, "task family (front_jump ... right_flip)");
  app.add_option("--distance", a.distance, "m along the family's axis");
  app.add_option("--rotation", a.rotation, "rad about the family's axis");
  app.add_option("--landing-height", a.landing_height, "m, desk height");
  app.add_option("--landing-start", a.landing_start, "m along the axis where the desk begins");
  app.add_option("--obstacle", a.obstacles, "ground|aerial:START:END:HEIGHT (repeatable)");
  app.add_option("--controller", a.controller, "fsm (the project's controller) or playback (the sim's tracker)")
      ->check(CLI::IsMember({"fsm", "playback"}));
  app.add_option("--controller-config", a.controller_config, "controller YAML (default config/controller/)");
  app.add_option("--robot-config", a.robot_config, "robot YAML (default config/robot/mini_cheetah.yaml)");
  app.add_option("--sim-config", a.sim_config, "sim YAML (default config/sim/mujoco.yaml)");
  app.add_option("--cone", a.cone, "override the friction cone")->check(CLI::IsMember({"elliptic", "pyramidal"}));
  app.add_option("--impratio", a.impratio, "override impratio")->check(CLI::Range(1.0, 1000.0));
  app.add_flag("--allow-uncertified", a.allow_uncertified,
               "with --library: let the controller play entries the simulator has not certified");
  app.add_flag("--json", a.json, "print the metrics as one JSON object");
  app.add_option("--render", a.render_dir, "write <name>_strip.png and <name>_run.csv into this directory");
  app.add_option("--log", a.log_csv, "write the run as CSV (simulated vs planned joints)");
  app.add_option("--name", a.name, "name of the run in outputs");
  CLI11_PARSE(app, argc, argv);
  try {
    const RobotModel robot = loadRobotModel(robotConfigPath(a));
    SimConfig cfg = loadSimConfig(a.sim_config.empty() ? defaultSimConfigPath() : a.sim_config);
    if (!a.cone.empty()) cfg.cone = a.cone;
    if (a.impratio > 0) cfg.impratio = a.impratio;
    if (a.refine) {
      if (a.library.empty()) throw ConfigError("--refine needs --library DIR");
      return runRefine(a, robot, cfg);
    }
    if (a.certify) {
      if (a.library.empty()) throw ConfigError("--certify needs --library DIR");
      // The robot trusts a certificate: it must come from the robot's own controller, not the sim's tracker.
      if (a.controller != "fsm" && !a.no_write)
        throw ConfigError("--certify writes certificates only with --controller fsm (add --no-write to try another)");
      return runCertify(a, robot, cfg);
    }
    return runOne(a, robot, cfg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_jump: %s\n", e.what());
    return 2;
  }
}
