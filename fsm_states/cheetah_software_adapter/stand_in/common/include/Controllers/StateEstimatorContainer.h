// Stand-in for Cheetah-Software common/include/Controllers/StateEstimatorContainer.h: the estimate and the
// container's getResult(). No estimators run here: the test writes the result (as cheater mode would).
#ifndef PROJECT_STATEESTIMATOR_H
#define PROJECT_STATEESTIMATOR_H
#include "ControlParameters/RobotParameters.h"
#include "Controllers/LegController.h"

template <typename T>
struct CheaterState;
struct VectorNavData;

template <typename T>
struct StateEstimate {
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
  Vec4<T> contactEstimate;
  Vec3<T> position;      // world
  Vec3<T> vBody;
  Quat<T> orientation;   // (w, x, y, z), body -> world
  Vec3<T> omegaBody;
  RotMat<T> rBody;       // world -> body
  Vec3<T> rpy;
  Vec3<T> omegaWorld;
  Vec3<T> vWorld;
  Vec3<T> aBody, aWorld; // accelerometer (specific force), body and world
};

template <typename T>
struct StateEstimatorData {
  StateEstimate<T>* result;
  VectorNavData* vectorNavData;
  CheaterState<double>* cheaterState;
  LegControllerData<T>* legControllerData;
  Vec4<T>* contactPhase;
  RobotControlParameters* parameters;
};

template <typename T>
class StateEstimatorContainer {
 public:
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
  StateEstimatorContainer(CheaterState<double>* cheaterState, VectorNavData* vectorNavData,
                          LegControllerData<T>* legControllerData, StateEstimate<T>* stateEstimate,
                          RobotControlParameters* parameters) {
    _data.cheaterState = cheaterState;
    _data.vectorNavData = vectorNavData;
    _data.legControllerData = legControllerData;
    _data.result = stateEstimate;
    _phase = Vec4<T>::Zero();
    _data.contactPhase = &_phase;
    _data.parameters = parameters;
  }
  const StateEstimate<T>& getResult() { return *_data.result; }
  StateEstimate<T>* getResultHandle() { return _data.result; }
  void setContactPhase(Vec4<T>& phase) { *_data.contactPhase = phase; }

 private:
  StateEstimatorData<T> _data;
  Vec4<T> _phase;
};
#endif  // PROJECT_STATEESTIMATOR_H
