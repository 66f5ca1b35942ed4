#include "jump_sim/mjcf_builder.h"

#include "jump/composite_inertia.h"

#include <array>
#include <cmath>
#include <sstream>

namespace jump::sim {
namespace {

constexpr const char* kJointNames[kJointsPerLeg] = {"abad", "hip", "knee"};

std::string v3(const Vec3& v) {
  std::ostringstream os;
  os.precision(10);
  os << v.x() << " " << v.y() << " " << v.z();
  return os.str();
}
std::string num(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

void addBox(std::ostringstream& os, const std::string& name, const Vec3& centre, const Vec3& half,
            const char* rgba, const SimConfig& c) {
  os << "    <geom name=\"" << name << "\" type=\"box\" pos=\"" << v3(centre) << "\" size=\"" << v3(half)
     << "\" rgba=\"" << rgba << "\" contype=\"0\" conaffinity=\"1\" condim=\"" << c.condim << "\" friction=\""
     << num(c.friction) << " 0.005 0.0001\"/>\n";
}

// A box occupying [lo, hi] along the family's axis, across it +-width/2, and [z0, z1] vertically.
void addSpan(std::ostringstream& os, const std::string& name, bool frontal, double lo, double hi, double z0,
             double z1, const char* rgba, const SimConfig& c) {
  const double along = 0.5 * (lo + hi), half_along = 0.5 * (hi - lo);
  const Vec3 centre = frontal ? Vec3(0, along, 0.5 * (z0 + z1)) : Vec3(along, 0, 0.5 * (z0 + z1));
  const Vec3 half = frontal ? Vec3(0.5 * c.obstacle_width, half_along, 0.5 * (z1 - z0))
                            : Vec3(half_along, 0.5 * c.obstacle_width, 0.5 * (z1 - z0));
  addBox(os, name, centre, half, rgba, c);
}

// Compiler, physics options, visuals, assets and the contact defaults.
void writeOptions(std::ostringstream& os, const RobotModel& r, const SimConfig& c) {
  os << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n";
  os << "  <option timestep=\"" << num(c.timestep) << "\" gravity=\"0 0 " << num(-r.gravity)
     << "\" integrator=\"" << (c.integrator == "euler" ? "Euler" : "implicit")
     << "\" cone=\"" << c.cone << "\" impratio=\"" << num(c.impratio) << "\"/>\n";
  os << "  <size nconmax=\"200\" njmax=\"1000\"/>\n";
  os << "  <visual><global offwidth=\"1280\" offheight=\"960\"/><quality shadowsize=\"4096\"/>"
        "<headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.6 0.6 0.6\"/></visual>\n";
  os << "  <asset>\n"
        "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.85 0.85 0.85\" rgb2=\"0.7 0.7 0.72\""
        " width=\"512\" height=\"512\"/>\n"
        "    <material name=\"grid\" texture=\"grid\" texrepeat=\"8 8\" reflectance=\"0\"/>\n"
        "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"1 1 1\" rgb2=\"0.8 0.85 0.9\""
        " width=\"64\" height=\"64\"/>\n"
        "  </asset>\n";
  os << "  <default>\n"
        // World geoms are contype 0 / conaffinity 1; robot geoms contype 1 (touch the world) and, with self
        // collisions, also bit 2 in both (touch each other).
        "    <geom contype=\"" << (c.self_collision ? 3 : 1) << "\" conaffinity=\"" << (c.self_collision ? 2 : 0)
     << "\" condim=\"" << c.condim << "\" friction=\"" << num(c.friction)
     << " 0.005 0.0001\" solref=\"" << num(c.solref[0]) << " " << num(c.solref[1]) << "\" solimp=\""
     << num(c.solimp[0]) << " " << num(c.solimp[1]) << " " << num(c.solimp[2]) << "\"/>\n"
        "  </default>\n";
}

// The task's obstacles, the target marker and the desk.
void writeTaskScene(std::ostringstream& os, const RobotModel& r, const SimConfig& c, const JumpTask& task) {
  const bool frontal = isFrontal(task.family);
  for (int i = 0; i < task.num_obstacles; ++i) {
    const Obstacle& o = task.obstacles[i];
    const std::string name = "obstacle" + std::to_string(i);
    if (o.kind == Obstacle::Kind::kGround)
      addSpan(os, name, frontal, o.start, o.end, 0.0, o.height, "0.8 0.45 0.2 1", c);
    else
      addSpan(os, name, frontal, o.start, o.end, o.height, o.height + c.aerial_thickness, "0.3 0.5 0.8 1", c);
  }
  // Target marker (visual only: collides with nothing, no mass): a flat disk under the landing target.
  const Vec3 target = task.targetPosition(r);
  os << "    <geom name=\"target\" type=\"cylinder\" size=\"0.05 0.001\" pos=\"" << num(target.x()) << " "
     << num(target.y()) << " " << num(task.landing_height + 0.001)
     << "\" rgba=\"0.1 0.7 0.2 0.6\" contype=\"0\" conaffinity=\"0\" mass=\"0\"/>\n";
  if (task.landing_height > 0) {
    const double dir = task.distance < 0 ? -1.0 : 1.0;
    const double a = task.landing_surface_start, b = a + dir * c.desk_length;
    addSpan(os, "desk", frontal, std::min(a, b), std::max(a, b), 0.0, task.landing_height, "0.55 0.4 0.3 1", c);
  }
}

// One leg's ab/ad, thigh and shank bodies with their joints, inertials and geoms.
void writeLeg(std::ostringstream& os, const RobotModel& r, const SimConfig& c, const LegMassModel& mass, int leg) {
  const double s = sideSign(leg);
  const std::string L = legName(leg);
  auto joint = [&](int j, const char* axis) {
    const double armature = r.rotor_inertia * r.gear_ratio[j] * r.gear_ratio[j];
    os << "<joint name=\"" << jointName(leg, j) << "\" type=\"hinge\" axis=\"" << axis << "\" range=\""
       << num(r.q_min[j]) << " " << num(r.q_max[j]) << "\" damping=\"" << num(r.joint_damping)
       << "\" armature=\"" << num(armature) << "\"/>\n";
  };
  // MuJoCo's fullinertia order: xx yy zz xy xz yz, about the CoM, axes of the body frame.
  auto inertial = [&](int link) {
    const LinkInertial& l = mass.link(leg, link);
    const Mat3& I = l.inertia;
    os << "<inertial pos=\"" << v3(l.com) << "\" mass=\"" << num(l.mass) << "\" fullinertia=\"" << num(I(0, 0))
       << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " " << num(I(0, 1)) << " " << num(I(0, 2)) << " "
       << num(I(1, 2)) << "\"/>\n";
  };
  os << "      <body name=\"" << L << "_abad\" pos=\"" << v3(r.hipOffset(leg)) << "\">\n        ";
  joint(kAbad, "1 0 0");
  os << "        ";
  inertial(kAbadLink);
  os << "        <geom name=\"" << L << "_abad\" type=\"cylinder\" size=\"0.04 0.025\" pos=\"0 "
     << num(s * r.abad_link_length * 0.5) << " 0\" euler=\"1.5707963 0 0\" rgba=\"0.5 0.5 0.55 1\"/>\n";
  os << "        <body name=\"" << L << "_thigh\" pos=\"0 " << num(s * r.abad_link_length) << " 0\">\n          ";
  joint(kHip, "0 -1 0");
  os << "          ";
  inertial(kThighLink);
  os << "          <geom name=\"" << L << "_thigh\" type=\"capsule\" fromto=\"0 0 0 0 0 "
     << num(-r.thigh_link_length) << "\" size=\"" << num(c.thigh_radius) << "\" rgba=\"0.75 0.1 0.1 1\"/>\n";
  os << "          <body name=\"" << L << "_shank\" pos=\"0 0 " << num(-r.thigh_link_length) << "\">\n            ";
  joint(kKnee, "0 -1 0");
  os << "            ";
  inertial(kShankLink);
  // The shank capsule stops short of the foot sphere so that a foot contact is never a shank contact.
  const double shank_end = r.shank_link_length - r.foot_radius - c.shank_radius;
  os << "            <geom name=\"" << L << "_shank\" type=\"capsule\" fromto=\"0 0 0 0 0 " << num(-shank_end)
     << "\" size=\"" << num(c.shank_radius) << "\" rgba=\"0.3 0.3 0.3 1\"/>\n";
  os << "            <geom name=\"" << footGeomName(leg) << "\" type=\"sphere\" pos=\"0 0 "
     << num(-r.shank_link_length) << "\" size=\"" << num(r.foot_radius) << "\" rgba=\"0.1 0.1 0.1 1\"/>\n";
  os << "          </body>\n        </body>\n      </body>\n";
}

// Self-collision exclusions, the motors and the IMU sensor.
void writeActuation(std::ostringstream& os, const RobotModel& r, const SimConfig& c) {
  if (c.self_collision) {
    // A thigh capsule starts inside the trunk box (grandparent body: not filtered by MuJoCo).
    os << "  <contact>\n";
    for (int leg = 0; leg < kNumLegs; ++leg)
      os << "    <exclude body1=\"" << kTrunkBody << "\" body2=\"" << legName(leg) << "_thigh\"/>\n";
    os << "  </contact>\n";
  }
  os << "  <actuator>\n";
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j)
      os << "    <motor name=\"" << jointName(leg, j) << "\" joint=\"" << jointName(leg, j) << "\" gear=\"1\" ctrlrange=\""
         << num(-r.tau_max[j]) << " " << num(r.tau_max[j]) << "\"/>\n";
  os << "  </actuator>\n";
  os << "  <sensor>\n    <accelerometer name=\"imu_accel\" site=\"imu\"/>\n  </sensor>\n";
}

}  // namespace

std::string jointName(int leg, int joint) { return std::string(legName(leg)) + "_" + kJointNames[joint]; }
std::string footGeomName(int leg) { return std::string(legName(leg)) + "_foot"; }

std::string buildMjcf(const RobotModel& r, const SimConfig& c, const JumpTask* task) {
  const LegMassModel mass(r);
  std::ostringstream os;
  os << "<mujoco model=\"" << r.name << "\">\n";
  writeOptions(os, r, c);
  os << "  <worldbody>\n";
  os << "    <light name=\"sun\" pos=\"0 -2 4\" dir=\"0 0.4 -1\" directional=\"true\" castshadow=\"true\"/>\n";
  os << "    <geom name=\"" << kGroundGeom << "\" type=\"plane\" size=\"20 20 0.05\" material=\"grid\""
     << " contype=\"0\" conaffinity=\"1\"/>\n";
  if (task) writeTaskScene(os, r, c, *task);
  // Robot.
  const double z0 = r.standHeight() + c.ground_clearance;
  os << "    <body name=\"" << kTrunkBody << "\" pos=\"0 0 " << num(z0) << "\">\n";
  os << "      <freejoint name=\"base\"/>\n";
  os << "      <inertial pos=\"0 0 0\" mass=\"" << num(r.trunk_mass) << "\" diaginertia=\"" << v3(r.trunk_inertia_B)
     << "\"/>\n";
  os << "      <geom name=\"trunk\" type=\"box\" size=\"" << v3(0.5 * r.trunk_size) << "\" rgba=\"0.2 0.2 0.22 1\"/>\n";
  os << "      <site name=\"imu\" pos=\"0 0 0\" size=\"0.01\"/>\n";
  for (int leg = 0; leg < kNumLegs; ++leg) writeLeg(os, r, c, mass, leg);
  os << "    </body>\n  </worldbody>\n";
  writeActuation(os, r, c);
  os << "</mujoco>\n";
  return os.str();
}

}  // namespace jump::sim
