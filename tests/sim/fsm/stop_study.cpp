// sim_stop_study: what a stop sent during a jump does to the robot in MuJoCo, per jump, phase and policy
// (docs/controller.md, "Stops during a jump"). Plans: tests/sim/data (back_flip.traj, window_30cm.traj).
//   sim_stop_study [--data DIR]      one Markdown table row per run on stdout
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "jump/showcase_tasks.h"
#include "stop_run.h"

#ifndef JUMP_SIM_TEST_DATA
#define JUMP_SIM_TEST_DATA "tests/sim/data"
#endif

int main(int argc, char** argv) {
  using namespace jump::sim::stoptest;
  std::string data = JUMP_SIM_TEST_DATA;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--data") == 0 && i + 1 < argc) data = argv[++i];
    else return std::fprintf(stderr, "usage: sim_stop_study [--data DIR]\n"), 2;
  }
  try {
    const jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
    const jump::sim::SimConfig sim = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
    std::printf("| jump | stop in | policy | stage at stop | landed on its feet (s after stop, B speed) | final state | B height at rest (m) | tilt at rest (deg) "
                "| first non-foot contact (after stop, B speed) | max ground force (x weight) | max non-foot force (N) |\n"
                "|---|---|---|---|---|---|---:|---:|---|---:|---:|\n");
    for (const char* name : {"back_flip", "window_30cm"}) {
      const jump::JumpTask task = *jump::showcaseTask(name);
      const jump::Trajectory plan = jump::readTrajectory(data + "/" + name + ".traj");
      for (StopPhase phase : {StopPhase::kNone, StopPhase::kBlend, StopPhase::kStance, StopPhase::kFlight, StopPhase::kLanding}) {
        for (StopPolicy policy : {StopPolicy::kPassiveAtOnce, StopPolicy::kDampingAtOnce, StopPolicy::kShipped}) {
          if (phase == StopPhase::kNone && policy != StopPolicy::kShipped) continue;
          StopRunOptions o;
          o.phase = phase;
          o.policy = policy;
          const StopOutcome r = runStopDuringJump(robot, sim, task, plan, o);
          char contact[160] = "none";
          if (r.first_forbidden_time >= 0)
            std::snprintf(contact, sizeof contact, "%s, %.2f s, %.2f m/s", r.first_forbidden.c_str(), r.first_forbidden_time,
                          r.first_forbidden_speed);
          char rest[64] = "**no**";
          if (r.landedOnFeet()) std::snprintf(rest, sizeof rest, "yes, %.2f s, %.2f m/s", r.rest_time, r.rest_speed);
          std::printf("| %s | %s | %s | %s | %s | %s | %.3f | %.0f | %s | %.1f | %.0f |\n", name, phaseName(phase),
                      phase == StopPhase::kNone ? "no stop" : policyName(policy),
                      r.stop_sent ? r.stage_at_stop.c_str() : (phase == StopPhase::kNone ? "-" : "not reached"),
                      rest, r.final_state.c_str(), r.final_height,
                      r.final_tilt * 180.0 / M_PI, contact, r.max_ground_force / r.weight, r.max_non_foot_force);
          std::fflush(stdout);
        }
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_stop_study: %s\n", e.what());
    return 1;
  }
}
