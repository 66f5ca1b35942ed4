// Representative planned jumps (planner output stored in tests/sim/data/) in closed loop with the
// project's controller. Each run is a few seconds of simulation.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "jump/showcase_tasks.h"
#include "jump_sim/fsm_loop_controller.h"
#include "jump_sim/jump_run.h"
#include "jump_sim/refinement.h"
#include "jump_sim/run_log_io.h"

#ifndef JUMP_SIM_TEST_DATA
#define JUMP_SIM_TEST_DATA "tests/sim/data"
#endif

namespace {

struct SimPlannedJumps : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());

  jump::sim::JumpMetrics run(const jump::JumpTask& task, const jump::Trajectory& traj,
                             const jump::sim::ControllerConfigEdit& edit = {},
                             const std::array<jump::Vec3, jump::kNumLegs>* stance_offsets_B = nullptr) {
    auto ctrl = jump::sim::makeFsmControllerForTrajectory(robot, "", task, traj, edit);
    jump::sim::MujocoPlant plant(robot, config, &task);
    if (stance_offsets_B != nullptr) plant.setStanceOffsets(*stance_offsets_B);
    jump::sim::RunOptions opt;
    opt.plan = &traj;
    return jump::sim::runClosedLoop(plant, *ctrl, task, opt);
  }
};

TEST_F(SimPlannedJumps, FrontJumpTracksThePushAndTheFeetStayWhereTheyLand) {
  // tests/sim/data/front_jump_0p4.traj (front jump 0.4 m). Take-off on time, upright, no non-foot contact,
  // standing. This plan puts B on the target AT touchdown (1.5 m/s forward); the landing places the feet
  // landing_velocity_gain x v ahead and the body settles over them, so it ends ~0.09 m beyond its touchdown
  // point: the final position is the touchdown footprint's, not a slide (the planner aims short for that).
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/front_jump_0p4.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kFrontJump);
  task.distance = 0.4;
  const jump::fsm::ControllerConfig shipped = jump::fsm::loadControllerConfig(jump::fsm::defaultControllerConfigPath());
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_TRUE(m.jumped);
  EXPECT_NEAR(m.takeoff_time, traj.info.takeoff_time, 0.01);
  EXPECT_LT(m.max_stance_slip_m, 0.01);
  EXPECT_TRUE(m.stood_after) << jump::sim::metricsJson(m);
  EXPECT_EQ(m.non_foot_contacts, 0);
  EXPECT_LT(m.landing_orientation_error_rad, 0.05);
  const double lead = shipped.landing_velocity_gain * m.touchdown_com_vel_W.x();
  EXPECT_NEAR(m.final_pos_W.x(), m.touchdown_pos_W.x() + lead, 0.04) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, TheRunLogRecordsTheGroundForcesBesideThePlans) {
  // The log (sim_jump --log) is how a plan's forces are checked against MuJoCo's: ground on foot, W, +z up, with
  // the plan's force of the same foot and instant, the foot centres and the whole-robot CoM beside it.
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/front_jump_0p4.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kFrontJump);
  task.distance = 0.4;
  auto ctrl = jump::sim::makeFsmControllerForTrajectory(robot, "", task, traj);
  jump::sim::MujocoPlant plant(robot, config, &task);
  jump::sim::RunOptions opt;
  opt.plan = &traj;
  opt.record_rate_hz = 200;
  jump::sim::RunLog log;
  jump::sim::runClosedLoop(plant, *ctrl, task, opt, &log);
  const std::string path = (std::filesystem::temp_directory_path() / "run_log_forces_test.csv").string();
  jump::sim::writeRunCsv(path, log, &traj);
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  std::map<std::string, int> col;
  {
    std::stringstream ss(line);
    std::string name;
    for (int i = 0; std::getline(ss, name, ','); ++i) col[name] = i;
  }
  for (const char* name : {"f_W_FR_z", "f_plan_W_RL_x", "foot_W_FL_y", "com_W_z"}) ASSERT_TRUE(col.count(name)) << name;
  const double weight = robot.mass * robot.gravity;
  int push_rows = 0, flight_rows = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) v.push_back(std::stod(x));
    const double t = v[col["t"]];
    double fz = 0, plan_fz = 0;
    for (const char* leg : {"FR", "FL", "RR", "RL"}) {
      fz += v[col[std::string("f_W_") + leg + "_z"]];
      plan_fz += v[col[std::string("f_plan_W_") + leg + "_z"]];
    }
    if (t >= 0 && t < 0.03) {  // the push's first frames: near the stand's load, as planned
      ++push_rows;
      EXPECT_NEAR(fz, plan_fz, 0.15 * weight) << "t " << t;
      EXPECT_NEAR(fz, weight, 0.3 * weight) << "t " << t;
      EXPECT_GT(v[col["com_W_z"]], 0.2);
    }
    if (t > traj.info.takeoff_time + 0.05 && t < traj.info.touchdown_time - 0.05) {  // ballistic
      ++flight_rows;
      EXPECT_EQ(fz, 0.0) << "t " << t;
    }
  }
  EXPECT_GT(push_rows, 3);
  EXPECT_GT(flight_rows, 3);
  std::filesystem::remove(path);
}

TEST_F(SimPlannedJumps, FrontJumpAimedShortLandsOnTarget) {
  // tests/sim/data/front_jump_0p4_short.traj (front jump 0.4 m): touches down 0.31 m at 1.2 m/s and lands on the target.
  const jump::Trajectory traj =
      jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/front_jump_0p4_short.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kFrontJump);
  task.distance = 0.4;
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
  EXPECT_LT(m.landing_position_error_m, 0.05);
}

TEST_F(SimPlannedJumps, RightJumpLandsSidewaysWithoutRollingOver) {
  // right_jump -0.3 m (feasibility_rules, seed 1): touches down at -0.96 m/s sideways, enough to roll over its
  // right legs; the capture-point placement sideways and the body landing keep it upright.
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/right_jump_0p3.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kRightJump);
  task.distance = -0.3;
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
  EXPECT_LT(m.final_pos_W.y(), -0.2);  // it went right
}

TEST_F(SimPlannedJumps, RefinedFrontJumpLandsOnTarget) {
  // The refinement stage's result for this plan (sim_jump --refine, 21 rollouts): push +12.5 %, last pair +30 %.
  const jump::Trajectory plan = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/front_jump_0p4.traj");
  jump::sim::RefineParams p;
  p.push_scale = 0.125;
  p.last_pair_scale = 0.3;
  const jump::Trajectory traj = jump::sim::applyRefinement(plan, p);
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kFrontJump);
  task.distance = 0.4;
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, RearJumpLandsOnTarget) {
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/rear_jump_0p3.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kRearJump);
  task.distance = -0.3;
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
  EXPECT_LT(m.final_pos_W.x(), -0.2);  // it went backwards
}

TEST_F(SimPlannedJumps, YawSpinTurnsNinetyDegreesAndLands) {
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/yaw_spin_90deg.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kYawSpin);
  task.rotation = 1.571;
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
  EXPECT_NEAR(m.rotation, 1.571, 0.17);
}

TEST_F(SimPlannedJumps, FrontFlipRotatesAsPlannedWithThePlansTuck) {
  // The planner models its own tuck (composite inertia): followed, the flip turns 2 pi as planned and the robot
  // stands after. It touches down at 12 rad/s; the landing posture placed for the attitude 30 ms ahead
  // (task_profiles.flip.attitude_lead_time) and the body landing land it on target.
  const jump::Trajectory plan = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/front_flip_0p2.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kFrontFlip);
  task.distance = 0.2;
  auto plan_flight = [](jump::fsm::ControllerConfig* c) {
    c->profile(jump::fsm::TaskClass::kFlip).use_plan_flight = true;
  };
  const jump::sim::JumpMetrics m = run(task, plan, plan_flight);
  EXPECT_NEAR(m.touchdown_rotation, 2 * M_PI, 0.15) << jump::sim::metricsJson(m);
  EXPECT_LT(m.landing_orientation_error_rad, 0.17);
  EXPECT_EQ(m.non_foot_contacts, 0);
  EXPECT_TRUE(m.stood_after);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, DeskShowcaseLandsOnTheDeskInThePlansPosture) {
  // The 27 cm desk (edge 0.30 m, target 0.55 m; tests/sim/data/desk_27cm.traj): touchdown B at 0.40 with the plan's
  // landing posture puts all four feet on the desk. The stand footprint would put the rear feet before the edge
  // (it then fell back off the desk): obstacle tasks land in the plan's posture.
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/desk_27cm.traj");
  const jump::JumpTask task = *jump::showcaseTask("desk_27cm");
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
  EXPECT_NEAR(m.final_pos_W.z(), robot.standHeight() + 0.27, 0.03) << "standing on the desk";
  auto stand_footprint = [](jump::fsm::ControllerConfig* c) {
    c->profile(jump::fsm::TaskClass::kJumpOntoDesk).landing_posture_from_plan = false;
  };
  const jump::sim::JumpMetrics off = run(task, traj, stand_footprint);
  EXPECT_FALSE(off.success) << "the desk needs the plan's posture: " << jump::sim::metricsJson(off);
}

TEST_F(SimPlannedJumps, LeftFlipOverTheWallClearsItAndLands) {
  // The left flip over the 27 cm wall (near face 0.30 m, target 0.60 m; tests/sim/data/left_flip_over_27cm.traj):
  // no part but the feet touches the wall or the ground, upright within 10 deg and 10 cm of the target,
  // standing (measured 0.038 m, 0.049 rad; touchdown at -6.83 rad for -6.28 planned: the landing absorbs it).
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/left_flip_over_27cm.traj");
  const jump::JumpTask task = *jump::showcaseTask("left_flip_over_27cm");
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_EQ(m.non_foot_contacts, 0) << jump::sim::metricsJson(m);
  EXPECT_GT(m.final_pos_W.y(), task.obstacles[0].end + 0.2) << "landed beyond the wall";
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, WindowShowcasePassesWallAndLintelAndLands) {
  // The 30 cm window (wall x 0.28-0.33 m, lintel 0.75 m up, target 0.80 m; `jump_planner plan --preset
  // window_30cm --seed 2 --threads 1`, 56.7 J): no part of the robot touches wall, lintel or ground, it lands on
  // target and stands. The take-off is steeper than planned (the trunk pitches behind the plan while the rear
  // pair is planted), so the flight is 32-44 ms longer (seeds 1-5): the flight reference runs on the measured
  // fall and the plan's own untuck is followed to touchdown (docs/controller.md "Jumps over obstacles").
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/window_30cm.traj");
  const jump::JumpTask task = *jump::showcaseTask("window_30cm");
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_TRUE(m.jumped);
  EXPECT_EQ(m.non_foot_contacts, 0) << jump::sim::metricsJson(m);
  EXPECT_GT(m.final_pos_W.x(), task.obstacles[0].end + 0.4) << "all four legs beyond the wall";
  EXPECT_GT(m.touchdown_time, m.planned_touchdown_time + 0.02) << "the known take-off error is still there";
  EXPECT_TRUE(m.stood_after) << jump::sim::metricsJson(m);
  EXPECT_LT(m.landing_position_error_m, 0.07) << jump::sim::metricsJson(m);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, WindowLandsWithTheFlightClockFromLegOdometry) {
  // Without a body position source (the real robot without motion capture) the flight clock takes B's height and
  // vertical speed from the planted legs at take-off and propagates them ballistically: it lands the same way.
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/window_30cm.traj");
  const jump::JumpTask task = *jump::showcaseTask("window_30cm");
  auto odometry = [](jump::fsm::ControllerConfig* c) { c->flight_clock_from_leg_odometry_only = true; };
  const jump::sim::JumpMetrics m = run(task, traj, odometry);
  EXPECT_EQ(m.non_foot_contacts, 0) << jump::sim::metricsJson(m);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, LeftFlipOverAGroundObstacleLandsWithoutMotionCapture) {
  // Small library left_flip_ground_000 (left flip 0.6 m, -2 pi, over a 16.7 cm obstacle at y 0.30-0.35 m) with
  // the controller given no body position or velocity, as on CAN without motion capture. Its untuck towards the
  // plan's touchdown velocity is fast enough that the knees lag their command by 0.26 rad while extending, and the
  // flip's rotation keeps the IMU above the impact threshold: read as a touchdown, that lag would start the landing
  // early in the air and land the flip short. So the knee cue needs the knee being bent (fsm_state_jump.cpp).
  config.body_state_to_controller = false;
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/left_flip_ground.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kLeftFlip);
  task.distance = 0.6;
  task.rotation = -2 * M_PI;
  task.num_obstacles = 1;
  task.obstacles[0].kind = jump::Obstacle::Kind::kGround;
  task.obstacles[0].start = 0.30;
  task.obstacles[0].end = 0.35;
  task.obstacles[0].height = 0.167;
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_GT(m.touchdown_time, 0.0) << "faulted in the air before any foot touched down";
  EXPECT_EQ(m.non_foot_contacts, 0) << jump::sim::metricsJson(m);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

// Joint speeds with white noise of 1.5 rad/s (seeded, 15 times the judge's): the odometry's take-off speed is fitted
// over the push's last 30 ms against the plan (takeoff_odometry.h).
jump::sim::JumpMetrics windowOnNoisyLegOdometry(SimPlannedJumps& fixture, double fit_window) {
  fixture.config.joint_velocity_noise = 1.5;
  fixture.config.joint_position_noise = 0.0;  // joint speed noise alone, whatever the shipped levels
  fixture.config.gyro_noise = 0.0;
  fixture.config.noise_seed = 2;
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/window_30cm.traj");
  auto odometry = [fit_window](jump::fsm::ControllerConfig* c) {
    c->flight_clock_from_leg_odometry_only = true;
    c->leg_odometry_fit_window = fit_window;
  };
  return fixture.run(*jump::showcaseTask("window_30cm"), traj, odometry);
}

TEST_F(SimPlannedJumps, WindowLandsOnLegOdometryUnderJointSpeedNoise) {
  const double shipped = jump::fsm::loadControllerConfig(jump::fsm::defaultControllerConfigPath()).leg_odometry_fit_window;
  ASSERT_GT(shipped, 0.0);
  const jump::sim::JumpMetrics m = windowOnNoisyLegOdometry(*this, shipped);
  EXPECT_EQ(m.non_foot_contacts, 0) << jump::sim::metricsJson(m);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, BackFlipTurnsTwoPiBackwardAndLandsUpright) {
  // The showcase back flip: rotation as planned at touchdown, upright, standing, no non-foot contact, on target.
  const jump::Trajectory plan = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/back_flip.traj");
  const jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kBackFlip);
  auto plan_flight = [](jump::fsm::ControllerConfig* c) {
    c->profile(jump::fsm::TaskClass::kFlip).use_plan_flight = true;
  };
  const jump::sim::JumpMetrics m = run(task, plan, plan_flight);
  EXPECT_NEAR(m.touchdown_rotation, -2 * M_PI, 0.15) << jump::sim::metricsJson(m);
  EXPECT_LT(m.landing_orientation_error_rad, 0.17);
  EXPECT_EQ(m.non_foot_contacts, 0);
  EXPECT_TRUE(m.stood_after);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, BackFlipSetDownOffTheFootprintPushesOffAsPlanned) {
  // The robot set down with each foot 1 cm off the plan's footprint (the randomized certification's
  // stance_offset): the planted legs follow the planned body path to the measured feet, and the flip lands.
  const jump::Trajectory plan = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/back_flip.traj");
  const jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kBackFlip);
  // The footprint twisted: right feet 1 cm forward, left feet 1 cm back (played with the plan's joints, the
  // legs fight over the trunk's yaw, the flip under-rotates 0.44 rad and lands 0.43 m off).
  const std::array<jump::Vec3, jump::kNumLegs> offsets{jump::Vec3(0.01, 0, 0), jump::Vec3(-0.01, 0, 0),
                                                       jump::Vec3(0.01, 0, 0), jump::Vec3(-0.01, 0, 0)};
  const jump::sim::JumpMetrics m = run(task, plan, {}, &offsets);
  EXPECT_NEAR(m.touchdown_rotation, -2 * M_PI, 0.3) << jump::sim::metricsJson(m);
  EXPECT_EQ(m.non_foot_contacts, 0);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, TrunkFeedbackHoldsTheBackFlipsTakeOffOnAnOffCentreHeavierTrunk) {
  // The trunk 10 % heavier with its CoM 1.5 cm back and to the left, the rear motors 10 % weak: through the rear
  // pair's pivot the push leaves off the planned velocity. The trunk feedback (shipped stance_feedback) from the
  // IMU and the planted legs holds the take-off to the plan; with its gains at 0 the error is larger.
  const jump::Trajectory plan = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/back_flip.traj");
  const jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kBackFlip);
  auto takeoffError = [&](const jump::sim::ControllerConfigEdit& edit) {
    auto ctrl = jump::sim::makeFsmControllerForTrajectory(robot, "", task, plan, edit);
    jump::sim::MujocoPlant plant(robot, config, &task);
    plant.scaleTrunkMass(1.1);
    plant.offsetTrunkCom(jump::Vec3(-0.015, 0.015, 0));
    jump::JointVector kt;
    kt.fill(1.0);
    for (int j = 6; j < jump::kNumJoints; ++j) kt[j] = 0.9;  // RR, RL
    plant.setTorqueScale(kt);
    plant.resetToStand();
    jump::sim::RunOptions opt;
    opt.plan = &plan;
    const jump::sim::JumpMetrics m = jump::sim::runClosedLoop(plant, *ctrl, task, opt);
    EXPECT_TRUE(m.jumped);
    return (m.takeoff_com_vel_W - m.planned_takeoff_vel_W).norm();
  };
  const double with_feedback = takeoffError({});
  const double without = takeoffError([](jump::fsm::ControllerConfig* c) { c->stance_feedback = {}; });
  EXPECT_LT(with_feedback, 0.7 * without) << "with " << with_feedback << " m/s, without " << without << " m/s";
}

}  // namespace

namespace {

jump::JumpTask straddledGroundObstacleTask() {
  // Small library front_jump_ground_001: front jump 0.318 m over an 11.7 cm obstacle [0.244, 0.28] m that the
  // robot straddles at the target (front pair beyond it, rear pair short of it).
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kFrontJump);
  task.distance = 0.318;
  task.num_obstacles = 1;
  task.obstacles[0].kind = jump::Obstacle::Kind::kGround;
  task.obstacles[0].start = 0.244;
  task.obstacles[0].end = 0.28;
  task.obstacles[0].height = 0.117;
  return task;
}

TEST_F(SimPlannedJumps, StraddledGroundObstacleLandsWithTheThighsClear) {
  // Planned with the straddle landing posture (obstacle_swing.straddle.landing_hip_forward 0.25; `jump_planner
  // plan --family front_jump --distance 0.318 --ground-obstacle 0.244,0.28,0.117 --seed 3310951655371883927
  // --budget 60000 --threads 1`, 16.9 J): B touches down 0.23 m, nearer its stand over the landed feet, and
  // settles there with the front knees beyond the obstacle's far face.
  const jump::Trajectory traj =
      jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/front_jump_ground_straddle.traj");
  const jump::JumpTask task = straddledGroundObstacleTask();
  const jump::sim::JumpMetrics m = run(task, traj);
  EXPECT_EQ(m.non_foot_contacts, 0) << jump::sim::metricsJson(m);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
}

// A family's task of `distance` m past one obstacle.
jump::JumpTask taskPastOneObstacle(jump::JumpFamily family, double distance, const jump::Obstacle& obstacle) {
  jump::JumpTask task = jump::defaultTask(family);
  task.distance = distance;
  task.num_obstacles = 1;
  task.obstacles[0] = obstacle;
  return task;
}

TEST_F(SimPlannedJumps, SideJumpOverAGroundObstacleShiftsItsLandingFeetNoFurtherThanTheObstacle) {
  // Left jump 0.24 m straddling an 8.3 cm obstacle [0.19, 0.23] m (tests/sim/data/README.md): the plan's right
  // feet touch down 6 cm short of it, and the landing's capture shift (about 9 cm at 1.2 m/s sideways) would put
  // the front-right foot on it; the shift stops short of the obstacle's face (landing_obstacle_clearance).
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/left_jump_ground_straddle.traj");
  const jump::sim::JumpMetrics m = run(
      taskPastOneObstacle(jump::JumpFamily::kLeftJump, 0.24, {jump::Obstacle::Kind::kGround, 0.19, 0.23, 0.083}), traj);
  EXPECT_EQ(m.non_foot_contacts, 0) << jump::sim::metricsJson(m);
  EXPECT_TRUE(m.success_tight) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, JumpUnderABarTouchesDownOnItsLeadingFeet) {
  // Front jump 0.363 m under a bar at 0.633 m (tests/sim/data/README.md): a 0.12 s flat flight that touches down
  // pitched nose-up. With the rear feet level they land first, 0.06 s early, and the robot ends 10.9 cm off;
  // held higher (task_profiles.jump_under_bar.trailing_feet_raise) the front feet take the touchdown.
  const jump::Trajectory traj = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/front_jump_under_bar.traj");
  const jump::sim::JumpMetrics m = run(
      taskPastOneObstacle(jump::JumpFamily::kFrontJump, 0.363, {jump::Obstacle::Kind::kAerial, 0.082, 0.282, 0.633}),
      traj);
  EXPECT_TRUE(m.success) << jump::sim::metricsJson(m);
  EXPECT_LT(m.landing_position_error_m, 0.09) << jump::sim::metricsJson(m);
}

TEST_F(SimPlannedJumps, FrontFlipLandsAsPlannedAndThePushLeanSteersItsTakeOff) {
  // Front flip 0.1 m, +2 pi (tests/sim/data/README.md): as planned it lands on target. The refinement's push_lean
  // (every stance hip reference + p, refinement.h) moves the horizontal take-off speed: -0.03 rad pushes it forward.
  const jump::Trajectory plan = jump::readTrajectory(std::string(JUMP_SIM_TEST_DATA) + "/front_flip_0p1.traj");
  jump::JumpTask task = jump::defaultTask(jump::JumpFamily::kFrontFlip);
  task.distance = 0.1;
  const jump::sim::JumpMetrics as_planned = run(task, plan);
  EXPECT_TRUE(as_planned.success) << jump::sim::metricsJson(as_planned);
  jump::sim::RefineParams p;
  p.push_lean = -0.03;
  const jump::sim::JumpMetrics m = run(task, jump::sim::applyRefinement(plan, p));
  EXPECT_GT(m.takeoff_com_vel_W.x(), as_planned.takeoff_com_vel_W.x() + 0.05) << jump::sim::metricsJson(m);
}

}  // namespace
