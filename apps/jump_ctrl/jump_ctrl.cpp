// jump_ctrl: the jump controller process (docs/controller.md, docs/lcm-channels.md).
//   jump_ctrl [--backend test|sim|can] [--library DIR | --synthetic-library] [--controller-config controller.yaml]
//             [--process-config jump_ctrl.yaml] [--lcm-url URL] [--realtime | --fast] [--duration S]
//             [--exit-after-jumps N] [--can-config can.yaml] [--allow-uncertified] [--stand-up]
//             [--jump-preset NAME] [--report FILE] [--key FILE | --insecure]
//             [--rt-priority N] [--cpu K] [--mlockall]
#include <sys/resource.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "jump_ctrl/controller_process.h"
#include "jump_cli/cli.h"
#include "jump/showcase_tasks.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_fsm/test_bridge.h"
#ifdef JUMP_CTRL_HAVE_SIM
#include "jump_sim/mujoco_bridge.h"
#include "jump_sim/plant_summary.h"
#endif
#ifdef JUMP_CTRL_HAVE_PLANNER
#include "online_plan_function.h"
#endif
#ifdef JUMP_CTRL_HAVE_CAN
#include "jump_can/can_bridge.h"
#include "jump_can/can_config.h"
#endif

namespace {
std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

struct Args {
  std::string backend = "test";
  std::string library, config, process_config, lcm_url, can_config, jump_preset, report, key;
  bool synthetic = false, allow_uncertified = false, stand_up = false, insecure = false;
  int realtime = -1;  // -1: from the process config
  double duration = 0;
  unsigned exit_after_jumps = 0;
  int rt_priority = -1, cpu = -2;  // -1 / -2: from the process config
  bool mlockall = false;
};

// The command line (CLI11 through jump_cli: exit 0 after --help / --version, 2 for a bad flag, number or
// combination; README "Command line"). Returns -1 to go on, else the exit code.
int parse(int argc, char** argv, Args* a) {
  CLI::App app{"The jump controller process: the FSM on a back end, commanded over LCM (docs/controller.md, "
               "docs/lcm-channels.md).",
               "jump_ctrl"};
  app.add_option("--backend", a->backend, "test (no plant), sim (MuJoCo) or can (SocketCAN motors)")
      ->check(jump::cli::oneOf({"test", "sim", "can"}, "backend"));
  auto* library = app.add_option("--library", a->library, "library directory to jump from (index.yaml + trajectories)");
  app.add_flag("--synthetic-library", a->synthetic, "the built-in synthetic hops (uncertified test fixtures)")
      ->excludes(library);
  app.add_option("--controller-config", a->config, "controller YAML (default: config/controller/)");
  app.add_option("--process-config", a->process_config, "process YAML: LCM URL, channels, real time, command_auth");
  app.add_option("--lcm-url", a->lcm_url, "LCM URL (default: the process config's)");
  auto* realtime = app.add_flag_callback("--realtime", [a] { a->realtime = 1; }, "run the loop in real time");
  app.add_flag_callback("--fast", [a] { a->realtime = 0; }, "run the loop as fast as possible")->excludes(realtime);
  app.add_option("--duration", a->duration, "stop after this long (s of robot time; default: until a signal)")
      ->check(jump::cli::nonNegative());
  app.add_option("--exit-after-jumps", a->exit_after_jumps, "stop after N completed jumps (0: never)");
  app.add_option("--can-config", a->can_config, "with --backend can: robot-interface YAML (default config/robot_interface/)");
  app.add_flag("--allow-uncertified", a->allow_uncertified, "play library entries the simulator has not certified");
  app.add_flag("--stand-up", a->stand_up,
               "request stand_up at the first tick (the simulator starts the robot standing: without it the robot "
               "collapses in PASSIVE until a command arrives, and a stand-up from the collapse leaves the feet ~1 cm "
               "off the nominal stance, enough to spoil a back flip in MuJoCo)");
  app.add_option("--jump-preset", a->jump_preset,
                 "jump this showcase task at the first tick the robot stands in BALANCE_STAND, without a command (the "
                 "same robot time on every back end); with --backend sim the simulated scene holds its obstacles")
      ->check(jump::cli::oneOf(jump::showcaseTaskNames(), "preset"));
  app.add_option("--report", a->report, "at exit, the controller's status and (--backend sim) the plant's final state as YAML");
  auto* key = app.add_option("--key", a->key,
                             "the HMAC key LCM commands must be signed with (default: command_auth.key_file of the "
                             "process config); without a key only damping is accepted from LCM (docs/security.md)");
  app.add_flag("--insecure", a->insecure, "accept unsigned commands (tests and the simulator only)")->excludes(key);
  app.add_option("--rt-priority", a->rt_priority,
                 "SCHED_FIFO priority 1-99 (0: normal scheduling), over the process config's scheduling block; a call "
                 "that fails stops the start (docs/controller.md \"Real time\")")
      ->check(CLI::Range(0, 99));
  app.add_option("--cpu", a->cpu, "pin the process to this CPU (-1: no affinity), over the process config")
      ->check(CLI::Range(-1, 1023));
  app.add_flag("--mlockall", a->mlockall, "lock the process's memory (mlockall), over the process config");
  jump::cli::addRenamedOption(app, "--config", "--controller-config");
  return jump::cli::parse(app, argc, argv);
}

// The simulated plant behind --backend sim, kept for the report.
struct SimPlant {
#ifdef JUMP_CTRL_HAVE_SIM
  std::shared_ptr<jump::sim::MujocoPlant> plant;
#endif
};

std::unique_ptr<jump::RobotBridge> makeBridge(const Args& a, const jump::RobotModel& model,
                                              const jump::fsm::ControllerConfig& cfg, SimPlant* sim) {
  if (a.backend == "test") return std::make_unique<jump::fsm::TestRobotBridge>(model);
  if (a.backend == "sim") {
#ifdef JUMP_CTRL_HAVE_SIM
    const std::optional<jump::JumpTask> scene =
        a.jump_preset.empty() ? std::nullopt : jump::showcaseTask(a.jump_preset);
    sim->plant = std::make_shared<jump::sim::MujocoPlant>(
        model, jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath()), scene ? &*scene : nullptr);
    return jump::sim::makeMujocoBridge(sim->plant);
#else
    (void)sim;
    throw std::runtime_error("this jump_ctrl was built without the MuJoCo back end (sim/)");
#endif
  }
  (void)sim;
#ifdef JUMP_CTRL_HAVE_CAN
  const std::string can_path = a.can_config.empty() ? jump::can::defaultCanConfigPath() : a.can_config;
  // Gains the firmware would clamp silently must not pass: the controller was tuned (and certified) with them.
  const std::vector<std::string> gain_problems =
      jump::can::gainLimitProblems(jump::can::loadCanConfig(can_path), cfg.max_kp, cfg.max_kd);
  if (!gain_problems.empty()) {
    std::string list;
    for (const std::string& p : gain_problems) list += "\n  - " + p;
    throw std::runtime_error("controller gain limits (max_kp / max_kd) beyond what the motors of " + can_path +
                             " apply:" + list);
  }
  return jump::can::makeCanBridge(model, can_path);
#else
  (void)cfg;
  throw std::runtime_error("this jump_ctrl was built without the CAN back end (robot_interface/)");
#endif
}
// The run's outcome as YAML: the controller's status and, on the simulator, the plant's ground truth.
void writeReport(const std::string& path, const jump::fsm::JumpStatus& s, long ticks, const SimPlant& sim) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << std::setprecision(9) << "ticks: " << ticks << "\ncontroller_time_s: " << s.time
      << "\nstate: " << jump::fsm::fsmStateName(s.state) << "\njumps_completed: " << s.jumps_completed
      << "\nselected_entry: \"" << s.selected_entry << "\"\ntouchdown_detected: "
      << (s.touchdown_detected ? "true" : "false") << "\ntouchdown_time_s: " << s.touchdown_time
      << "\nplanned_touchdown_time_s: " << s.planned_touchdown_time << "\nfault: \"" << s.fault << "\"\n";
#ifdef JUMP_CTRL_HAVE_SIM
  if (sim.plant) jump::sim::writePlantSummary(out, *sim.plant);
#else
  (void)sim;
#endif
}
// The online planner when the process config asks for it (absent: on with the sim back end, off with can and
// test), else null. With the sim back end a plan must also land in MuJoCo before it is played.
std::unique_ptr<jump::fsm::OnlinePlanner> makeOnlinePlanner(const Args& a, const jump::fsm::ProcessConfig& pc,
                                                            const jump::RobotModel& model,
                                                            const jump::TrajectoryLibrary* library) {
  if (!pc.online_planning.enabled.value_or(a.backend == "sim")) return nullptr;
#ifdef JUMP_CTRL_HAVE_PLANNER
  jump::fsm::OnlinePlanSetup setup;
  setup.robot = model;
  setup.library = library;
  setup.budget = pc.online_planning.budget;
  setup.judge = a.backend == "sim";
  setup.controller_config = a.config;
  // A SCHED_FIFO loop preempts a normal worker on waking: the worker may then keep a share of a busy computer.
  const auto priority = pc.scheduling.fifo_priority > 0 ? jump::fsm::WorkerPriority::kBackground
                                                        : jump::fsm::WorkerPriority::kIdle;
  std::cerr << "jump_ctrl: online planning on (" << (setup.judge ? "fast checks and the MuJoCo judge" : "fast checks")
            << "; worker " << jump::fsm::workerPriorityName(priority) << ")\n";
  return std::make_unique<jump::fsm::OnlinePlanner>(jump::fsm::makeOnlinePlanFunction(setup), priority);
#else
  (void)model, (void)library;
  throw std::runtime_error("online_planning: this jump_ctrl was built without the planner (JUMP_BUILD_PLANNER)");
#endif
}

// --insecure, else the key of --key or of the process config, else no key (damping only).
jump::fsm::CommandPolicy commandPolicy(const Args& a, const jump::fsm::ProcessConfig& pc) {
  using jump::fsm::CommandPolicy;
  const std::string path = a.key.empty() ? pc.command_auth.key_file : a.key;
  if (a.insecure) {
    if (!path.empty()) throw std::runtime_error("--insecure with command_auth.key_file " + path + " set: choose one");
    std::cerr << "jump_ctrl: --insecure: unsigned LCM commands are accepted\n";
    return CommandPolicy::insecure();
  }
  if (path.empty()) {
    std::cerr << "jump_ctrl: no key (--key FILE): only damping is accepted from LCM\n";
    return CommandPolicy{};
  }
  return CommandPolicy::authenticated(jump::fsm::auth::loadKeyFile(path), pc.command_auth.timestamp_window);
}

rusage threadUsage() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u;
}
// The calling thread's page faults and preemptions since `start`.
std::string usageSince(const rusage& start) {
  const rusage now = threadUsage();
  return std::to_string(now.ru_minflt - start.ru_minflt) + " minor / " + std::to_string(now.ru_majflt - start.ru_majflt) +
         " major page faults, " + std::to_string(now.ru_nivcsw - start.ru_nivcsw) + " involuntary context switches";
}

// The last lines: what the loop's ticks cost and what stalled them, then the run's outcome.
void printLoopSummary(const jump::fsm::ControllerProcess& process, const jump::fsm::JumpStatus& s, long ticks,
                      const rusage& loop_start) {
  const jump::fsm::LatenessHistogram &work = process.tickWork(), &stall = process.tickStall(),
                                      &late = process.lateness();
  std::cerr << "jump_ctrl: loop thread: tick work p50/p99/max " << work.quantile(0.5) * 1e6 << "/"
            << work.quantile(0.99) * 1e6 << "/" << work.max() * 1e6 << " us, not running during it p99/max "
            << stall.quantile(0.99) * 1e6 << "/" << stall.max() * 1e6 << " us, " << usageSince(loop_start) << "\n";
  std::cerr << "jump_ctrl: stopped after " << ticks << " ticks (" << s.time << " s), state "
            << jump::fsm::fsmStateName(s.state) << ", jumps " << s.jumps_completed << ", overruns "
            << process.overruns() << ", tick lateness p50/p99/max " << late.quantile(0.5) * 1e6 << "/"
            << late.quantile(0.99) * 1e6 << "/" << late.max() * 1e6 << " us\n";
}
}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (const int rc = parse(argc, argv, &a); rc >= 0) return rc;
  try {
    const jump::RobotModel model = jump::loadRobotModel(jump::defaultRobotConfigPath());
    jump::fsm::ControllerConfig cfg =
        jump::fsm::loadControllerConfig(a.config.empty() ? jump::fsm::defaultControllerConfigPath() : a.config);
    // The synthetic hops are fixtures the simulator never certified: playing them needs the override.
    if (a.allow_uncertified || a.synthetic) cfg.allow_uncertified = true;
    jump::fsm::ProcessConfig pc =
        jump::fsm::loadProcessConfig(a.process_config.empty() ? jump::fsm::defaultProcessConfigPath() : a.process_config);
    if (!a.lcm_url.empty()) pc.lcm_url = a.lcm_url;
    if (a.realtime >= 0) pc.realtime = a.realtime == 1;
    if (a.rt_priority >= 0) pc.scheduling.fifo_priority = a.rt_priority;
    if (a.cpu >= -1) pc.scheduling.cpu = a.cpu;
    if (a.mlockall) pc.scheduling.lock_memory = true;
    // Before anything else is loaded: a key file others can read stops the start.
    const jump::fsm::CommandPolicy policy = commandPolicy(a, pc);

    // The library is loaded (checksum-verified, and plausible for the robot model) once, before the loop.
    std::unique_ptr<jump::TrajectoryLibrary> library;
    if (a.synthetic) {
      library = std::make_unique<jump::TrajectoryLibrary>(jump::fsm::makeSyntheticLibrary(model));
    } else if (!a.library.empty()) {
      jump::IndexLoadReport report;
      library = std::make_unique<jump::TrajectoryLibrary>(jump::TrajectoryLibrary::load(a.library, model, &report));
      for (const auto& e : report.errors) std::cerr << "jump_ctrl: library: " << e << "\n";
    }
    std::cerr << "jump_ctrl: backend " << a.backend << ", library "
              << (library ? std::to_string(library->size()) + " entries" : std::string("none")) << ", "
              << cfg.control_rate_hz << " Hz, " << (pc.realtime ? "real time" : "as fast as possible") << "\n";

    lcm::LCM lcm(pc.lcm_url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM (" + (pc.lcm_url.empty() ? std::string("default URL") : pc.lcm_url) + ")");
    SimPlant sim;
    std::unique_ptr<jump::RobotBridge> bridge = makeBridge(a, model, cfg, &sim);
    jump::fsm::JumpController controller(model, cfg, library.get());
    // Before the real-time setup: the worker keeps normal scheduling and every CPU.
    const std::unique_ptr<jump::fsm::OnlinePlanner> online = makeOnlinePlanner(a, pc, model, library.get());
    jump::fsm::ControllerProcess process(lcm, *bridge, controller, pc, policy);
    process.setOnlinePlanner(online.get());
    if (!a.jump_preset.empty()) process.scheduleJump(*jump::showcaseTask(a.jump_preset));
    if (a.stand_up) {
      std::string why;
      if (!controller.requestControlMode(jump::fsm::ControlMode::kStandUp, &why)) throw std::runtime_error(why);
    }

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    jump::fsm::RunLimits limits;
    limits.duration = a.duration;
    limits.exit_after_jumps = a.exit_after_jumps;
    limits.stop = &g_stop;
    const std::string scheduling = jump::fsm::applyRealtime(pc.scheduling);  // throws when a call fails
    std::cerr << "jump_ctrl: " << scheduling << "\n";
    // The worker was made before the setup, on every CPU: a pinned loop keeps its CPU to itself.
    if (online && pc.scheduling.cpu >= 0)
      std::cerr << "jump_ctrl: online planner " << online->keepWorkerOffCpu(pc.scheduling.cpu) << "\n";
    const rusage loop_start = threadUsage();
    const long ticks = process.run(limits);
    const jump::fsm::JumpStatus s = controller.status();
    printLoopSummary(process, s, ticks, loop_start);
    if (!a.report.empty()) writeReport(a.report, s, ticks, sim);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "jump_ctrl: " << e.what() << "\n";
    return 1;
  }
}
