// The controller plays only robust entries: with certified entries required, an entry whose randomized
// certification lands in fewer than min_success_rate of its rollouts is refused.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "jump_sim/fsm_loop_controller.h"
#include "jump_sim/hop_trajectory.h"
#include "jump_sim/jump_run.h"

namespace {

struct SimFsmRobustGate : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
  jump::sim::HopSpec spec;

  // A one-entry library: the hop, certified nominally, landing in `success_rate` of 20 rollouts.
  jump::TrajectoryLibrary library(double success_rate) const {
    jump::LibraryEntry e;
    e.id = "hop";
    e.task = jump::sim::hopTask(spec);
    e.file = "hop.traj";
    e.feasible = true;
    e.pos_d = e.task.targetPosition(robot);
    e.has_certification = true;
    e.certification.certified = true;
    e.certification.rollouts = 20;
    e.certification.success_rate = success_rate;
    return jump::TrajectoryLibrary::fromEntries({e}, {jump::sim::makeHopTrajectory(robot, spec)});
  }
  jump::sim::JumpMetrics run(const jump::TrajectoryLibrary& lib, double min_success_rate) const {
    auto ctrl = jump::sim::makeFsmController(robot, "", &lib, false, [&](jump::fsm::ControllerConfig* c) {
      c->min_success_rate = min_success_rate;
    });
    jump::sim::MujocoPlant plant(robot, config);
    jump::sim::RunOptions opt;
    opt.max_ready_wait = 1.0;
    return jump::sim::runClosedLoop(plant, *ctrl, jump::sim::hopTask(spec), opt);
  }
};

TEST_F(SimFsmRobustGate, AnEntryBelowMinSuccessRateIsRefusedAndOneAtItIsPlayed) {
  const jump::TrajectoryLibrary lib = library(0.90);
  const jump::sim::JumpMetrics refused = run(lib, 0.95);
  EXPECT_FALSE(refused.jumped);
  EXPECT_NE(refused.failure.find("min_success_rate"), std::string::npos) << refused.failure;
  const jump::sim::JumpMetrics played = run(lib, 0.90);
  EXPECT_TRUE(played.jumped) << played.failure;
}

TEST_F(SimFsmRobustGate, SimJumpNamesTheEntryTheControllerPlays) {
  // selectAsTheController (sim_jump --library's report) applies the controller's gates: the shipped config
  // (min_success_rate 0.95) refuses an entry at 0.90 unless uncertified entries are allowed.
  const jump::TrajectoryLibrary lib = library(0.90);
  jump::Selection s;
  const std::string why = jump::sim::selectAsTheController(robot, "", lib, jump::sim::hopTask(spec), false, &s);
  EXPECT_NE(why.find("min_success_rate"), std::string::npos) << why;
  EXPECT_EQ(jump::sim::selectAsTheController(robot, "", lib, jump::sim::hopTask(spec), true, &s), "");
  ASSERT_NE(s.entry, nullptr);
  EXPECT_EQ(s.entry->id, "hop");
  EXPECT_EQ(jump::sim::selectAsTheController(robot, "", library(0.95), jump::sim::hopTask(spec), false, &s), "");
}

TEST_F(SimFsmRobustGate, TheShippedConfigAsksForNinetyFivePercentAndRefusesARateOutsideZeroOne) {
  const std::string shipped = jump::fsm::defaultControllerConfigPath();
  EXPECT_EQ(jump::fsm::loadControllerConfig(shipped).min_success_rate, 0.95);
  std::ifstream in(shipped);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const size_t at = yaml.find("min_success_rate: 0.95");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 22, "min_success_rate: 1.5");
  const std::string path = ::testing::TempDir() + "/controller_min_rate.yaml";
  std::ofstream(path) << yaml;
  try {
    jump::fsm::loadControllerConfig(path);
    ADD_FAILURE() << "a rate of 1.5 must be refused";
  } catch (const jump::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("min_success_rate"), std::string::npos) << e.what();
  }
  jump::fsm::ControllerConfig c = jump::fsm::loadControllerConfig(shipped);
  c.min_success_rate = -0.1;
  EXPECT_NE(jump::fsm::validateControllerConfig(c).find("min_success_rate"), std::string::npos);
  std::remove(path.c_str());
}

}  // namespace
