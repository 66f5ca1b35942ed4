// Trajectory file: round trip, interpolation, and every corruption refused with a named problem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "jump/interpolation.h"
#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump/trajectory_library.h"
#include "jump/trajectory_plausibility.h"

namespace jump {
namespace {

Trajectory makeTrajectory(int n = 50) {
  Trajectory t;
  t.info.frame_rate_hz = 200;
  t.info.takeoff_time = 0.1;
  t.info.touchdown_time = 0.2;
  for (int i = 0; i < n; ++i) {
    TrajectoryFrame f;
    f.t = i / 200.0;
    f.phase = i < 10 ? JumpPhase::kFourFeet : (i < 20 ? JumpPhase::kTwoFeet : JumpPhase::kFlight);
    f.contact = {1, 1, static_cast<uint8_t>(i < 20), static_cast<uint8_t>(i < 20)};
    f.body_pos_W = Vec3(0.01 * i, 0, 0.3 + 0.001 * i);
    f.body_rpy = Vec3(0, -0.05 * i, 0);
    f.body_vel_W = Vec3(1, 0, 0.2);
    f.body_omega_W = Vec3(0, -10, 0);
    for (int j = 0; j < kNumJoints; ++j) {
      f.q[j] = 0.1 * j + 0.001 * i;
      f.qd[j] = -0.2 * j;
      f.tau_ff[j] = std::sin(i + j);
    }
    for (int l = 0; l < kNumLegs; ++l) f.foot_force_W[l] = Vec3(l, 2 * l, 30 + i);
    t.frames.push_back(f);
  }
  return t;
}

std::string writeBytes(const std::string& name, const std::vector<uint8_t>& b) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), b.size());
  return path;
}

void expectRefused(const std::vector<uint8_t>& bytes, const std::string& needle) {
  try {
    decodeTrajectory(bytes, "test.traj");
    FAIL() << "accepted a bad file, expected: " << needle;
  } catch (const TrajectoryFileError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(TrajectoryFile, RoundTripIsExact) {
  const Trajectory t = makeTrajectory();
  const std::string path = ::testing::TempDir() + "/rt.traj";
  writeTrajectory(path, t);
  const Trajectory r = readTrajectory(path);
  ASSERT_EQ(r.frames.size(), t.frames.size());
  EXPECT_EQ(r.info.touchdown_time, 0.2);
  EXPECT_EQ(r.info.takeoff_time, 0.1);
  for (size_t i = 0; i < t.frames.size(); ++i) {
    EXPECT_EQ(r.frames[i].t, t.frames[i].t);
    EXPECT_EQ(r.frames[i].phase, t.frames[i].phase);
    EXPECT_EQ(r.frames[i].contact, t.frames[i].contact);
    EXPECT_EQ(r.frames[i].body_rpy, t.frames[i].body_rpy);
    EXPECT_EQ(r.frames[i].q, t.frames[i].q);
    EXPECT_EQ(r.frames[i].tau_ff, t.frames[i].tau_ff);
    EXPECT_EQ(r.frames[i].foot_force_W[3], t.frames[i].foot_force_W[3]);
  }
}

TEST(TrajectoryFile, SampleInterpolatesLinearlyAndClampsAtTheEnds) {
  const Trajectory t = makeTrajectory();
  const TrajectoryFrame f = t.sample(2.5 / 200.0);
  EXPECT_NEAR(f.q[3], 0.3 + 0.0025, 1e-12);
  EXPECT_NEAR(f.body_pos_W.x(), 0.025, 1e-12);
  EXPECT_NEAR(f.tau_ff[0], 0.5 * (std::sin(2) + std::sin(3)), 1e-12);
  EXPECT_EQ(t.sample(-1).q, t.frames.front().q);
  EXPECT_EQ(t.sample(99).q, t.frames.back().q);
  EXPECT_EQ(t.sample(19.5 / 200).phase, JumpPhase::kTwoFeet);
}

// Found by fuzz_trajectory (UBSan: NaN converted to an index in uniformBracket).
TEST(TrajectoryFile, SampleAtNotANumberIsTheFirstFrame) {
  const Trajectory t = makeTrajectory();
  EXPECT_EQ(t.sample(std::nan("")).q, t.frames.front().q);
  EXPECT_EQ(t.sample(std::nan("")).t, t.frames.front().t);
  Trajectory two = makeTrajectory(2);
  EXPECT_EQ(two.sample(std::nan("")).q, two.frames.front().q);
  int i = -1;
  double s = -1;
  uniformBracket(0.0, 0.0, std::nan(""), 10, &i, &s);
  EXPECT_EQ(i, 0);
  EXPECT_EQ(s, 0.0);
}

TEST(TrajectoryFile, TruncatedFileIsRefused) {
  std::vector<uint8_t> b = encodeTrajectory(makeTrajectory());
  b.resize(b.size() - 100);
  expectRefused(b, "truncated");
  b.resize(20);
  expectRefused(b, "truncated in header");
}

TEST(TrajectoryFile, BadChecksumIsRefused) {
  std::vector<uint8_t> b = encodeTrajectory(makeTrajectory());
  b[b.size() - 3] ^= 0x40;
  expectRefused(b, "checksum");
}

TEST(TrajectoryFile, WrongVersionAndMagicAreRefused) {
  std::vector<uint8_t> b = encodeTrajectory(makeTrajectory());
  std::vector<uint8_t> v = b;
  v[8] = 7;
  expectRefused(v, "unsupported format version 7");
  v = b;
  v[0] = 'X';
  expectRefused(v, "bad magic");
}

TEST(TrajectoryFile, NanValueIsRefusedNamingFrameAndColumn) {
  Trajectory t = makeTrajectory();
  t.frames[7].q[4] = std::nan("");
  expectRefused(encodeTrajectory(t), "frame 7 column 'q_FL_hip' is not finite");
}

TEST(TrajectoryFile, HeaderTimesOutsideTheFramesAreRefused) {
  // A take-off after the last frame would keep the jump state in its stance stage for ever.
  Trajectory t = makeTrajectory();
  t.info.takeoff_time = 99;
  expectRefused(encodeTrajectory(t), "must satisfy first frame <= take-off < touchdown <= last frame + one period");
  // A refined trajectory (sim_jump --refine) ends on the grid, its touchdown up to one period after its last frame.
  t = makeTrajectory(40);  // last frame 0.195 s
  t.info.touchdown_time = 0.195 + 0.7 / 200.0;
  EXPECT_NO_THROW(decodeTrajectory(encodeTrajectory(t), "refined.traj"));
  t.info.touchdown_time = 0.195 + 1.5 / 200.0;
  expectRefused(encodeTrajectory(t), "take-off");
  t = makeTrajectory();
  t.info.touchdown_time = 0.05;  // before the take-off
  expectRefused(encodeTrajectory(t), "take-off");
  t = makeTrajectory();
  t.info.touchdown_time = std::nan("");
  expectRefused(encodeTrajectory(t), "take-off");
}

TEST(TrajectoryFile, FramesOffTheHeaderGridAreRefused) {
  // 200 Hz frames under a 400 Hz header would play twice as fast: sample() indexes frames as t0 + i / rate.
  Trajectory t = makeTrajectory();
  t.info.frame_rate_hz = 400;
  expectRefused(encodeTrajectory(t), "off the 400.000000 Hz grid");
  t = makeTrajectory();
  t.frames.back().t += 0.01;  // the last frame may be off the grid, but within one period of the one before
  expectRefused(encodeTrajectory(t), "more than one frame period");
}

TEST(TrajectoryFile, SampleReachesAnOffGridLastFrame) {
  // The planner's last frame is the touchdown T3, between two grid points: sample(T3) must be that frame.
  Trajectory t = makeTrajectory();
  t.frames.back().t = 48.4 / 200.0;  // 0.4 of a period after frame 48
  t.info.touchdown_time = t.frames.back().t;
  const Trajectory r = decodeTrajectory(encodeTrajectory(t), "off-grid.traj");
  EXPECT_EQ(r.sample(r.frames.back().t).q, r.frames.back().q);
  const TrajectoryFrame mid = r.sample(48.2 / 200.0);  // half-way through the short last interval
  EXPECT_NEAR(mid.q[5], 0.5 * (r.frames[48].q[5] + r.frames[49].q[5]), 1e-12);
}

TEST(TrajectoryFile, NonRegularAndHugeFilesAreRefusedBeforeReading) {
  try {
    readTrajectory("/dev/zero");  // would never end
    FAIL() << "read /dev/zero";
  } catch (const TrajectoryFileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  const std::string huge = ::testing::TempDir() + "/huge.traj";
  {
    std::ofstream out(huge, std::ios::binary);
    out.seekp((64 << 20) + 1);
    out.put('x');
  }
  try {
    readTrajectory(huge);
    FAIL() << "read a 64 MiB file";
  } catch (const TrajectoryFileError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond any trajectory"), std::string::npos) << e.what();
  }
  std::remove(huge.c_str());
}

TEST(TrajectoryFile, MissingFileIsAClearError) {
  EXPECT_THROW(readTrajectory("/nonexistent/x.traj"), TrajectoryFileError);
}

TEST(TrajectoryFile, WriteIsAtomicAndLeavesNoTemporaryBehind) {
  const std::string path = writeBytes("atomic.traj", {1, 2, 3});
  writeTrajectory(path, makeTrajectory());
  EXPECT_NO_THROW(readTrajectory(path));
  std::ifstream tmp(path + ".tmp." + std::to_string(::getpid()));
  EXPECT_FALSE(tmp.good());
}

}  // namespace
}  // namespace jump

// ---- Plausibility at load (checkTrajectoryPlausible, TrajectoryLibrary::load with a model) ----
namespace jump {
namespace plausibility {

const RobotModel& model() {
  static const RobotModel m = loadRobotModel(defaultRobotConfigPath());
  return m;
}
std::string plannedDir() { return jump::configDir() + "/../tests/sim/data"; }
Trajectory planned(const std::string& name = "front_jump_0p4") {
  return readTrajectory(plannedDir() + "/" + name + ".traj");
}
// `t` refused, the reason naming every needle (frame, column, limit).
void expectImplausible(const Trajectory& t, const std::vector<std::string>& needles) {
  std::string why;
  EXPECT_FALSE(checkTrajectoryPlausible(t, model(), &why));
  for (const auto& n : needles) EXPECT_NE(why.find(n), std::string::npos) << "'" << n << "' not in: " << why;
}

TEST(TrajectoryPlausibility, EveryStoredPlannerTrajectoryPasses) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(plannedDir())) {
    if (e.path().extension() != ".traj") continue;
    std::string why = "unset";
    EXPECT_TRUE(checkTrajectoryPlausible(readTrajectory(e.path().string()), model(), &why)) << e.path() << ": " << why;
    EXPECT_TRUE(why.empty());
    ++n;
  }
  EXPECT_GE(n, 10);
}

TEST(TrajectoryPlausibility, JointAnglesBeyondTheLimitsAreRefused) {
  Trajectory t = planned();
  t.frames[7].q[2] = 2.75 + 0.2;  // FR knee, 0.2 rad past joint_position_max
  expectImplausible(t, {"frame 7", "'q_FR_knee'", "joint limits"});
  t = planned();
  t.frames[3].q[6] = -1.4e34;  // the mutated file
  expectImplausible(t, {"frame 3", "'q_RR_abad'", "-1.4e+34"});
  // Ab/ad limits mirror for right legs: +0.85 is inside for a left leg's and outside a right leg's mirrored range.
  t = planned();
  t.frames[0].q[3] = 0.85;  // FL abad: 0.8 + margin 0.1 allows it
  std::string why;
  EXPECT_TRUE(checkTrajectoryPlausible(t, model(), &why)) << why;
}

TEST(TrajectoryPlausibility, SpeedsTorquesAndForcesBeyondTheRobotAreRefused) {
  Trajectory t = planned();
  t.frames[10].qd[1] = 61.0;  // FR hip, 1.5 x 40 rad/s = 60
  expectImplausible(t, {"frame 10", "'qd_FR_hip'", "joint_speed_max"});
  t = planned();
  t.frames[12].tau_ff[11] = -1.6e211;
  expectImplausible(t, {"frame 12", "'tau_ff_RL_knee'", "joint_torque_max (36 Nm)"});
  t = planned();
  t.frames[12].tau_ff[0] = 36.5;
  expectImplausible(t, {"'tau_ff_FR_abad'"});
  t = planned();
  t.frames[5].foot_force_W[2] = Vec3(0, 0, 1.8e91);
  expectImplausible(t, {"frame 5", "'f_W_RR_z'", "weight"});
  t = planned();
  t.frames[5].foot_force_W[1] = Vec3(0, 0, -20);  // pulling the ground
  expectImplausible(t, {"'f_W_FL_z'", "cannot pull"});
  t = planned();
  const int flight = static_cast<int>(t.frames.size()) - 5;
  ASSERT_EQ(t.frames[flight].contact[0], 0);
  t.frames[flight].foot_force_W[0] = Vec3(0, 0, 50);  // force on a foot in the air
  expectImplausible(t, {"'f_W_FR_z'", "off the ground"});
}

TEST(TrajectoryPlausibility, ImpossibleBodyStatesAreRefused) {
  Trajectory t = planned();
  t.frames[20].body_pos_W.z() = -0.1;
  expectImplausible(t, {"frame 20", "'pos_W_z'", "height"});
  t = planned();
  for (auto& f : t.frames) f.body_pos_W.x() += 6.0;  // consistent with the velocities, but 6 m away
  expectImplausible(t, {"frame 0", "'pos_W_x'"});
  t = planned();
  t.frames[4].body_rpy.y() = 9.0;
  expectImplausible(t, {"'rpy_y'"});
  t = planned();
  t.frames[4].body_vel_W = Vec3(30, 0, 0);
  expectImplausible(t, {"'vel_W_x'", "speed"});
  t = planned();
  t.frames[4].body_omega_W = Vec3(0, -80, 0);
  expectImplausible(t, {"'omega_W_y'", "angular speed"});
  t = planned();
  t.frames[30].body_pos_W.x() += 0.05;  // a 5 cm jump in one frame: 10 m/s against the recorded ~1 m/s
  expectImplausible(t, {"frame 30", "'pos_W_x'", "velocities average"});
  t = planned();
  t.info.frame_rate_hz = 5;
  expectImplausible(t, {"frame rate"});
}

// A hostile file with a valid checksum: the reader accepts it, the plausibility check and the library load
// with a model refuse it, naming the entry, the frame and the column.
TEST(TrajectoryPlausibility, ChecksumValidHostileFileIsRefusedByTheLibraryLoad) {
  const std::string dir = ::testing::TempDir() + "/plausibility_library";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(jump::configDir() + "/../tests/can/data/flip_library/index.yaml",
                             dir + "/index.yaml");
  std::filesystem::copy_file(plannedDir() + "/window_30cm.traj", dir + "/window_30cm.traj");
  Trajectory hostile = planned("back_flip");
  hostile.frames[40].tau_ff[4] = -1.6e211;
  writeTrajectory(dir + "/back_flip.traj", hostile);
  EXPECT_NO_THROW(readTrajectory(dir + "/back_flip.traj"));  // the CRC is valid

  IndexLoadReport report;
  const TrajectoryLibrary lib = TrajectoryLibrary::load(dir, model(), &report);
  ASSERT_EQ(lib.size(), 1u);
  EXPECT_EQ(lib.entries()[0].id, "window_30cm");
  ASSERT_EQ(report.errors.size(), 1u);
  for (const char* n : {"entry 'back_flip'", "frame 40", "'tau_ff_FL_hip'", "-1.6e+211"})
    EXPECT_NE(report.errors[0].find(n), std::string::npos) << report.errors[0];
  // Without a model (tools that only read files) it loads: the reader stays usable without a robot.
  IndexLoadReport lenient;
  EXPECT_EQ(TrajectoryLibrary::load(dir, &lenient).size(), 2u);
  EXPECT_TRUE(lenient.errors.empty());
}

}  // namespace plausibility
}  // namespace jump
