#include "jump/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "jump/atomic_file.h"
#include "jump/crc32.h"
#include "jump/interpolation.h"

namespace jump {
namespace {

constexpr char kMagic[8] = {'Q', 'J', 'T', 'R', 'A', 'J', '0', '1'};

std::vector<std::string> makeColumns() {
  std::vector<std::string> c = {"t", "phase", "contact_FR", "contact_FL", "contact_RR", "contact_RL"};
  for (const char* g : {"pos_W", "rpy", "vel_W", "omega_W"})
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string(g) + "_" + a);
  const char* joints[3] = {"abad", "hip", "knee"};
  for (const char* g : {"q", "qd", "tau_ff"})
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (const char* j : joints) c.push_back(std::string(g) + "_" + legName(leg) + "_" + j);
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string("f_W_") + legName(leg) + "_" + a);
  return c;
}

std::string joinColumns() {
  std::string s;
  for (const auto& c : trajectoryColumns()) s += (s.empty() ? "" : ",") + c;
  return s;
}

void frameToRow(const TrajectoryFrame& f, double* r) {
  int k = 0;
  r[k++] = f.t;
  r[k++] = static_cast<double>(f.phase);
  for (int l = 0; l < kNumLegs; ++l) r[k++] = f.contact[l];
  for (const Vec3* v : {&f.body_pos_W, &f.body_rpy, &f.body_vel_W, &f.body_omega_W})
    for (int a = 0; a < 3; ++a) r[k++] = (*v)[a];
  for (const JointVector* v : {&f.q, &f.qd, &f.tau_ff})
    for (int j = 0; j < kNumJoints; ++j) r[k++] = (*v)[j];
  for (int l = 0; l < kNumLegs; ++l)
    for (int a = 0; a < 3; ++a) r[k++] = f.foot_force_W[l][a];
}

void rowToFrame(const double* r, TrajectoryFrame* f) {
  int k = 0;
  f->t = r[k++];
  f->phase = static_cast<JumpPhase>(static_cast<int>(r[k++]));
  for (int l = 0; l < kNumLegs; ++l) f->contact[l] = static_cast<uint8_t>(r[k++]);
  for (Vec3* v : {&f->body_pos_W, &f->body_rpy, &f->body_vel_W, &f->body_omega_W})
    for (int a = 0; a < 3; ++a) (*v)[a] = r[k++];
  for (JointVector* v : {&f->q, &f->qd, &f->tau_ff})
    for (int j = 0; j < kNumJoints; ++j) (*v)[j] = r[k++];
  for (int l = 0; l < kNumLegs; ++l)
    for (int a = 0; a < 3; ++a) f->foot_force_W[l][a] = r[k++];
}

// Little-endian append/read helpers (the format is little endian; so are the targets we support).
void putBytes(std::vector<uint8_t>* out, const void* data, size_t n) {
  const size_t at = out->size();
  out->resize(at + n);
  std::memcpy(out->data() + at, data, n);
}
template <typename T>
void put(std::vector<uint8_t>* out, T v) {
  putBytes(out, &v, sizeof(T));
}

class Reader {
 public:
  Reader(const std::vector<uint8_t>& b, std::string what) : b_(b), what_(std::move(what)) {}
  template <typename T>
  T get(const char* field) {
    if (pos_ + sizeof(T) > b_.size()) fail(std::string("truncated in header field '") + field + "'");
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string bytes(size_t n, const char* field) {
    if (pos_ + n > b_.size()) fail(std::string("truncated in header field '") + field + "'");
    std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  size_t pos() const { return pos_; }
  [[noreturn]] void fail(const std::string& msg) const { throw TrajectoryFileError(what_ + ": " + msg); }

 private:
  const std::vector<uint8_t>& b_;
  std::string what_;
  size_t pos_ = 0;
};

}  // namespace

const char* phaseName(JumpPhase p) {
  switch (p) {
    case JumpPhase::kFourFeet: return "four_feet";
    case JumpPhase::kTwoFeet: return "two_feet";
    case JumpPhase::kFlight: return "flight";
    case JumpPhase::kLanding: return "landing";
  }
  return "unknown";
}

const std::vector<std::string>& trajectoryColumns() {
  static const std::vector<std::string> columns = makeColumns();
  return columns;
}

void Trajectory::sample(double t, TrajectoryFrame* out) const {
  const int n = static_cast<int>(frames.size());
  if (n == 0) {
    *out = TrajectoryFrame();
    return;
  }
  if (std::isnan(t)) t = frames.front().t;  // a NaN clock plays the start, never NaN references
  int i;
  double s;
  uniformBracket(t, frames.front().t, 1.0 / info.frame_rate_hz, n, &i, &s);
  if (n == 1) {
    *out = frames[0];
    return;
  }
  const TrajectoryFrame& a = frames[i];
  const TrajectoryFrame& b = frames[i + 1];
  // The last interval (to the touchdown T3, off the grid) is shorter than 1/rate: its fraction from its own times.
  if (i == n - 2) s = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 1.0;
  *out = s < 1.0 ? a : b;  // discrete fields: the frame at or before t
  out->t = lerp(a.t, b.t, s);
  out->body_pos_W = a.body_pos_W + (b.body_pos_W - a.body_pos_W) * s;
  out->body_rpy = a.body_rpy + (b.body_rpy - a.body_rpy) * s;
  out->body_vel_W = a.body_vel_W + (b.body_vel_W - a.body_vel_W) * s;
  out->body_omega_W = a.body_omega_W + (b.body_omega_W - a.body_omega_W) * s;
  for (int j = 0; j < kNumJoints; ++j) {
    out->q[j] = lerp(a.q[j], b.q[j], s);
    out->qd[j] = lerp(a.qd[j], b.qd[j], s);
    out->tau_ff[j] = lerp(a.tau_ff[j], b.tau_ff[j], s);
  }
  for (int l = 0; l < kNumLegs; ++l) out->foot_force_W[l] = a.foot_force_W[l] + (b.foot_force_W[l] - a.foot_force_W[l]) * s;
}

TrajectoryFrame Trajectory::sample(double t) const {
  TrajectoryFrame f;
  sample(t, &f);
  return f;
}

std::vector<uint8_t> encodeTrajectory(const Trajectory& traj) {
  const std::string layout = joinColumns();
  const uint32_t columns = static_cast<uint32_t>(trajectoryColumns().size());
  std::vector<uint8_t> out;
  out.reserve(256 + layout.size() + traj.frames.size() * columns * sizeof(double));
  putBytes(&out, kMagic, sizeof(kMagic));
  put<uint32_t>(&out, kTrajectoryFormatVersion);
  const size_t header_bytes_at = out.size();
  put<uint32_t>(&out, 0);  // header_bytes, patched below
  put<double>(&out, traj.info.frame_rate_hz);
  put<double>(&out, traj.info.takeoff_time);
  put<double>(&out, traj.info.touchdown_time);
  put<uint32_t>(&out, static_cast<uint32_t>(traj.frames.size()));
  put<uint32_t>(&out, columns);
  put<uint32_t>(&out, static_cast<uint32_t>(layout.size()));
  putBytes(&out, layout.data(), layout.size());
  const size_t crc_at = out.size();
  put<uint32_t>(&out, 0);  // crc, patched below
  const uint32_t header_bytes = static_cast<uint32_t>(out.size());
  std::memcpy(out.data() + header_bytes_at, &header_bytes, 4);
  std::vector<double> row(columns);
  for (const auto& f : traj.frames) {
    frameToRow(f, row.data());
    putBytes(&out, row.data(), columns * sizeof(double));
  }
  const uint32_t crc = crc32(out.data(), out.size());
  std::memcpy(out.data() + crc_at, &crc, 4);
  return out;
}

Trajectory decodeTrajectory(const std::vector<uint8_t>& bytes, const std::string& what) {
  Reader r(bytes, what);
  if (r.bytes(8, "magic") != std::string(kMagic, 8)) r.fail("not a trajectory file (bad magic)");
  const uint32_t version = r.get<uint32_t>("version");
  if (version != kTrajectoryFormatVersion)
    r.fail("unsupported format version " + std::to_string(version) + " (this build reads " +
           std::to_string(kTrajectoryFormatVersion) + ")");
  const uint32_t header_bytes = r.get<uint32_t>("header_bytes");
  Trajectory traj;
  traj.info.frame_rate_hz = r.get<double>("frame_rate_hz");
  traj.info.takeoff_time = r.get<double>("takeoff_time");
  traj.info.touchdown_time = r.get<double>("touchdown_time");
  const uint32_t frame_count = r.get<uint32_t>("frame_count");
  const uint32_t column_count = r.get<uint32_t>("column_count");
  const uint32_t layout_bytes = r.get<uint32_t>("layout_bytes");
  if (layout_bytes > 1u << 20) r.fail("layout of " + std::to_string(layout_bytes) + " bytes is absurd");
  const std::string layout = r.bytes(layout_bytes, "layout");
  const size_t crc_at = r.pos();
  const uint32_t stored_crc = r.get<uint32_t>("crc32");
  if (r.pos() != header_bytes) r.fail("header size mismatch");
  if (!(std::isfinite(traj.info.frame_rate_hz) && traj.info.frame_rate_hz > 0 && traj.info.frame_rate_hz <= 1e5))
    r.fail("frame rate " + std::to_string(traj.info.frame_rate_hz) + " Hz is invalid");
  if (column_count != trajectoryColumns().size() || layout != joinColumns())
    r.fail("column layout differs from version 1's " + std::to_string(trajectoryColumns().size()) + " columns");
  const size_t expected = header_bytes + static_cast<size_t>(frame_count) * column_count * sizeof(double);
  if (bytes.size() < expected)
    r.fail("truncated: " + std::to_string(bytes.size()) + " bytes, header promises " + std::to_string(expected) +
           " for " + std::to_string(frame_count) + " frames");
  if (bytes.size() > expected) r.fail("trailing bytes after the last frame");
  std::vector<uint8_t> copy(bytes);
  std::memset(copy.data() + crc_at, 0, 4);
  const uint32_t crc = crc32(copy.data(), copy.size());
  if (crc != stored_crc) r.fail("checksum mismatch (file corrupt)");
  if (frame_count == 0) r.fail("no frames");
  traj.frames.resize(frame_count);
  std::vector<double> row(column_count);
  for (uint32_t i = 0; i < frame_count; ++i) {
    std::memcpy(row.data(), bytes.data() + header_bytes + static_cast<size_t>(i) * column_count * sizeof(double),
                column_count * sizeof(double));
    for (uint32_t c = 0; c < column_count; ++c)
      if (!std::isfinite(row[c]))
        r.fail("frame " + std::to_string(i) + " column '" + trajectoryColumns()[c] + "' is not finite");
    if (row[1] < 0 || row[1] > 3 || row[1] != std::floor(row[1])) r.fail("frame " + std::to_string(i) + ": bad phase");
    for (int l = 0; l < kNumLegs; ++l)
      if (row[2 + l] != 0.0 && row[2 + l] != 1.0) r.fail("frame " + std::to_string(i) + ": contact flag not 0/1");
    rowToFrame(row.data(), &traj.frames[i]);
    if (i > 0 && !(traj.frames[i].t > traj.frames[i - 1].t))
      r.fail("frame " + std::to_string(i) + ": time does not increase");
  }
  // Trajectory::sample finds a frame as t0 + i / rate: every frame but the last (the touchdown instant T3,
  // which may fall between two grid points) must sit on that grid.
  const double dt = 1.0 / traj.info.frame_rate_hz, t0 = traj.frames.front().t, t_last = traj.frames.back().t;
  constexpr double kTimeTolerance = 1e-6;  // s
  for (uint32_t i = 1; i + 1 < frame_count; ++i) {
    if (std::abs(traj.frames[i].t - (t0 + i * dt)) > kTimeTolerance)
      r.fail("frame " + std::to_string(i) + " at t = " + std::to_string(traj.frames[i].t) + " s is off the " +
             std::to_string(traj.info.frame_rate_hz) + " Hz grid the header promises");
  }
  if (frame_count > 1 && traj.frames.back().t - traj.frames[frame_count - 2].t > dt + kTimeTolerance)
    r.fail("the last frame is more than one frame period after the one before it");
  // The touchdown may lie up to one period after the last frame: sim_jump --refine resamples a plan onto the
  // grid alone, without the planner's extra frame at T3 (its files in existing libraries must keep loading).
  const TrajectoryInfo& h = traj.info;
  if (!(std::isfinite(h.takeoff_time) && std::isfinite(h.touchdown_time) && t0 <= h.takeoff_time &&
        h.takeoff_time < h.touchdown_time && h.touchdown_time <= t_last + dt + kTimeTolerance))
    r.fail("take-off " + std::to_string(h.takeoff_time) + " s and touchdown " + std::to_string(h.touchdown_time) +
           " s must satisfy first frame <= take-off < touchdown <= last frame + one period (" + std::to_string(t0) +
           " .. " + std::to_string(t_last) + " s)");
  return traj;
}

void writeTrajectory(const std::string& path, const Trajectory& traj) {
  const std::vector<uint8_t> bytes = encodeTrajectory(traj);
  try {
    writeFileAtomically(path, bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    throw TrajectoryFileError(e.what());
  }
}

Trajectory readTrajectory(const std::string& path) {
  // A library directory is input too: a FIFO, a device or a huge file named by an index must not hang the
  // start or exhaust memory. 64 MiB is 100 000+ frames, minutes of motion at 200 Hz.
  constexpr std::uintmax_t kMaxFileBytes = 64u << 20;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw TrajectoryFileError(path + ": not a regular file");
  if (!ec && std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxFileBytes)
      throw TrajectoryFileError(path + ": " + std::to_string(size) + " bytes is beyond any trajectory (" +
                                std::to_string(kMaxFileBytes) + " at most)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TrajectoryFileError(path + ": cannot open");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decodeTrajectory(bytes, path);
}

}  // namespace jump
