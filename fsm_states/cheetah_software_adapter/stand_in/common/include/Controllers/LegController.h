// Stand-in for Cheetah-Software common/include/Controllers/LegController.h: per leg a command (what the
// active FSM state asks for) and data (measured joint state, foot position/velocity/Jacobian in the hip
// frame). The real updateData/updateCommand talk to the SPIne or TI boards; here the test fills `datas` and
// applies `commands` itself.
#ifndef PROJECT_LEGCONTROLLER_H
#define PROJECT_LEGCONTROLLER_H
#include "Dynamics/Quadruped.h"
#include "cppTypes.h"

template <typename T>
struct LegControllerCommand {
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
  LegControllerCommand() { zero(); }
  void zero() {
    tauFeedForward = forceFeedForward = qDes = qdDes = pDes = vDes = Vec3<T>::Zero();
    kpCartesian = kdCartesian = kpJoint = kdJoint = Mat3<T>::Zero();
  }
  Vec3<T> tauFeedForward, forceFeedForward, qDes, qdDes, pDes, vDes;
  Mat3<T> kpCartesian, kdCartesian, kpJoint, kdJoint;
};

template <typename T>
struct LegControllerData {
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
  LegControllerData() { zero(); }
  void setQuadruped(Quadruped<T>& quad) { quadruped = &quad; }
  void zero() {
    q = qd = p = v = tauEstimate = Vec3<T>::Zero();
    J = Mat3<T>::Zero();
  }
  Vec3<T> q, qd, p, v;
  Mat3<T> J;
  Vec3<T> tauEstimate;
  Quadruped<T>* quadruped = nullptr;
};

template <typename T>
class LegController {
 public:
  explicit LegController(Quadruped<T>& quad) : _quadruped(quad) {
    for (auto& data : datas) data.setQuadruped(_quadruped);
  }
  void zeroCommand() {
    for (auto& cmd : commands) cmd.zero();
  }
  void setEnabled(bool enabled) { _legsEnabled = enabled; }

  LegControllerCommand<T> commands[4];
  LegControllerData<T> datas[4];
  Quadruped<T>& _quadruped;
  bool _legsEnabled = false;
  T _maxTorque = 0;
};
#endif  // PROJECT_LEGCONTROLLER_H
