// sim_reference: plays one of Cheetah-Software's hardware-proven plans (mc_flip.dat, front_jump_pitchup_v2.dat) with
// its own controller law in MuJoCo and prints the judge's landing metrics (docs/simulation.md "Calibration on
// Cheetah-Software's hardware plans"). Exit code 0 = the plan landed, 3 = it did not, 2 = bad usage, 1 = a file
// that cannot be read or written.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "jump/config_dir.h"
#include "jump_cli/cli.h"
#include "jump_cli/json.h"
#include "jump_sim/cheetah_reference.h"
#include "jump_sim/run_log_io.h"
#include "jump_sim/sim_config.h"

namespace {

using namespace jump;
using namespace jump::sim;

std::string vec(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.4g, %.4g, %.4g]", v.x(), v.y(), v.z());
  return buf;
}

void printJson(const std::string& plan_name, const std::string& file, const CheetahPlan& plan,
               const CheetahRunResult& r) {
  using jump::cli::Json;
  Json j;
  j["plan"] = plan_name;
  j["file"] = file;
  j["rows"] = plan.rows.size();
  j["landed"] = r.landed;
  j["target_distance_m"] = r.task.distance;
  j["peak_torque_by_joint_nm"] = jump::cli::jsonVec3(r.peak_torque_by_joint);
  j["contacts"] = Json::array();
  for (const auto& c : r.contact_spans)
    j["contacts"].push_back(Json{{"pair", c.pair}, {"onsets", c.onsets}, {"first_s", c.first}, {"last_s", c.last}});
  j["metrics"] = jump::cli::parseJson(metricsJson(r.metrics));
  jump::cli::printJson(j);
}

void printHuman(const std::string& plan_name, const CheetahPlan& plan, const CheetahRunResult& r) {
  const JumpMetrics& m = r.metrics;
  std::printf("%s (%zu rows, %.3f s): %s\n", plan_name.c_str(), plan.rows.size(), plan.duration(),
              r.landed ? "LANDED" : "DID NOT LAND");
  if (!m.failure.empty()) std::printf("  judge: %s\n", m.failure.c_str());
  std::printf("  judge success (10 cm / 10 deg)  %s\n", m.success ? "true" : "false");
  std::printf("  touchdown rotation            %.3f rad (target %.3f), at %.3f s after the plan's first row\n",
              m.touchdown_rotation, r.task.rotation, m.touchdown_time);
  std::printf("  take-off                      %.3f s, CoM velocity %s m/s, rate %.2f rad/s\n", m.takeoff_time,
              vec(m.takeoff_com_vel_W).c_str(), m.takeoff_rate);
  std::printf("  landing_orientation_error_rad %.3f (rotation %.3f rad)\n", m.landing_orientation_error_rad, m.rotation);
  std::printf("  landing_position_error_m      %.3f (target x %.3f m, final %s)\n", m.landing_position_error_m,
              r.task.distance, vec(m.final_pos_W).c_str());
  std::printf("  non_foot_contacts             %d\n", m.non_foot_contacts);
  for (const auto& c : r.contact_spans)
    std::printf("    %-24s %4d onsets, %.3f to %.3f s after the plan's first row\n", c.pair.c_str(), c.onsets, c.first,
                c.last);
  std::printf("  stood_after                   %s\n", m.stood_after ? "true" : "false");
  std::printf("  peak torque ab/ad, hip, knee  %s Nm\n", vec(r.peak_torque_by_joint).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Play a Cheetah-Software plan with its own law in MuJoCo and judge the landing", "sim_reference"};
  std::string plan_name, file, robot_path = ::jump::configDir() + "/robot/mini_cheetah_cheetah_software.yaml";
  std::string sim_path = defaultSimConfigPath(), log_path;
  bool json = false;
  app.add_option("--plan", plan_name, "back_flip (mc_flip.dat) or front_jump (front_jump_pitchup_v2.dat)")
      ->required()
      ->check(jump::cli::oneOf({"back_flip", "front_jump"}, "plan"));
  app.add_option("--file", file, "the plan file (22 float32 columns per 1 ms row)")->required();
  app.add_option("--robot-config", robot_path, "robot YAML (default: Cheetah-Software's Mini Cheetah)");
  jump::cli::addRenamedOption(app, "--robot", "--robot-config");
  app.add_option("--sim-config", sim_path, "sim config YAML (default: the shipped judge)");
  app.add_option("--log", log_path, "CSV of the run, one row per control tick (scripts/plot_joints.py)");
  app.add_flag("--json", json, "one JSON object");
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;
  CheetahMotion motion;
  cheetahMotionFromName(plan_name, &motion);
  try {
    const RobotModel robot = loadRobotModel(robot_path);
    const SimConfig sim = loadSimConfig(sim_path);
    const CheetahPlan plan = readCheetahPlan(file);
    const CheetahRunResult r = runCheetahReference(robot, sim, motion, plan);
    if (!log_path.empty()) writeRunCsv(log_path, r.log, nullptr);
    if (json)
      printJson(plan_name, file, plan, r);
    else
      printHuman(plan_name, plan, r);
    return r.landed ? jump::cli::kExitOk : jump::cli::kExitRefused;
  } catch (const std::exception& e) {  // a file that cannot be read, the log that cannot be written
    std::fprintf(stderr, "sim_reference: %s\n", e.what());
    return jump::cli::kExitFailure;
  }
}
