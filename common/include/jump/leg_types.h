#pragma once
// Leg command, leg data and state estimate, with Cheetah-Software's names (LegController.h,
// StateEstimatorContainer.h) so its users recognise them. Vectors are in the leg's hip frame (axes of the
// body frame, origin at the ab/ad joint) unless the name says otherwise.
#include "jump/types.h"

namespace jump {

struct LegControllerCommand {
  Vec3 tauFeedForward = Vec3::Zero();    // Nm, joint feed-forward torque
  Vec3 forceFeedForward = Vec3::Zero();  // N, foot force (Cartesian feed-forward, J^T f)
  Vec3 qDes = Vec3::Zero();              // rad
  Vec3 qdDes = Vec3::Zero();             // rad/s
  Vec3 pDes = Vec3::Zero();              // m, foot position (hip frame)
  Vec3 vDes = Vec3::Zero();              // m/s
  Mat3 kpCartesian = Mat3::Zero();       // N/m
  Mat3 kdCartesian = Mat3::Zero();       // N s/m
  Mat3 kpJoint = Mat3::Zero();           // Nm/rad
  Mat3 kdJoint = Mat3::Zero();           // Nm s/rad
  void zero() { *this = LegControllerCommand(); }
};

struct LegControllerData {
  Vec3 q = Vec3::Zero();            // rad
  Vec3 qd = Vec3::Zero();           // rad/s
  Vec3 p = Vec3::Zero();            // m, foot position (hip frame)
  Vec3 v = Vec3::Zero();            // m/s, foot velocity relative to the body (hip frame)
  Mat3 J = Mat3::Zero();            // foot Jacobian
  Vec3 tauEstimate = Vec3::Zero();  // Nm, measured or estimated joint torque
};

// Body state estimate (Cheetah-Software StateEstimate).
struct StateEstimate {
  Vec3 position = Vec3::Zero();      // m, CoM, world
  Quat orientation = Quat::Identity();  // body -> world
  Vec3 vBody = Vec3::Zero();         // m/s, CoM velocity in B
  Vec3 omegaBody = Vec3::Zero();     // rad/s, B
  Mat3 rBody = Mat3::Identity();     // world -> body rotation (Cheetah-Software convention: R^T)
  Vec3 rpy = Vec3::Zero();           // rad, roll pitch yaw (ZYX), continuous
  Vec3 omegaWorld = Vec3::Zero();    // rad/s, W
  Vec3 vWorld = Vec3::Zero();        // m/s, W
  Vec3 aBody = Vec3::Zero();         // m/s^2, B
  Eigen::Vector4d contactEstimate = Eigen::Vector4d::Zero();  // 0..1 per leg
};

}  // namespace jump
