// Trajectory file: round trip, interpolation, and every corruption refused with a named problem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <unistd.h>

#include "jump/trajectory.h"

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
