// The trajectory reader (decodeTrajectory) and the plausibility check the library load applies after it.
// Random mutations almost never keep the CRC-32 valid, so unless the first byte's low bit is set the harness
// recomputes the stored checksum of the rest before decoding: the fuzzer reaches the frame checks (finiteness,
// phases, the time grid) and the plausibility check, as a hostile file with a valid checksum would.
// Decoded trajectories must survive re-encoding and sampling anywhere.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "jump/crc32.h"
#include "jump/robot_model.h"
#include "jump/trajectory.h"
#include "jump/trajectory_plausibility.h"

namespace {
// Offsets of the version-1 header (jump/trajectory.h).
constexpr size_t kLayoutBytesAt = 48, kLayoutAt = 52;

void fixCrc(std::vector<uint8_t>* b) {
  if (b->size() < kLayoutAt) return;
  uint32_t layout_bytes;
  std::memcpy(&layout_bytes, b->data() + kLayoutBytesAt, 4);
  if (layout_bytes > b->size() || kLayoutAt + layout_bytes + 4 > b->size()) return;
  const size_t crc_at = kLayoutAt + layout_bytes;
  std::memset(b->data() + crc_at, 0, 4);
  const uint32_t crc = jump::crc32(b->data(), b->size());
  std::memcpy(b->data() + crc_at, &crc, 4);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const jump::RobotModel model = jump::loadRobotModel(jump::defaultRobotConfigPath());
  if (size == 0) return 0;
  const bool keep_crc = data[0] & 1;
  std::vector<uint8_t> bytes(data + 1, data + size);
  if (!keep_crc) fixCrc(&bytes);
  jump::Trajectory t;
  try {
    t = jump::decodeTrajectory(bytes, "fuzz");
  } catch (const jump::TrajectoryFileError&) {
    return 0;
  }
  std::string why;
  (void)jump::checkTrajectoryPlausible(t, model, &why);
  // Round trip: what the reader accepted, the writer writes and the reader reads back unchanged.
  const std::vector<uint8_t> again = jump::encodeTrajectory(t);
  const jump::Trajectory u = jump::decodeTrajectory(again, "fuzz round trip");
  if (u.frames.size() != t.frames.size() || again != jump::encodeTrajectory(u)) std::abort();
  // The controller samples anywhere (before the start, past the end).
  const double t0 = t.frames.front().t, d = t.duration();
  jump::TrajectoryFrame f;
  for (double s : {-1.0, 0.0, 0.37, 0.5, 1.0, 2.0}) t.sample(t0 + s * d, &f);
  t.sample(std::nan(""), &f);
  t.sample(1e300, &f);
  t.sample(-1e300, &f);
  return 0;
}
