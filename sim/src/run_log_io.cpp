#include "jump_sim/run_log_io.h"

#include <fstream>
#include <stdexcept>


namespace jump::sim {

void writeRunCsv(const std::string& path, const RunLog& log, const Trajectory* plan) {
  std::ofstream os(path);
  if (!os) throw std::runtime_error("cannot write " + path);
  os.precision(7);
  os << "t,x,y,z,rotation,stage";
  for (int leg = 0; leg < kNumLegs; ++leg) os << ",contact_" << legName(leg);
  const char* joint[3] = {"abad", "hip", "knee"};
  for (const char* kind : {"q", "q_des", "tau", "q_plan", "tau_plan"})
    for (int i = 0; i < kNumJoints; ++i) os << "," << kind << "_" << legName(i / 3) << "_" << joint[i % 3];
  for (const char* kind : {"f_W", "f_plan_W", "foot_W"})
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (const char* axis : {"x", "y", "z"}) os << "," << kind << "_" << legName(leg) << "_" << axis;
  os << ",com_W_x,com_W_y,com_W_z\n";
  const double t0 = log.plan_start_time;
  for (const auto& s : log.samples) {
    const double t = t0 >= 0 ? s.t - t0 : s.t;
    os << t << "," << s.pos_W.x() << "," << s.pos_W.y() << "," << s.pos_W.z() << "," << s.rotation << "," << s.stage;
    for (int leg = 0; leg < kNumLegs; ++leg) os << "," << (s.contact[leg] ? 1 : 0);
    for (double v : s.q) os << "," << v;
    for (double v : s.q_des) os << "," << v;
    for (double v : s.tau) os << "," << v;
    const bool in_plan = plan && t0 >= 0 && t >= 0 && t <= plan->duration();
    TrajectoryFrame f;
    if (in_plan) plan->sample(t, &f);
    for (int i = 0; i < kNumJoints; ++i) os << "," << (in_plan ? std::to_string(f.q[i]) : std::string("nan"));
    for (int i = 0; i < kNumJoints; ++i) os << "," << (in_plan ? std::to_string(f.tau_ff[i]) : std::string("nan"));
    for (const Vec3& v : s.foot_force_W) os << "," << v.x() << "," << v.y() << "," << v.z();
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (int k = 0; k < 3; ++k) os << "," << (in_plan ? std::to_string(f.foot_force_W[leg][k]) : std::string("nan"));
    for (const Vec3& v : s.foot_pos_W) os << "," << v.x() << "," << v.y() << "," << v.z();
    os << "," << s.com_W.x() << "," << s.com_W.y() << "," << s.com_W.z() << "\n";
  }
  if (!os) throw std::runtime_error("error writing " + path);
}

}  // namespace jump::sim
