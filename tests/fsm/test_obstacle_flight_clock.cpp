// The jump_over_obstacle profile's flight_clock_from_measured_fall and untuck_from_plan, and
// flight_clock_from_leg_odometry_only, on the test back end, without MuJoCo. The plan is the synthetic hop with
// its flight told 1.5 x longer than the physics flies it (the window's take-off error, exaggerated), the legs
// swinging from take-off to the stand over the whole planned flight. The flight reference must reach the plan's
// touchdown posture when the body really lands (measured fall; also from leg odometry alone); on the planned
// clock it is still mid-swing there, and touchdown detection waits for the planned touchdown. Measured on the
// window plan: contact at 0.684 s (planned 0.822 s), command 0.001 rad from the touchdown joints, detected 4 ms
// later; odometry alone the same; planned clock: 0.232 rad off at contact, detected 162 ms late.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "fsm_test_support.h"
#include "jump/interpolation.h"

namespace jump::fsm {
namespace {
using namespace jump::fsm::testing;

constexpr double kStretch = 1.5;

// The synthetic hop resampled at its frame rate with the flight (take-off .. touchdown) kStretch x longer; flight
// joints ramp linearly from the take-off posture to the stand over the planned flight.
Trajectory stretchedHop() {
  SyntheticHopOptions o;
  o.forward_distance = 0.2;
  const Trajectory hop = makeSyntheticHop(robot(), o);
  const double to = hop.info.takeoff_time, td = hop.info.touchdown_time;
  const double td_new = to + kStretch * (td - to), end_new = hop.frames.back().t + (td_new - td);
  const TrajectoryFrame at_takeoff = hop.sample(to);
  const JointVector q_stand = robot().standJointVector();
  Trajectory out;
  out.info = hop.info;
  out.info.touchdown_time = td_new;
  const double dt = 1.0 / hop.info.frame_rate_hz;
  for (int k = 0; hop.frames.front().t + k * dt <= end_new + 1e-9; ++k) {
    const double t_new = hop.frames.front().t + k * dt;
    const double t_old = t_new <= to ? t_new : t_new <= td_new ? to + (t_new - to) / kStretch : t_new - (td_new - td);
    TrajectoryFrame f = hop.sample(t_old);
    f.t = t_new;
    if (t_new > to && t_new <= td_new) {
      const double u = (t_new - to) / (td_new - to);
      for (int i = 0; i < kNumJoints; ++i) {
        f.q[i] = lerp(at_takeoff.q[i], q_stand[i], u);
        f.qd[i] = (q_stand[i] - at_takeoff.q[i]) / (td_new - to);
      }
      f.body_vel_W /= kStretch;
    }
    out.frames.push_back(f);
  }
  return out;
}

JumpTask frontJumpOverStep() {
  JumpTask t = frontJump(0.2);
  t.num_obstacles = 1;
  t.obstacles[0].kind = Obstacle::Kind::kGround;
  t.obstacles[0].start = 0.05;  // a 2 cm step under the flight (the test floor itself stays flat)
  t.obstacles[0].end = 0.10;
  t.obstacles[0].height = 0.02;
  return t;
}

struct Landing {
  bool landed = false;          // feet on the floor again after flying
  double max_joint_gap = -1;    // rad, |command - plan's touchdown joints| at that tick
  double detection_delay = -1;  // s, controller's detected touchdown after the real one
  JumpStatus final_status;
};

Landing jumpOnce(const std::function<void(ControllerConfig*)>& edit) {
  const Trajectory plan = stretchedHop();
  const JumpTask task = frontJumpOverStep();
  LibraryEntry e;
  e.id = "stretched_front_over_step";
  e.task = task;
  e.file = e.id + ".traj";
  e.feasible = true;
  e.pos_d = task.targetPosition(robot());
  e.optimal_3phase_time = Vec3(plan.info.takeoff_time, 0.0, plan.info.touchdown_time - plan.info.takeoff_time);
  const TrajectoryLibrary library = TrajectoryLibrary::fromEntries({e}, {plan});
  EXPECT_EQ(classifyTask(task), TaskClass::kJumpOverObstacle);
  ControllerConfig cfg = defaultConfig();
  TaskProfile& profile = cfg.profile(TaskClass::kJumpOverObstacle);
  profile.flight_clock_from_measured_fall = true;
  profile.untuck_from_plan = true;
  profile.use_plan_flight = true;
  edit(&cfg);
  TestRobotBridge bridge(robot());
  JumpController ctrl(robot(), cfg, &library);
  Landing r;
  EXPECT_TRUE(standUp(bridge, ctrl)) << ctrl.status().last_refusal;
  std::string why;
  EXPECT_TRUE(ctrl.requestJump(task, 1, &why)) << why;
  const TrajectoryFrame td = plan.sample(plan.info.touchdown_time);
  const double dt = ctrl.dt();
  bool flew = false;
  double t_jump = -1, t_land = -1;
  for (double t = 0; t < 2.5; t += dt) {
    runControlLoop(bridge, ctrl, dt, 1);
    const JumpStatus st = ctrl.status();
    if (st.state == FsmStateName::kJump && t_jump < 0) t_jump = t - dt;  // the jump clock starts at its first tick
    if (bridge.feetInContact() == 0) flew = true;
    if (flew && !r.landed && bridge.feetInContact() > 0) {
      r.landed = true;
      t_land = t - t_jump;
      r.max_joint_gap = 0;
      for (int i = 0; i < kNumJoints; ++i)
        r.max_joint_gap = std::max(r.max_joint_gap, std::abs(bridge.lastCommands().q_des[i] - td.q[i]));
    }
  }
  r.final_status = ctrl.status();
  if (r.landed && r.final_status.touchdown_detected) r.detection_delay = r.final_status.touchdown_time - t_land;
  std::printf("real touchdown %.3f s (planned %.3f), detected %.3f s, joint gap at contact %.3f rad, final %s\n", t_land,
              r.final_status.planned_touchdown_time, r.final_status.touchdown_time, r.max_joint_gap,
              fsmStateName(r.final_status.state));
  return r;
}

TEST(ObstacleFlightClock, TheFlightReferenceReachesTheTouchdownPostureWhenTheBodyLands) {
  const Landing r = jumpOnce([](ControllerConfig*) {});
  ASSERT_TRUE(r.landed);
  EXPECT_LT(r.max_joint_gap, 0.03) << "the plan's unfold did not follow the measured fall";
  EXPECT_TRUE(r.final_status.touchdown_detected);
  EXPECT_LT(std::abs(r.detection_delay), 0.03);
  EXPECT_EQ(r.final_status.state, FsmStateName::kBalanceStand) << r.final_status.fault;
}

TEST(ObstacleFlightClock, LegOdometryAloneGivesTheSameClock) {
  const Landing r = jumpOnce([](ControllerConfig* c) { c->flight_clock_from_leg_odometry_only = true; });
  ASSERT_TRUE(r.landed);
  EXPECT_LT(r.max_joint_gap, 0.03);
  EXPECT_LT(std::abs(r.detection_delay), 0.03);
  EXPECT_EQ(r.final_status.state, FsmStateName::kBalanceStand) << r.final_status.fault;
}

TEST(ObstacleFlightClock, OnThePlannedClockTheLegsAreMidSwingAtContactAndDetectionWaits) {
  const Landing r = jumpOnce([](ControllerConfig* c) {
    c->profile(TaskClass::kJumpOverObstacle).flight_clock_from_measured_fall = false;
  });
  ASSERT_TRUE(r.landed);
  EXPECT_GT(r.max_joint_gap, 0.08) << "the scenario does not separate the clocks";
  EXPECT_GT(r.detection_delay, 0.05);
}

}  // namespace
}  // namespace jump::fsm
