#include "jump_fsm/stance_feedback.h"

#include <Eigen/Cholesky>

namespace jump::fsm {
namespace {
constexpr double kLever = 0.2;     // m, moment weight 1 / kLever: a body-sized lever makes N and N m comparable
constexpr double kDamping = 1e-4;  // regularises the forces a pair on a line cannot tell apart

Mat3 skew(const Vec3& r) {
  Mat3 S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}
}  // namespace

void stanceWrench(const StanceFeedbackGains& g, const TrunkError& e, double mass, const Mat3& I_W, Vec3* force_W,
                  Vec3* moment_W) {
  *force_W = mass * (g.position * e.position_W + g.velocity * e.velocity_W);
  *moment_W = I_W * (g.attitude * e.rotation_W + g.rate * e.omega_W);
}

int distributeWrench(const std::array<bool, kNumLegs>& planted, const std::array<Vec3, kNumLegs>& foot_from_B_W,
                     const Vec3& force_W, const Vec3& moment_W, double max_force,
                     std::array<Vec3, kNumLegs>* forces_W) {
  using Mat12 = Eigen::Matrix<double, 12, 12>;
  using Mat6x12 = Eigen::Matrix<double, 6, 12>;
  int idx[kNumLegs];
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    (*forces_W)[leg].setZero();
    if (planted[leg]) idx[n++] = leg;
  }
  if (n == 0) return 0;
  // Weighted wrench rows: [I ... I ; [r_i]x / L ...] f = [F ; M / L].
  Mat6x12 A = Mat6x12::Zero();
  Eigen::Matrix<double, 6, 1> w;
  w << force_W, moment_W / kLever;
  for (int k = 0; k < n; ++k) {
    A.block<3, 3>(0, 3 * k).setIdentity();
    A.block<3, 3>(3, 3 * k) = skew(foot_from_B_W[idx[k]]) / kLever;
  }
  // f = (A^T A + lambda I)^-1 A^T w over the planted feet (unused columns are zero and decouple).
  Mat12 H = A.transpose() * A + kDamping * Mat12::Identity();
  const Eigen::Matrix<double, 12, 1> f = H.ldlt().solve(A.transpose() * w);
  for (int k = 0; k < n; ++k) {
    Vec3 fk = f.segment<3>(3 * k);
    const double norm = fk.norm();
    if (norm > max_force && norm > 0) fk *= max_force / norm;
    (*forces_W)[idx[k]] = fk;
  }
  return n;
}

}  // namespace jump::fsm
