// sim_jump: runs stand, jump, land, stand in MuJoCo with the controller in the loop and judges the jump;
// --certify runs every entry of a library and writes the certification into its index; --refine tunes the
// uncertified ones. docs/simulation.md lists the flags and the metrics.
// --online plans a task the library does not hold before running it (docs/library.md, "Online planning").
// Exit status (README "Command line"): 0 the jump succeeded / every entry run certified; 1 a runtime failure
// (a file, nothing could run); 2 bad usage; 3 the jump failed the judge, no library entry for the task (or
// no online plan through the fast checks), or some entry run is not certified.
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
#include "jump/progress_bar.h"
#include "jump_cli/cli.h"
#include "jump_cli/json.h"
#include "jump_cli/task_flags.h"
#ifdef JUMP_SIM_HAVE_FSM
#include "jump_sim/fsm_loop_controller.h"
#endif
#ifdef JUMP_SIM_HAVE_PLANNER
#include "jump_planner/online_plan.h"
#include "jump_planner/planner_config.h"
#endif

namespace {

namespace fs = std::filesystem;
using namespace jump;
using namespace jump::sim;

using jump::cli::Json;
using jump::cli::UsageError;

// No library entry for the task: exit 3.
class Refused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Args {
  std::string trajectory, library;
  jump::cli::TaskFlags task;
  bool hop = false, json = false, certify = false, no_write = false, refine = false, allow_uncertified = false;
  bool progress = false, quiet = false;
  bool online = false;    // with --library: plan the task when no entry matches within the selector's accuracy
  long online_budget = 0;  // evaluations of that plan (0: the planner config's)
  std::string planner_config;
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
  int threads = 1;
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

Json recordJson(const CertificationRecord& c) {
  Json j;
  j["certified"] = c.certified;
  j["certified_tight"] = c.certified_tight;
  j["rollouts"] = c.rollouts;
  j["seed"] = c.seed;
  j["success_rate"] = c.success_rate;
  j["success_rate_tight"] = c.success_rate_tight;
  j["worst_landing_position_error_m"] = c.worst_landing_position_error_m;
  j["worst_landing_orientation_error_rad"] = c.worst_landing_orientation_error_rad;
  j["refined"] = c.refined;
  j["judge_crc"] = c.judge_crc;
  return j;
}

// The progress bar of --certify and --refine (jump/progress_bar.h): on stderr when it is a terminal or with
// --progress, never with --quiet; stdout (the --json object) stays clean.
struct Progress {
  Progress(const Args& a, const char* title, const char* items) {
    enabled = !a.quiet && (a.progress || ProgressBar::isTerminal(stderr));
    style.title = title;
    style.items = items;
    style.good = "passed";
    style.bad = "failed";
    style.scroll = true;
  }
  CertifyProgress callback() {
    if (!enabled) return {};
    return [this](size_t done, size_t total, bool success, const std::string& label) {
      if (!bar) {
        bar = std::make_unique<ProgressBar>(stderr, static_cast<long>(total), -1, style);
        ticker = std::make_unique<ProgressTicker>(bar.get());
      }
      (success ? good : bad)++;
      bar->taskDone(static_cast<long>(done), good, bad, label);
    };
  }
  ~Progress() {
    ticker.reset();
    if (bar) bar->finish();
  }
  bool enabled = false;
  ProgressStyle style;
  std::unique_ptr<ProgressBar> bar;
  std::unique_ptr<ProgressTicker> ticker;
  long good = 0, bad = 0;
};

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

bool taskGiven(const Args& a) { return a.task.any(); }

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
  throw UsageError("this build has no fsm controller (fsm_states); use --controller playback");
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

// A pass over the library (certifyLibrary or refineLibrary) with the options every pass takes from the command
// line (written into `opt`: the report prints them) and a progress bar named `name`; its problems go to stderr.
template <class Options, class Pass>
auto runLibraryPass(const Args& a, const RobotModel& robot, const SimConfig& cfg, Options& opt, const char* name,
                    const char* unit, Pass pass) {
  opt.jobs = a.threads;
  opt.only = a.only;
  opt.seed = a.seed;
  opt.judge_crc = judgeCrc(cfg, robotConfigPath(a));
  const auto s = [&] {
    Progress progress(a, name, unit);  // the bar is finished before the problems are printed
    opt.progress = progress.callback();
    return pass(a.library, robot, cfg, makeFactory(a, robot), opt);
  }();
  for (const auto& p : s.problems) std::fprintf(stderr, "%s: %s\n", name, p.c_str());
  return s;
}

// The --json object of a pass: its counts (`head`), then index_written, problems and the results that ran, each
// as `entry(result)` with its id first.
template <class Summary, class Entry>
Json passJson(Json head, const Summary& s, Entry entry) {
  head["index_written"] = s.index_written;
  head["problems"] = s.problems;
  head["results"] = Json::array();
  for (const auto& r : s.results) {
    if (!r.ran) continue;
    Json e;
    e["id"] = r.id;
    entry(r, e);
    head["results"].push_back(std::move(e));
  }
  return head;
}

int runCertify(const Args& a, const RobotModel& robot, const SimConfig& cfg) {
  CertifyOptions opt;
  opt.write_index = !a.no_write;
  opt.robust = std::max(0, a.robust);
  const CertifySummary s =
      runLibraryPass(a, robot, cfg, opt, "certify", "run(s) to do (nominal + rollouts)", certifyLibrary);
  if (a.json) {
    jump::cli::printJson(passJson(Json{{"entries", s.entries}, {"ran", s.ran}, {"passed", s.passed}}, s,
                                  [](const auto& r, Json& e) {
                                    e["family"] = r.family;
                                    e["metrics"] = jump::cli::parseJson(metricsJson(r.metrics));
                                    e["certification"] = recordJson(r.record);
                                  }));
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
  if (s.ran == 0) return jump::cli::kExitFailure;
  int certified = 0;
  for (const auto& r : s.results) certified += r.ran && r.record.certified ? 1 : 0;
  return certified == s.ran ? jump::cli::kExitOk : jump::cli::kExitRefused;
}

// Randomized rollouts that certify a refined plan when --robust is not given.
constexpr int kRefinedRobustDefault = 20;

int runRefine(const Args& a, const RobotModel& robot, const SimConfig& cfg) {
  RefineLibraryOptions opt;
  opt.max_rollouts = a.rollouts;
  opt.robust = a.robust < 0 ? kRefinedRobustDefault : a.robust;
  const RefineLibrarySummary s =
      runLibraryPass(a, robot, cfg, opt, "refine", "uncertified entr(ies) to tune", refineLibrary);
  if (a.json) {
    const Json head{{"candidates", s.candidates},
                    {"refined_passing", s.refined_passing},
                    {"certified_before", s.certified_before},
                    {"certified_after", s.certified_after}};
    jump::cli::printJson(passJson(head, s, [](const auto& r, Json& e) {
      e["before_success"] = r.before_success;
      e["after_success"] = r.after_success;
      e["rollouts"] = r.rollouts;
      e["refined"] = r.refined;
      e["certified"] = r.certified;
      e["before"] = jump::cli::parseJson(metricsJson(r.before));
      e["after"] = jump::cli::parseJson(metricsJson(r.after));
    }));
  } else {
    for (const auto& l : s.lines) std::printf("%s\n", l.c_str());
    std::printf("refined %d of %d uncertified entries into passing ones; certified entries %d before, %d after%s\n",
                s.refined_passing, s.candidates, s.certified_before, s.certified_after,
                s.index_written ? "; index updated" : "");
  }
  int certified = 0, ran = 0;
  for (const auto& r : s.results) ran += r.ran ? 1 : 0, certified += r.ran && r.certified ? 1 : 0;
  if (ran < s.candidates) return jump::cli::kExitFailure;  // some could not be read
  return certified == ran ? jump::cli::kExitOk : jump::cli::kExitRefused;
}

// The selector's answer does not land where asked: refused, or only the nearest entry (outside the accuracy).
bool selectionMisses(const Selection& s) { return !s.ok || s.rule == SelectionRule::kNearest; }

// sim_jump --online: the task planned from the library's warm start through the fast checks; the closed-loop
// run that follows is the MuJoCo judge. `*summary` gets what the planner did (the JSON's "online" object).
Trajectory planOnlineForRun(const Args& a, const RobotModel& robot, const TrajectoryLibrary& library,
                            const JumpTask& task, Json* summary) {
#ifdef JUMP_SIM_HAVE_PLANNER
  using namespace jump::planner;
  const auto config =
      loadPlannerConfig(a.planner_config.empty() ? defaultPlannerConfigPath() : a.planner_config);
  OnlinePlanOptions opt;
  opt.plan.solver = config->default_solver;
  opt.plan.fitness_mode = config->mode;
  opt.plan.budget = a.online_budget;
  opt.plan.threads = a.threads;
  LibraryIndex index;
  index.entries = library.entries();
  const OnlinePlan p = planOnline(robot, config, index, task, opt);
  const PlanResult& r = p.result;
  (*summary)["passed_fast_checks"] = p.passed;
  (*summary)["feasible"] = r.feasible;
  (*summary)["evaluations"] = r.evaluations;
  (*summary)["seconds"] = r.seconds;
  (*summary)["warm_start_designs"] = p.warm_start_designs;
  (*summary)["energy_j"] = r.energy_j;
  (*summary)["resim_position_error_m"] = r.landing_position_error_m;
  (*summary)["resim_orientation_error_rad"] = r.landing_orientation_error_rad;
  std::fprintf(stderr, "online: %s, %ld evaluations in %.2f s from %d warm-start designs%s%s\n",
               p.passed ? "planned" : "not played", r.evaluations, r.seconds, p.warm_start_designs,
               p.passed ? "" : ": ", p.why.c_str());
  if (!p.passed) throw Refused("online plan refused: " + p.why);
  return r.trajectory;
#else
  (void)a, (void)robot, (void)library, (void)task, (void)summary;
  throw UsageError("this build has no planner (JUMP_BUILD_PLANNER): --online is not available");
#endif
}

// What a run plays: the task, its trajectory and the run's name; the library it came from, if any, and the
// online plan's summary (null: not planned online).
struct Play {
  JumpTask task;
  Trajectory traj;
  std::string name;
  std::unique_ptr<TrajectoryLibrary> library;
  Json online;
};

// --library: the selector's entry for the task, or (--online, when the selector misses) an online plan.
void playFromLibrary(const Args& a, const RobotModel& robot, Play* p) {
  if (!taskGiven(a)) throw UsageError("--library needs task flags (--preset or --family ...)");
  IndexLoadReport report;
  p->library = std::make_unique<TrajectoryLibrary>(TrajectoryLibrary::load(a.library, &report));
  for (const auto& e : report.errors) std::fprintf(stderr, "library: %s\n", e.c_str());
  // The entry the controller will play: with the project's controller, its own selection and gates (a report
  // naming another entry would mislead); with the playback tracker, the selector's defaults.
  Selection s;
  std::string refused;
#ifdef JUMP_SIM_HAVE_FSM
  if (a.controller == "fsm")
    refused = selectAsTheController(robot, a.controller_config, *p->library, p->task, a.allow_uncertified, &s);
  else
#endif
    s = p->library->select(p->task, SelectorOptions{});
  if (refused.empty() && !s.ok) refused = std::string("no library entry for the task: ") + s.reason;
  if (a.online && (!refused.empty() || selectionMisses(s))) {
    std::fprintf(stderr, "library: %s: planning online\n",
                 refused.empty() ? "only the nearest entry, outside the accuracy" : refused.c_str());
    p->traj = planOnlineForRun(a, robot, *p->library, p->task, &p->online);
    if (p->name.empty()) p->name = std::string("online_") + familyName(p->task.family);
    return;
  }
  if (!refused.empty()) throw Refused(refused);
  p->traj = *s.trajectory;
  if (p->name.empty()) p->name = s.entry->id;
  std::fprintf(stderr, "library: selected %s (rule %s, distance %.3f)\n", s.entry->id.c_str(),
               selectionRuleName(s.rule), s.distance);
}

// The play of --hop, --trajectory or --library.
Play choosePlay(const Args& a, const RobotModel& robot) {
  Play p;
  p.name = a.name;
  if (a.hop) {
    // The hop's task is its own: of the task flags only --distance (its forward distance) applies.
    jump::cli::TaskFlags rest = a.task;
    rest.distance.reset();
    if (rest.any()) throw UsageError("--hop takes no task flag but --distance");
    HopSpec spec;
    if (a.task.distance) spec.distance = *a.task.distance;
    p.traj = makeHopTrajectory(robot, spec);
    p.task = hopTask(spec);
    if (p.name.empty()) p.name = "hop";
    return p;
  }
  if (taskGiven(a)) p.task = jump::cli::taskFromFlags(a.task);
  if (!a.trajectory.empty()) {
    p.traj = readTrajectory(a.trajectory);
    std::string id;
    if (!taskGiven(a) && !taskFromIndex(a.trajectory, &p.task, &id))
      throw UsageError("--trajectory needs task flags (--preset or --family ...) or an index.yaml next to it");
    if (p.name.empty()) p.name = id.empty() ? fs::path(a.trajectory).stem().string() : id;
  } else if (!a.library.empty()) {
    playFromLibrary(a, robot, &p);
  } else {
    throw UsageError("give --trajectory FILE, --library DIR or --hop");
  }
  return p;
}

// --log and --render: the run's CSV and its snapshot strip (a failed render is reported, not fatal).
void writeRunOutputs(const Args& a, const RobotModel& robot, const SimConfig& cfg, const Play& p, const RunLog& log) {
  if (!a.log_csv.empty()) writeRunCsv(a.log_csv, log, &p.traj);
  if (a.render_dir.empty()) return;
  fs::create_directories(a.render_dir);
  writeRunCsv(a.render_dir + "/" + p.name + "_run.csv", log, &p.traj);
  try {
    renderSnapshotStrip(robot, cfg, p.task, log, p.traj.info.touchdown_time, StripOptions{},
                        a.render_dir + "/" + p.name + "_strip.png");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render: %s\n", e.what());
  }
}

// The closed-loop run of the play with its controller, on the nominal judge or rollout --rollout's.
JumpMetrics runPlay(const Args& a, const RobotModel& robot, const SimConfig& cfg, Play& p) {
  std::unique_ptr<LoopController> controller;
#ifdef JUMP_SIM_HAVE_FSM
  if (a.controller == "fsm" && p.library && p.online.is_null())
    controller = makeFsmController(robot, a.controller_config, p.library.get(), a.allow_uncertified);
#endif
  if (!controller) controller = makeFactory(a, robot)(p.task, p.traj);

  // Rollout k of the randomized certification: the same perturbation as --certify --robust draws for this
  // entry id (--name or the index's id) and --seed.
  const Perturbation perturbation =
      a.rollout < 0 ? nominalPerturbation(cfg) : samplePerturbation(cfg.randomization, a.seed, p.name, a.rollout);
  MujocoPlant plant(robot, a.rollout < 0 ? cfg : perturbedConfig(cfg, perturbation), &p.task);
  if (a.rollout >= 0) applyPerturbation(perturbation, &plant);
  RunOptions opt;
  opt.plan = &p.traj;
  const bool pictures = !a.render_dir.empty() || !a.log_csv.empty();
  if (pictures) opt.record_rate_hz = 200;
  RunLog log;
  const JumpMetrics m = runClosedLoop(plant, *controller, p.task, opt, pictures ? &log : nullptr);
  writeRunOutputs(a, robot, cfg, p, log);
  return m;
}

int runOne(const Args& a, const RobotModel& robot, const SimConfig& cfg) {
  Play p = choosePlay(a, robot);
  const JumpMetrics m = runPlay(a, robot, cfg, p);
  if (a.json) {
    Json j = jump::cli::parseJson(metricsJson(m));
    if (!p.online.is_null()) j["online"] = p.online;
    jump::cli::printJson(j);
  } else {
    printHuman(p.name + " (" + describeTask(p.task) + ")", m);
  }
  return m.success ? jump::cli::kExitOk : jump::cli::kExitRefused;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"sim_jump: closed-loop MuJoCo jump of the Mini Cheetah (stand, jump, land, stand)", "sim_jump"};
  app.add_option("--trajectory", a.trajectory, "trajectory file (.traj) to play");
  app.add_option("--library", a.library, "library directory (index.yaml + trajectories)");
  app.add_flag("--hop", a.hop, "play the planner-independent analytic hop (smoke test; --distance sets its length)");
  auto* certify = app.add_flag("--certify", a.certify, "run every feasible entry of --library and write its certification");
  app.add_flag("--refine", a.refine,
               "tune push, rotation overshoot, take-off timing, landing posture and (sagittal families) push lean "
               "of the uncertified entries of --library with MuJoCo rollouts (writes <id>_refined.traj and "
               "updates the index)")
      ->excludes(certify);
  app.add_option("--rollouts", a.rollouts, "with --refine: rollouts per entry")->check(jump::cli::range(1, 1000));
  app.add_option("--only", a.only, "with --certify or --refine: only entries whose id contains this text");
  app.add_flag("--no-write", a.no_write, "with --certify: report only, leave the index untouched");
  app.add_option("--rollout", a.rollout, "with --trajectory: run rollout K of --certify --robust for this entry (its id, --seed)")
      ->check(jump::cli::range(0, 9999));
  app.add_flag("--failures", a.failures, "with --certify --robust: list every failed rollout and its perturbation");
  app.add_option("--threads", a.threads, "with --certify or --refine: runs in parallel; with --online: planner threads")->check(jump::cli::range(1, 16));
  app.add_option("--robust", a.robust,
                 "with --certify: randomized rollouts per entry besides the nominal run (friction, trunk mass and "
                 "CoM, torque constants, latency, landing height, stance, sensor noise; docs/simulation.md); with "
                 "--refine: rollouts certifying each refined plan afresh (default 20)")
      ->check(jump::cli::range(0, 10000));
  app.add_option("--seed", a.seed, "perturbation seed of --robust (rollout k of entry E is a function of seed, E, k)");
  auto* progress = app.add_flag("--progress", a.progress,
                                "with --certify or --refine: progress bar with ETA on stderr even when it is not a "
                                "terminal (default: on a terminal)");
  app.add_flag("--quiet", a.quiet, "no progress bar")->excludes(progress);
  jump::cli::addTaskFlags(app, &a.task);
  app.add_option("--controller", a.controller, "fsm (the project's controller) or playback (the sim's tracker)")
      ->check(jump::cli::oneOf({"fsm", "playback"}, "controller"));
  app.add_option("--controller-config", a.controller_config, "controller YAML (default config/controller/)");
  app.add_option("--robot-config", a.robot_config, "robot YAML (default config/robot/mini_cheetah.yaml)");
  app.add_option("--sim-config", a.sim_config, "sim YAML (default config/sim/mujoco.yaml)");
  app.add_option("--cone", a.cone, "override the friction cone")->check(jump::cli::oneOf({"elliptic", "pyramidal"}, "cone"));
  app.add_option("--impratio", a.impratio, "override impratio")->check(jump::cli::range(1.0, 1000.0));
  auto* online = app.add_flag("--online", a.online,
                              "with --library: plan the task (warm-started from the library, fast checks) when no "
                              "entry matches it within the selector's accuracy, then run the plan");
  app.add_option("--online-budget", a.online_budget, "with --online: planner evaluations (default: the planner config's)")
      ->check(jump::cli::nonNegative())
      ->needs(online);
  app.add_option("--planner-config", a.planner_config, "with --online: planner YAML (default config/planner/default.yaml)")
      ->needs(online);
  app.add_flag("--allow-uncertified", a.allow_uncertified,
               "with --library: let the controller play entries the simulator has not certified");
  app.add_flag("--json", a.json, "print the result as one JSON object on stdout");
  app.add_option("--render", a.render_dir, "write <name>_strip.png and <name>_run.csv into this directory");
  app.add_option("--log", a.log_csv, "write the run as CSV (simulated vs planned joints)");
  app.add_option("--name", a.name, "name of the run in outputs");
  jump::cli::addRenamedOption(app, "--jobs", "--threads");
  jump::cli::addRenamedOption(app, "--robot", "--robot-config");
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;
  try {
    if (a.online && (a.library.empty() || a.refine || a.certify))
      throw UsageError("--online needs --library DIR and a task (not --certify or --refine)");
    if ((a.refine || a.certify) && a.library.empty())
      throw UsageError(std::string(a.refine ? "--refine" : "--certify") + " needs --library DIR");
    // The robot trusts a certificate: it must come from the robot's own controller, not the sim's tracker.
    if (a.certify && a.controller != "fsm" && !a.no_write)
      throw UsageError("--certify writes certificates only with --controller fsm (add --no-write to try another)");
    const RobotModel robot = loadRobotModel(robotConfigPath(a));
    SimConfig cfg = loadSimConfig(a.sim_config.empty() ? defaultSimConfigPath() : a.sim_config);
    if (!a.cone.empty()) cfg.cone = a.cone;
    if (a.impratio > 0) cfg.impratio = a.impratio;
    if (a.refine) return runRefine(a, robot, cfg);
    if (a.certify) return runCertify(a, robot, cfg);
    return runOne(a, robot, cfg);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sim_jump: %s\n", e.what());
    return jump::cli::kExitUsage;
  } catch (const Refused& e) {
    std::fprintf(stderr, "sim_jump: %s\n", e.what());
    return jump::cli::kExitRefused;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_jump: %s\n", e.what());
    return jump::cli::kExitFailure;
  }
}
