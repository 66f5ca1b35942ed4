// Certification writes every run entry's closed-loop result into the index, atomically, and never drops
// entries it could not read.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "jump_sim/certification.h"
#include "jump_sim/hop_trajectory.h"
#include "jump_sim/playback_controller.h"

namespace {

namespace fs = std::filesystem;

struct SimCertification : ::testing::Test {
  jump::RobotModel robot = jump::loadRobotModel(jump::defaultRobotConfigPath());
  jump::sim::SimConfig config = jump::sim::loadSimConfig(jump::sim::defaultSimConfigPath());
  std::string dir;

  void SetUp() override {
    dir = ::testing::TempDir() + "/sim_cert_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
  }

  jump::LibraryEntry entry(const std::string& id, const jump::JumpTask& task, bool feasible) {
    jump::LibraryEntry e;
    e.id = id;
    e.task = task;
    e.file = id + ".traj";
    e.feasible = feasible;
    e.pos_d = task.targetPosition(robot);
    e.rpy_d = task.targetRpy();
    return e;
  }

  jump::sim::ControllerFactory playback() const {
    return [this](const jump::JumpTask&, const jump::Trajectory& traj) {
      return jump::sim::makePlaybackController(robot, jump::sim::PlaybackConfig{}, &traj);
    };
  }
};

TEST_F(SimCertification, PassingAndFailingEntriesAreRecordedInTheIndex) {
  jump::sim::HopSpec spec;
  spec.distance = 0.12;
  const jump::Trajectory hop = jump::sim::makeHopTrajectory(robot, spec);
  jump::LibraryIndex index;
  index.robot = robot.name;
  index.entries.push_back(entry("hop_ok", jump::sim::hopTask(spec), true));
  jump::JumpTask far = jump::sim::hopTask(spec);
  far.distance = 0.7;  // the same hop cannot reach it
  index.entries.push_back(entry("hop_short", far, true));
  index.entries.push_back(entry("infeasible", far, false));
  jump::writeTrajectory(dir + "/hop_ok.traj", hop);
  jump::writeTrajectory(dir + "/hop_short.traj", hop);
  jump::writeTrajectory(dir + "/infeasible.traj", hop);
  jump::writeLibraryIndex(dir + "/index.yaml", index);

  jump::sim::CertifyOptions opt;
  opt.jobs = 2;
  const jump::sim::CertifySummary s = jump::sim::certifyLibrary(dir, robot, config, playback(), opt);
  EXPECT_EQ(s.entries, 3);
  EXPECT_EQ(s.ran, 2);
  EXPECT_EQ(s.passed, 1);
  EXPECT_TRUE(s.index_written);

  jump::IndexLoadReport report;
  const jump::LibraryIndex back = jump::readLibraryIndex(dir + "/index.yaml", &report, dir);
  ASSERT_TRUE(report.errors.empty());
  ASSERT_EQ(back.entries.size(), 3u);
  for (const auto& e : back.entries) {
    if (e.id == "hop_ok") {
      ASSERT_TRUE(e.has_certification);
      EXPECT_TRUE(e.certification.certified);
      EXPECT_TRUE(e.certification.stood_after);
      EXPECT_LT(e.certification.landing_position_error_m, 0.1);
      EXPECT_GT(e.certification.peak_torque_nm, 0.0);
    } else if (e.id == "hop_short") {
      ASSERT_TRUE(e.has_certification);
      EXPECT_FALSE(e.certification.certified);
      EXPECT_GT(e.certification.landing_position_error_m, 0.3);
    } else {
      EXPECT_FALSE(e.has_certification);  // infeasible: not run
    }
  }
}

TEST_F(SimCertification, ACertificateDoesNotOutliveAFileThatNoLongerReads) {
  jump::sim::HopSpec spec;
  spec.distance = 0.12;
  jump::LibraryIndex index;
  index.robot = robot.name;
  index.entries.push_back(entry("hop_ok", jump::sim::hopTask(spec), true));
  index.entries.push_back(entry("stale", jump::sim::hopTask(spec), true));
  index.entries[1].has_certification = true;  // certified once, then its file was damaged
  index.entries[1].certification.certified = true;
  jump::writeTrajectory(dir + "/hop_ok.traj", jump::sim::makeHopTrajectory(robot, spec));
  std::ofstream(dir + "/stale.traj") << "not a trajectory any more";
  jump::writeLibraryIndex(dir + "/index.yaml", index);
  const jump::sim::CertifySummary s =
      jump::sim::certifyLibrary(dir, robot, config, playback(), jump::sim::CertifyOptions{});
  EXPECT_EQ(s.ran, 1);
  ASSERT_TRUE(s.index_written);
  jump::IndexLoadReport report;
  const jump::LibraryIndex back = jump::readLibraryIndex(dir + "/index.yaml", &report, dir);
  ASSERT_EQ(back.entries.size(), 2u);
  EXPECT_TRUE(back.entries[0].has_certification && back.entries[0].certification.certified);
  EXPECT_FALSE(back.entries[1].has_certification) << "the old certificate survived an unreadable file";
}

TEST_F(SimCertification, AnIndexWithRefusedEntriesIsNotRewritten) {
  jump::sim::HopSpec spec;
  const jump::Trajectory hop = jump::sim::makeHopTrajectory(robot, spec);
  jump::LibraryIndex index;
  index.robot = robot.name;
  index.entries.push_back(entry("hop", jump::sim::hopTask(spec), true));
  index.entries.push_back(entry("missing_file", jump::sim::hopTask(spec), true));
  jump::writeTrajectory(dir + "/hop.traj", hop);
  jump::writeLibraryIndex(dir + "/index.yaml", index);
  std::ifstream in(dir + "/index.yaml");
  const std::string before((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  const jump::sim::CertifySummary s =
      jump::sim::certifyLibrary(dir, robot, config, playback(), jump::sim::CertifyOptions{});
  EXPECT_EQ(s.ran, 1);
  EXPECT_FALSE(s.index_written);
  EXPECT_FALSE(s.problems.empty());
  std::ifstream again(dir + "/index.yaml");
  const std::string after((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>());
  EXPECT_EQ(before, after);
}

// The task flags are tested with the other command-line helpers in tests/cli/test_cli.cpp.

}  // namespace
