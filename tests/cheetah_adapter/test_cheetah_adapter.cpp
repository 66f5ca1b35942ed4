// FSM_State_OptimalJump<float> in a stand-in Cheetah-Software FSM on the test robot: BALANCE_STAND ->
// control_mode K_OPTIMAL_JUMP -> a synthetic 0.2 m front jump -> back in BALANCE_STAND, standing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "FSM_State_OptimalJump.h"
#include "jump/leg_kinematics.h"
#include "jump/rotation.h"
#include "jump/robot_model.h"
#include "jump_fsm/controller_config.h"
#include "jump_fsm/state_estimator.h"
#include "jump_fsm/synthetic_jump.h"
#include "jump_fsm/test_bridge.h"

namespace {

using T = float;  // Cheetah-Software runs its FSM in float

const jump::RobotModel& robot() {
  static const jump::RobotModel m = jump::loadRobotModel(jump::defaultRobotConfigPath());
  return m;
}

jump::fsm::ControllerConfig testConfig() {
  jump::fsm::ControllerConfig c = jump::fsm::loadControllerConfig(jump::fsm::defaultControllerConfigPath());
  c.selector_tolerance = 0.05;  // the synthetic library's 0.1 m steps: the nearest entry
  c.allow_uncertified = true;   // synthetic entries are fixtures, never certified
  return c;
}

// Stand-ins for Cheetah-Software's PASSIVE and BALANCE_STAND: zero commands; joint PD at the stand with the
// weight's feed-forward (the real BalanceStand runs a QP; the jump only needs a still stand to start from).
class StandInPassive : public FSM_State<T> {
 public:
  explicit StandInPassive(ControlFSMData<T>* d) : FSM_State<T>(d, FSM_StateName::PASSIVE, "PASSIVE") {}
  void onEnter() override {}
  void run() override { this->_data->_legController->zeroCommand(); }
  FSM_StateName checkTransition() override {
    return static_cast<int>(this->_data->controlParameters->control_mode) == K_BALANCE_STAND ? FSM_StateName::BALANCE_STAND
                                                                                            : FSM_StateName::PASSIVE;
  }
  TransitionData<T> transition() override {
    this->transitionData.done = true;
    return this->transitionData;
  }
  void onExit() override {}
};

class StandInBalanceStand : public FSM_State<T> {
 public:
  StandInBalanceStand(ControlFSMData<T>* d, const jump::fsm::ControllerConfig& c)
      : FSM_State<T>(d, FSM_StateName::BALANCE_STAND, "BALANCE_STAND"), config_(c), kin_(robot()) {}
  void onEnter() override { ++entered; }
  void run() override {
    const jump::JointVector qs = robot().standJointVector();
    const jump::Vec3 f_on_ground(0, 0, -robot().mass * robot().gravity / 4);  // level trunk
    for (int leg = 0; leg < 4; ++leg) {
      LegControllerCommand<T>& c = this->_data->_legController->commands[leg];
      const LegControllerData<T>& d = this->_data->_legController->datas[leg];
      const jump::Vec3 q(d.q[0], d.q[1], d.q[2]);
      const jump::Vec3 tau = kin_.jacobian(leg, q).transpose() * f_on_ground;
      c.zero();
      for (int j = 0; j < 3; ++j) {
        c.qDes[j] = static_cast<T>(qs[leg * 3 + j]);
        c.tauFeedForward[j] = static_cast<T>(tau[j]);
        c.kpJoint(j, j) = static_cast<T>(config_.stand_gains.kp[j]);
        c.kdJoint(j, j) = static_cast<T>(config_.stand_gains.kd[j]);
      }
    }
  }
  FSM_StateName checkTransition() override {
    switch (static_cast<int>(this->_data->controlParameters->control_mode)) {
      case K_OPTIMAL_JUMP: return FSM_StateName::OPTIMAL_JUMP;
      case K_PASSIVE: return FSM_StateName::PASSIVE;
      default: return FSM_StateName::BALANCE_STAND;
    }
  }
  TransitionData<T> transition() override {
    run();
    this->transitionData.done = true;
    return this->transitionData;
  }
  void onExit() override {}
  int entered = 0;

 private:
  const jump::fsm::ControllerConfig& config_;
  jump::LegKinematics kin_;
};

// Cheetah-Software's robot side and ControlFSM, reduced: RobotRunner fills the leg data and the estimate
// (cheater mode: the test robot's true state), zeroes the commands, runs the FSM (NORMAL / TRANSITIONING as
// ControlFSM::runFSM) and sends the joint commands to the motors.
struct StandInCheetah {
  explicit StandInCheetah(const jump::fsm::ControllerConfig& config, const jump::TrajectoryLibrary* library)
      : legs(quadruped),
        estimator(nullptr, nullptr, legs.datas, &estimate, &params),
        bridge(robot(), bridgeOptions()) {
    params.controller_dt = 0.002;  // 500 Hz, Cheetah-Software's MIT controller
    params.control_mode = K_BALANCE_STAND;
    data._quadruped = &quadruped;
    data._stateEstimator = &estimator;
    data._legController = &legs;
    data._gaitScheduler = nullptr;
    data._desiredStateCommand = nullptr;
    data.controlParameters = &params;
    data.userParameters = &user;
    data.visualizationData = nullptr;
    jump::cheetah::OptimalJumpCore::Options o;
    o.model = &robot();
    o.config = &config;
    o.library = library;
    passive = std::make_unique<StandInPassive>(&data);
    stand = std::make_unique<StandInBalanceStand>(&data, config);
    jump = std::make_unique<FSM_State_OptimalJump<T>>(&data, o);
    states = {{FSM_StateName::PASSIVE, passive.get()},
              {FSM_StateName::BALANCE_STAND, stand.get()},
              {FSM_StateName::OPTIMAL_JUMP, jump.get()}};
    readRobot();
    current = stand.get();
    current->onEnter();
  }

  static jump::fsm::TestBridgeOptions bridgeOptions() {
    jump::fsm::TestBridgeOptions o;
    o.start_lying = false;  // standing at the stand posture
    return o;
  }

  void readRobot() {
    jump::RobotSensors s;
    ASSERT_TRUE(bridge.read(&s));
    for (int leg = 0; leg < 4; ++leg)
      for (int j = 0; j < 3; ++j) {
        legs.datas[leg].q[j] = static_cast<T>(s.q[leg * 3 + j]);
        legs.datas[leg].qd[j] = static_cast<T>(s.qd[leg * 3 + j]);
        legs.datas[leg].tauEstimate[j] = static_cast<T>(s.tau_est[leg * 3 + j]);
      }
    const jump::Mat3 R = s.orientation.toRotationMatrix();  // body -> world
    estimate.orientation = Quat<T>(s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z());
    estimate.rBody = R.transpose().cast<T>();
    estimate.rpy = jump::rpyFromRotation(R).cast<T>();
    estimate.omegaBody = s.gyro_B.cast<T>();
    estimate.omegaWorld = (R * s.gyro_B).cast<T>();
    estimate.position = s.pos_W.cast<T>();
    estimate.vWorld = s.vel_W.cast<T>();
    estimate.vBody = (R.transpose() * s.vel_W).cast<T>();
    estimate.aBody = s.accel_B.cast<T>();
    estimate.aWorld = (R * s.accel_B).cast<T>();
    estimate.contactEstimate.setConstant(0.5f);
  }

  void tick() {
    readRobot();
    legs.zeroCommand();
    if (!transitioning) {
      const FSM_StateName next = current->checkTransition();
      if (next != current->stateName) {
        transitioning = true;
        nextState = states.at(next);
      } else {
        current->run();
      }
    }
    if (transitioning) {
      const TransitionData<T> t = current->transition();
      if (t.done) {
        current->onExit();
        current = nextState;
        current->onEnter();
        transitioning = false;
      }
    }
    jump::JointCommands c;
    for (int leg = 0; leg < 4; ++leg) {
      const LegControllerCommand<T>& cmd = legs.commands[leg];
      // Our state commands joints only (the Cartesian terms of LegController::updateCommand stay zero).
      if (current == jump.get()) {
        EXPECT_EQ(cmd.kpCartesian.norm(), 0.f);
        EXPECT_EQ(cmd.forceFeedForward.norm(), 0.f);
      }
      for (int j = 0; j < 3; ++j) {
        const int i = leg * 3 + j;
        c.q_des[i] = cmd.qDes[j];
        c.qd_des[i] = cmd.qdDes[j];
        c.kp[i] = cmd.kpJoint(j, j);
        c.kd[i] = cmd.kdJoint(j, j);
        c.tau_ff[i] = cmd.tauFeedForward[j];
      }
    }
    bridge.write(c);
    bridge.advance(params.controller_dt);
    if (current == jump.get()) stages.insert(jump->core().stageName());
  }

  void runFor(double seconds) {
    for (long k = 0; k < std::lround(seconds / params.controller_dt); ++k) tick();
  }

  Quadruped<T> quadruped;
  LegController<T> legs;
  StateEstimate<T> estimate;
  RobotControlParameters params;
  MIT_UserParameters user;
  StateEstimatorContainer<T> estimator;
  ControlFSMData<T> data;
  jump::fsm::TestRobotBridge bridge;
  std::unique_ptr<StandInPassive> passive;
  std::unique_ptr<StandInBalanceStand> stand;
  std::unique_ptr<FSM_State_OptimalJump<T>> jump;
  std::map<FSM_StateName, FSM_State<T>*> states;
  FSM_State<T>* current = nullptr;
  FSM_State<T>* nextState = nullptr;
  bool transitioning = false;
  std::set<std::string> stages;
};

TEST(CheetahAdapter, FrontJumpLandsAndStandsInBalanceStand) {
  const jump::fsm::ControllerConfig config = testConfig();
  const jump::TrajectoryLibrary library = jump::fsm::makeSyntheticLibrary(robot());
  StandInCheetah cheetah(config, &library);
  EXPECT_NEAR(cheetah.jump->core().dt(), 0.002, 1e-9);

  cheetah.runFor(1.0);  // still in the stand
  ASSERT_EQ(cheetah.current->stateName, FSM_StateName::BALANCE_STAND);
  const double x0 = cheetah.bridge.bodyPositionW().x();

  cheetah.user.jump_family = 0;  // jump::JumpFamily::kFrontJump
  cheetah.user.jump_distance = 0.2;
  cheetah.params.control_mode = K_OPTIMAL_JUMP;
  bool entered = false, left = false;
  double airborne_max_z = 0, t = 0;
  for (; t < 4.0 && !left; t += cheetah.params.controller_dt) {
    cheetah.tick();
    if (cheetah.current == cheetah.jump.get()) entered = true;
    if (entered && cheetah.bridge.feetInContact() == 0)
      airborne_max_z = std::max(airborne_max_z, cheetah.bridge.bodyPositionW().z());
    left = entered && cheetah.current != cheetah.jump.get() && !cheetah.transitioning;
  }
  ASSERT_TRUE(entered);
  ASSERT_TRUE(left) << "still in OPTIMAL_JUMP after 4 s, stage " << cheetah.jump->core().stageName();
  EXPECT_EQ(cheetah.jump->core().status(), jump::cheetah::AdapterStatus::kCompleted)
      << jump::cheetah::adapterStatusName(cheetah.jump->core().status()) << ": " << cheetah.jump->core().message();
  EXPECT_EQ(cheetah.current->stateName, FSM_StateName::BALANCE_STAND);
  EXPECT_EQ(static_cast<int>(cheetah.params.control_mode), K_BALANCE_STAND);  // no second jump from the stand
  EXPECT_STREQ(cheetah.jump->core().selectedEntry(), "synthetic_front_20");
  for (const char* stage : {"blend", "stance", "flight", "landing", "settle"}) EXPECT_TRUE(cheetah.stages.count(stage)) << stage;
  EXPECT_GT(airborne_max_z, 0.0);

  // Stands after the landing: four feet down, trunk off the floor at the stand height, ahead (the synthetic
  // hop lands short of its 0.2 m on the crude test robot, as in tests/fsm/test_jump_e2e.cpp).
  cheetah.runFor(0.5);
  EXPECT_EQ(cheetah.current->stateName, FSM_StateName::BALANCE_STAND);
  EXPECT_EQ(cheetah.bridge.feetInContact(), 4);
  EXPECT_FALSE(cheetah.bridge.trunkTouching());
  EXPECT_NEAR(cheetah.bridge.bodyPositionW().z(), robot().standHeight(), 0.05);
  EXPECT_GT(cheetah.bridge.bodyPositionW().x() - x0, 0.08);
  EXPECT_LT(cheetah.bridge.bodyPositionW().x() - x0, 0.3);
  EXPECT_LT(cheetah.bridge.bodyVelocityW().norm(), 0.1);
  std::printf("OPTIMAL_JUMP for %.3f s, apex %.3f m, moved %.3f m, CoM z %.3f m (stand %.3f m)\n", t, airborne_max_z,
              cheetah.bridge.bodyPositionW().x() - x0, cheetah.bridge.bodyPositionW().z(), robot().standHeight());
}

TEST(CheetahAdapter, TaskOutOfRangeIsRefusedAndTheStandHeld) {
  const jump::fsm::ControllerConfig config = testConfig();
  const jump::TrajectoryLibrary library = jump::fsm::makeSyntheticLibrary(robot());
  StandInCheetah cheetah(config, &library);
  cheetah.runFor(0.5);
  cheetah.user.jump_family = 0;
  cheetah.user.jump_distance = 50.0;  // beyond max_command_distance
  cheetah.params.control_mode = K_OPTIMAL_JUMP;
  cheetah.runFor(0.1);
  EXPECT_EQ(cheetah.jump->core().status(), jump::cheetah::AdapterStatus::kRefused);
  EXPECT_NE(std::string(cheetah.jump->core().message()).find("distance"), std::string::npos)
      << cheetah.jump->core().message();
  EXPECT_EQ(cheetah.current->stateName, FSM_StateName::BALANCE_STAND);
  EXPECT_EQ(static_cast<int>(cheetah.params.control_mode), K_BALANCE_STAND);
  EXPECT_EQ(cheetah.stand->entered, 2);  // back once, not bouncing between the two states
  cheetah.runFor(0.5);
  EXPECT_EQ(cheetah.bridge.feetInContact(), 4);
  EXPECT_FALSE(cheetah.bridge.trunkTouching());
}

TEST(CheetahAdapter, PassiveDuringTheJumpLeavesAtOnce) {
  const jump::fsm::ControllerConfig config = testConfig();
  const jump::TrajectoryLibrary library = jump::fsm::makeSyntheticLibrary(robot());
  StandInCheetah cheetah(config, &library);
  cheetah.runFor(1.0);
  cheetah.user.jump_family = 0;
  cheetah.user.jump_distance = 0.2;
  cheetah.params.control_mode = K_OPTIMAL_JUMP;
  cheetah.runFor(0.3);  // blend / push
  ASSERT_EQ(cheetah.current->stateName, FSM_StateName::OPTIMAL_JUMP);
  cheetah.params.control_mode = K_BALANCE_STAND;  // ignored mid-jump
  cheetah.tick();
  EXPECT_EQ(cheetah.current->stateName, FSM_StateName::OPTIMAL_JUMP);
  cheetah.params.control_mode = K_PASSIVE;  // the e-stop
  cheetah.tick();
  EXPECT_EQ(cheetah.current->stateName, FSM_StateName::PASSIVE);
}

}  // namespace
