// sim_contact_study: how far feet slip under a hard take-off push, for MuJoCo's pyramidal and elliptic
// friction cones (docs/simulation.md, contact model). The push is the analytic hop (hop_trajectory.h) with its forward
// acceleration chosen so that every foot pushes at |f_x / f_z| = ratio (mu = 0.7), played by the playback
// controller (PD + feed-forward). Reports stance slip and take-off velocity against the plan.
// Usage: sim_contact_study [--ratios 0.3,0.5,0.6,0.65,0.69] [--impratio 10] [--json]
// --json prints one JSON object: {"runs": [{"model", "ratio", "stance_slip_m", ...}, ...]}.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "jump_cli/cli.h"
#include "jump_cli/json.h"

#include "jump_sim/hop_trajectory.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/playback_controller.h"

int main(int argc, char** argv) {
  std::vector<double> ratios = {0.3, 0.5, 0.6, 0.65, 0.69};
  double impratio = 10;
  bool json = false;
  CLI::App app{"stance slip under a hard push: pyramidal vs elliptic friction cone", "sim_contact_study"};
  app.add_option("--ratios", ratios, "|f_x/f_z| of the push, comma-separated")
      ->delimiter(',');
  app.add_option("--impratio", impratio, "impratio of the elliptic runs")->check(jump::cli::range(1.0, 1000.0));
  app.add_flag("--json", json, "one JSON object on stdout");
  if (const int rc = jump::cli::parse(app, argc, argv); rc >= 0) return rc;
  jump::cli::Json runs = jump::cli::Json::array();
  try {
    const jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
    const jump::sim::SimConfig base = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
    if (!json)
      std::printf("%-28s %6s %10s %10s %10s %10s %10s\n", "contact model", "ratio", "slip_mm", "vx_to", "vx_plan",
                  "vz_to", "vz_plan");
    for (double ratio : ratios) {
      jump::sim::HopSpec spec;
      // Forward acceleration a_x = ratio (a_z + g); the hop's distance follows from it.
      const double az = spec.lift_velocity / spec.push_duration;
      const double vx = ratio * (az + robot.gravity) * spec.push_duration;
      const double rise = 0.5 * spec.lift_velocity * spec.push_duration;
      const double v = spec.lift_velocity;
      const double t_flight = (v + std::sqrt(v * v + 2 * robot.gravity * rise)) / robot.gravity;
      spec.distance = vx * (0.5 * spec.push_duration + t_flight);
      const jump::Trajectory traj = jump::sim::makeHopTrajectory(robot, spec);
      const jump::JumpTask task = jump::sim::hopTask(spec);
      struct Model {
        const char* name;
        const char* cone;
        double impratio;
      };
      for (const Model& model : {Model{"pyramidal, impratio 1", "pyramidal", 1.0},
                                 Model{"elliptic, impratio 1", "elliptic", 1.0},
                                 Model{"elliptic, impratio", "elliptic", impratio}}) {
        jump::sim::SimConfig cfg = base;
        cfg.cone = model.cone;
        cfg.impratio = model.impratio;
        jump::sim::MujocoPlant plant(robot, cfg, &task);
        auto ctrl = jump::sim::makePlaybackController(robot, jump::sim::PlaybackConfig{}, &traj);
        jump::sim::RunOptions opt;
        opt.plan = &traj;
        const jump::sim::JumpMetrics m = jump::sim::runClosedLoop(plant, *ctrl, task, opt);
        char label[64];
        std::snprintf(label, sizeof(label), "%s%s", model.name,
                      model.impratio == impratio && model.impratio != 1.0 ? (" " + std::to_string(int(impratio))).c_str() : "");
        if (json)
          runs.push_back(jump::cli::Json{{"model", label},
                                         {"ratio", ratio},
                                         {"stance_slip_m", m.max_stance_slip_m},
                                         {"takeoff_vx", m.takeoff_com_vel_W.x()},
                                         {"planned_vx", m.planned_takeoff_vel_W.x()},
                                         {"takeoff_vz", m.takeoff_com_vel_W.z()},
                                         {"planned_vz", m.planned_takeoff_vel_W.z()},
                                         {"success", m.success}});
        else
          std::printf("%-28s %6.2f %10.1f %10.3f %10.3f %10.3f %10.3f\n", label, ratio, 1000 * m.max_stance_slip_m,
                      m.takeoff_com_vel_W.x(), m.planned_takeoff_vel_W.x(), m.takeoff_com_vel_W.z(),
                      m.planned_takeoff_vel_W.z());
      }
    }
    if (json) jump::cli::printJson(jump::cli::Json{{"runs", runs}});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_contact_study: %s\n", e.what());
    return jump::cli::kExitFailure;
  }
  return jump::cli::kExitOk;
}
